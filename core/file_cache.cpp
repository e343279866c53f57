#include "core/file_cache.h"

#include <sys/stat.h>

namespace bendrt {

FileStamp StampOf(const std::string &path) {
    struct stat st;
    if (stat(path.c_str(), &st) != 0) return {};
    return {true, uint64_t(st.st_size), int64_t(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec};
}

}  // namespace bendrt
