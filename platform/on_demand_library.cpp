#include "platform/on_demand_library.h"
#include "platform/executable_path.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace bendrt {

namespace {

struct Loaded {
    void *handle = nullptr;
    std::string path, error;
};

const Loaded &Library() {
    static Loaded lib;
    static std::once_flag once;
    std::call_once(once, [] {
        std::vector<std::string> candidates;
        if (const char *env = std::getenv("BENDRT_HEAVY_LIBRARY"); env && *env) candidates.push_back(env);
        const std::filesystem::path exe = ExecutablePath();
        if (!exe.empty()) {
            candidates.push_back((exe.parent_path() / "libbendrt_heavy.so").string());
            candidates.push_back((exe.parent_path() / "../lib/bendrt/libbendrt_heavy.so").string());
        }
        std::string tried;
        for (const std::string &path : candidates) {
            if (!std::filesystem::exists(path)) {
                tried += (tried.empty() ? "" : ", ") + path;
                continue;
            }
            lib.path = path;
            lib.handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);  // never closed: kept to exit
            if (!lib.handle) lib.error = path + ": cannot load the OpenImageIO/OpenCV library: " + dlerror();
            return;
        }
        lib.error = "this needs libbendrt_heavy.so (OpenImageIO for image formats other than EXR and PNG, "
                    "OpenCV's flow/shape/quality/video modules), which was not found: tried " + tried;
    });
    return lib;
}

}  // namespace

const void *OnDemandTable(const char *symbol, int version) {
    const Loaded &lib = Library();
    if (!lib.handle) throw std::runtime_error(lib.error);
    auto get = reinterpret_cast<const void *(*)()>(dlsym(lib.handle, symbol));
    const void *table = get ? get() : nullptr;
    if (!table || *static_cast<const int *>(table) != version)
        throw std::runtime_error(lib.path + ": not the libbendrt_heavy.so of this bendrt (" + symbol + " missing or of another version; rebuild it)");
    return table;
}

}  // namespace bendrt
