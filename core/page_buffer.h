// PageBuffer: uninitialised memory for a large array that is written once and then read (a BTF's
// interleaved factors), mapped anonymously and, from 2 MB on, marked for transparent huge pages.
// Each first touch of a 4 KB page is a page fault, and on the virtual machines we measure on a
// fault costs about as much as copying the page: an 80 MB buffer of small pages spent more time
// faulting than being written (`btf edit`, perf). Huge pages make that 40 faults instead of 20000.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>

namespace bendrt {

// Throws std::bad_alloc when the memory cannot be mapped. The memory is zero only where the
// kernel gives it so; callers write every byte they read.
std::shared_ptr<uint8_t[]> AllocatePageBuffer(size_t bytes);

}  // namespace bendrt
