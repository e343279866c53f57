// Scene-relative file names: a relative path resolves against the directory of the scene
// named on the command line (pbrt's search directory), falling back to the path as written.
#pragma once
#include <filesystem>
#include <functional>
#include <string>

namespace bendrt {

inline std::string ResolveFilePath(const std::string &searchDir, const std::string &filename) {
    namespace fs = std::filesystem;
    if (filename.empty() || fs::path(filename).is_absolute()) return filename;
    fs::path p = fs::path(searchDir) / filename;
    if (fs::exists(p)) return p.lexically_normal().string();
    return filename;
}

// Writes through a temporary file in the same directory, then renames it over `path`, so a
// finished name is never a partial file. `write` receives the temporary name; on any
// exception the temporary is removed and the exception propagates.
void WriteAtomically(const std::string &path, const std::function<void(const std::string &)> &write);

}  // namespace bendrt
