// A per-thread bump allocator for short-lived objects (BxDFs) created at every
// intersection; Reset() after each camera sample frees everything at once.
#pragma once
#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace bendrt {

class ScratchBuffer {
  public:
    explicit ScratchBuffer(size_t size = 16384) : size_(size) { ptr_ = Allocate(size_); }
    ScratchBuffer(const ScratchBuffer &) = delete;
    ScratchBuffer &operator=(const ScratchBuffer &) = delete;
    ~ScratchBuffer() {
        Reset();
        std::free(ptr_);
    }

    template <typename T, typename... Args> T *Alloc(Args &&...args) {
        // Objects here are never destroyed: they must own no resources (no heap members).
        void *mem = AllocBytes(sizeof(T), alignof(T));
        return new (mem) T(std::forward<Args>(args)...);
    }

    void *AllocBytes(size_t size, size_t align) {
        offset_ = (offset_ + align - 1) & ~(align - 1);
        if (offset_ + size > size_) {
            smallBuffers_.push_back(ptr_);
            size_ = std::max(2 * size + align, size_);
            ptr_ = Allocate(size_);
            offset_ = 0;
        }
        void *p = ptr_ + offset_;
        offset_ += size;
        return p;
    }

    void Reset() {
        for (char *b : smallBuffers_) std::free(b);
        smallBuffers_.clear();
        offset_ = 0;
    }

  private:
    static char *Allocate(size_t n) {
        void *p = std::aligned_alloc(64, (n + 63) & ~size_t(63));
        if (!p) throw std::bad_alloc();
        return static_cast<char *>(p);
    }
    char *ptr_ = nullptr;
    size_t size_ = 0, offset_ = 0;
    std::vector<char *> smallBuffers_;
};

}  // namespace bendrt
