#include "platform/huge_page_malloc.h"

#include <gnu/libc-version.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

namespace bendrt {

namespace {

bool GlibcHasHugetlbTunable() {
    int major = 0, minor = 0;
    if (std::sscanf(gnu_get_libc_version(), "%d.%d", &major, &minor) != 2) return false;
    return major > 2 || (major == 2 && minor >= 35);
}

bool KernelOffersThp() {
    std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string mode;
    std::getline(in, mode);
    return in && mode.find("[never]") == std::string::npos;
}

}  // namespace

void ReexecWithHugePageMalloc(char **argv) {
    const char *tunables = std::getenv("GLIBC_TUNABLES");
    if (std::getenv("BENDRT_NO_HUGE_PAGES") || (tunables && std::strstr(tunables, "glibc.malloc.hugetlb")))
        return;
    if (!GlibcHasHugetlbTunable() || !KernelOffersThp()) return;
    std::string value = tunables && *tunables ? std::string(tunables) + ":glibc.malloc.hugetlb=1" : "glibc.malloc.hugetlb=1";
    if (setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
    execv("/proc/self/exe", argv);
    // The exec failed (no /proc, say): carry on in this process, with 4 KB pages.
}

}  // namespace bendrt
