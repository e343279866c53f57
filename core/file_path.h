// Scene-relative file names: a relative path resolves against the directory of the scene
// named on the command line (pbrt's search directory), then against the asset search path.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace bendrt {

// Relative names try the scene's directory, then each directory of AssetSearchPath(); a name
// found nowhere is returned as written (the caller's error then names it as the user wrote it).
std::string ResolveFilePath(const std::string &searchDir, const std::string &filename);

// Where generated assets are looked for after the scene's directory: the entries of
// $BENDRT_ASSET_PATH (':'-separated), then <directory of the running executable>/scenes, where the
// build writes its generated scene assets (so build/bendrt finds build/scenes/assets/ for the
// checkout's scenes/*.pbrt, and a read-only checkout still builds). Read once per process.
const std::vector<std::string> &AssetSearchPath();

// Writes through a temporary file in the same directory, then renames it over `path`, so a
// finished name is never a partial file. `write` receives the temporary name; on any
// exception the temporary is removed and the exception propagates.
void WriteAtomically(const std::string &path, const std::function<void(const std::string &)> &write);

}  // namespace bendrt
