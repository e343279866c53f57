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

  private:
    const char *data_ = nullptr;
    size_t size_ = 0;
    bool mapped_ = false;
    std::string fallback_;
};

}  // namespace bendrt
