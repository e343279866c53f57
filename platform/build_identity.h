// Which build of bendrt's code is running: the file that holds this code (the bendrt executable,
// the Python module's shared object, a test binary) by path, size and modification time. Caches
// of computed results key on it, so a rebuilt binary never reads what an older one wrote, without
// a version tag anyone has to remember to bump.
#pragma once
#include <string>

namespace bendrt {

// "PATH SIZE MTIME_NS" of the loaded object holding this function (dladdr), computed once.
const std::string &BuildIdentity();

}  // namespace bendrt
