// The running executable's path (/proc/self/exe), where bendrt looks for what the build put beside
// it: libbendrt_heavy.so (on_demand_library) and the generated scene assets (core/file_path).
#pragma once
#include <filesystem>

namespace bendrt {

// Empty when it cannot be read.
std::filesystem::path ExecutablePath();

}  // namespace bendrt
