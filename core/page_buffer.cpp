#include "core/page_buffer.h"

#include <sys/mman.h>

#include <new>

namespace bendrt {

// Under AddressSanitizer every buffer comes from new[], so that reads and writes past it are reports.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kUnderAsan = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kUnderAsan = true;
#else
constexpr bool kUnderAsan = false;
#endif
#else
constexpr bool kUnderAsan = false;
#endif

std::shared_ptr<uint8_t[]> AllocatePageBuffer(size_t bytes) {
    constexpr size_t kHuge = size_t(2) << 20;
    if (kUnderAsan || bytes < kHuge) return std::shared_ptr<uint8_t[]>(new uint8_t[bytes == 0 ? 1 : bytes]);
    // Over-allocate by one huge page so the buffer can start on a huge-page boundary (the kernel
    // backs only aligned 2 MB ranges with huge pages), then give back the slack.
    const size_t mapped = bytes + kHuge;
    void *p = ::mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    auto *raw = static_cast<uint8_t *>(p);
    const uintptr_t start = (reinterpret_cast<uintptr_t>(raw) + kHuge - 1) / kHuge * kHuge;
    auto *begin = reinterpret_cast<uint8_t *>(start);
    const size_t head = size_t(begin - raw), tail = mapped - head - bytes;
    if (head) ::munmap(raw, head);
    if (tail) ::munmap(begin + bytes, tail);
    ::madvise(begin, bytes, MADV_HUGEPAGE);  // advice: without THP the buffer is simply small pages
    return std::shared_ptr<uint8_t[]>(begin, [bytes](uint8_t *q) { ::munmap(q, bytes); });
}

}  // namespace bendrt
