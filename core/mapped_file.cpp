#include "core/mapped_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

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

void MappedFile::Release(const void *p, size_t n) const {
    if (!mapped_ || n == 0) return;
    const auto page = uintptr_t(sysconf(_SC_PAGESIZE));
    const auto b = reinterpret_cast<uintptr_t>(p), e = b + n;
    const auto lo = reinterpret_cast<uintptr_t>(data_), hi = lo + size_;
    if (b < lo || e > hi) throw std::logic_error("MappedFile::Release: range outside the mapping");
    // Whole pages only: a page shared with bytes outside the range stays.
    const uintptr_t first = (b + page - 1) / page * page, last = e / page * page;
    if (first < last) ::madvise(reinterpret_cast<void *>(first), last - first, MADV_DONTNEED);
}

MappedFile::~MappedFile() {
    if (mapped_) ::munmap(const_cast<char *>(data_), size_);
}

}  // namespace bendrt
