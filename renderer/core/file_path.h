// Scene-relative file names: a relative path resolves against the directory of the scene
// named on the command line (pbrt's search directory), falling back to the path as written.
#pragma once
#include <filesystem>
#include <string>

namespace bendrt {

inline std::string ResolveFilePath(const std::string &searchDir, const std::string &filename) {
    namespace fs = std::filesystem;
    if (filename.empty() || fs::path(filename).is_absolute()) return filename;
    fs::path p = fs::path(searchDir) / filename;
    if (fs::exists(p)) return p.lexically_normal().string();
    return filename;
}

}  // namespace bendrt
