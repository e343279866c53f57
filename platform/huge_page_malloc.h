// Transparent huge pages for malloc, for the commands that allocate hundreds of megabytes of
// fresh memory (BTF edits, compression, export). glibc 2.35+ backs its large (mmapped) chunks
// with madvise(MADV_HUGEPAGE) when the tunable glibc.malloc.hugetlb=1 is set, and tunables are
// read only at process start: so the process re-executes itself once with the tunable added.
// On a VM where each fresh 4 KB page costs ~15 µs (the kernel's page-fault path is
// paravirtualised), this removes most of an edit's page faults (`bendrt btf edit` of a
// UBO2014-size BTF: 56 k faults -> 23 k). Where THP is off, or glibc is older, nothing changes.
#pragma once

namespace bendrt {

// Re-executes /proc/self/exe with GLIBC_TUNABLES extended by glibc.malloc.hugetlb=1, unless it
// is already set, BENDRT_NO_HUGE_PAGES is set, glibc is too old or the kernel's THP mode is
// "never". Returns only when it did not re-execute (or the exec failed).
void ReexecWithHugePageMalloc(char **argv);

}  // namespace bendrt
