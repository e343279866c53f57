// MappedFile: a whole file mapped read-only into memory (POSIX mmap), so that readers touch only
// the pages they use: a header read costs a few pages, not the file. Falls back to reading the
// file into memory where it cannot be mapped (pipes, empty files).
#pragma once
#include <string>
#include <string_view>

namespace bendrt {

class MappedFile {
  public:
    // Throws UserError "path: cannot open ..." when the file cannot be read.
    explicit MappedFile(const std::string &path);
    ~MappedFile();
    MappedFile(const MappedFile &) = delete;
    MappedFile &operator=(const MappedFile &) = delete;
    std::string_view Bytes() const { return {data_, size_}; }
    // Tells the kernel that the whole pages of [p, p + n) (inside Bytes()) are not needed now:
    // they leave the resident set and are read again from the page cache if touched. For a
    // reader that copies a mapped file elsewhere (DfmfBtf's interleaving) and would otherwise
    // hold both at once. A no-op for a file read into memory.
    void Release(const void *p, size_t n) const;

  private:
    const char *data_ = nullptr;
    size_t size_ = 0;
    bool mapped_ = false;
    std::string fallback_;
};

}  // namespace bendrt
