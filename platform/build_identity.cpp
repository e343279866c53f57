#include "platform/build_identity.h"

#include <dlfcn.h>
#include <sys/stat.h>

namespace bendrt {

const std::string &BuildIdentity() {
    static const std::string identity = [] {
        Dl_info info{};
        std::string path;
        if (dladdr(reinterpret_cast<const void *>(&BuildIdentity), &info) && info.dli_fname) path = info.dli_fname;
        struct stat st {};
        if (path.empty() || stat(path.c_str(), &st) != 0) return std::string("unknown build");
        return path + " " + std::to_string(st.st_size) + " " +
               std::to_string(int64_t(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec);
    }();
    return identity;
}

}  // namespace bendrt
