// AllocatePageBuffer: every byte of small and huge-page-sized buffers can be written and read back,
// large ones start on a 2 MB boundary (where the kernel can back them with huge pages), and a
// buffer outlives the last of its owners only.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>

#include "core/page_buffer.h"

namespace bendrt {
namespace {

TEST(PageBuffer, SmallAndLargeBuffersHoldWhatIsWritten) {
    for (size_t bytes : {size_t(0), size_t(1), size_t(4096), size_t(2) << 20, (size_t(5) << 20) + 17}) {
        std::shared_ptr<uint8_t[]> b = AllocatePageBuffer(bytes);
        ASSERT_TRUE(b) << bytes;
        for (size_t i = 0; i < bytes; ++i) b[i] = uint8_t(i * 31 + 7);
        for (size_t i = 0; i < bytes; ++i) ASSERT_EQ(b[i], uint8_t(i * 31 + 7)) << bytes << " " << i;
        std::shared_ptr<uint8_t[]> other = b;
        b.reset();
        if (bytes) {
            EXPECT_EQ(other[bytes - 1], uint8_t((bytes - 1) * 31 + 7));
        }
    }
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define BENDRT_TEST_UNDER_ASAN 1
#endif
#endif
#if !defined(__SANITIZE_ADDRESS__) && !defined(BENDRT_TEST_UNDER_ASAN)  // ASan: from new[] (page_buffer.cpp)
    std::shared_ptr<uint8_t[]> big = AllocatePageBuffer(size_t(6) << 20);
    EXPECT_EQ(reinterpret_cast<uintptr_t>(big.get()) % (size_t(2) << 20), 0u);
#endif
}

}  // namespace
}  // namespace bendrt
