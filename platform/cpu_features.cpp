#include "platform/cpu_features.h"

#include <cpuid.h>

namespace bendrt {

bool CpuHasF16c() {
    unsigned eax, ebx, ecx, edx;
    if (!__get_cpuid(1, &eax, &ebx, &ecx, &edx)) return false;
    return (ecx & (1u << 29)) && (ecx & (1u << 28));  // F16C, AVX
}

bool CpuHasAvx2Fma() {
    static const bool yes = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    return yes;
}

}  // namespace bendrt
