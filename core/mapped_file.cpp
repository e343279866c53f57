#include "core/mapped_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.h"

namespace bendrt {

MappedFile::MappedFile(const std::string &path) {
    int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw UserError(path + ": cannot open: " + std::strerror(errno), OpenFailureCause(path));
    struct stat st {};
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
        void *p = ::mmap(nullptr, size_t(st.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
        if (p != MAP_FAILED) {
            data_ = static_cast<const char *>(p);
            size_ = size_t(st.st_size);
            mapped_ = true;
        }
    }
    ::close(fd);
    if (!mapped_) {
        std::ifstream in(path, std::ios::binary);
        if (!in) throw UserError(path + ": cannot open", OpenFailureCause(path));
        std::stringstream ss;
        ss << in.rdbuf();
        fallback_ = ss.str();
        data_ = fallback_.data();
        size_ = fallback_.size();
    }
}

MappedFile::~MappedFile() {
    if (mapped_) ::munmap(const_cast<char *>(data_), size_);
}

}  // namespace bendrt
