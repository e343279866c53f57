// What the CPU we run on can do, checked once at run time: the SIMD kernels (BTF factor rows,
// wavelet filter banks) are compiled for AVX2 alongside a portable version and pick one here.
#pragma once

namespace bendrt {

// F16C and AVX (CPUID leaf 1).
bool CpuHasF16c();
// AVX2 and FMA.
bool CpuHasAvx2Fma();

}  // namespace bendrt
