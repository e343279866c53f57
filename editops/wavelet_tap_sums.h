// The two inner loops of the Daubechies filter banks (daubechies_wavelet.cpp), as sums over a
// filter's taps of contiguous runs: every step of the 2D transform, along x (in polyphase form)
// and along y (row by row), is one of these once its source runs are laid out.
//
// Why register-blocked: written as one multiply-add pass over memory per tap, the passes were
// load/store bound (three loads and two stores per two multiply-adds). Here each block of
// outputs stays in registers across all taps: one load per tap. A block is two vectors of W
// doubles in GCC's portable vector type, W = 4 for AVX2 and 2 for SSE2, each one register (wider
// types than the instruction set's registers were spilled to the stack: 8 doubles on AVX2 ran
// 3x slower, 4 on SSE2 8x); the independent accumulator chains hide the multiply-add latency.
//
// Only for inclusion by daubechies_wavelet.cpp: always inlined into its per-ISA entry points.
#pragma once
#include <cstring>

namespace bendrt::wavelet {

#define BENDRT_WAVELET_KERNEL [[gnu::always_inline]] inline

// W doubles in one vector of GCC's portable vector type (and the W floats they are loaded from).
template <int W> struct Lanes;
template <> struct Lanes<2> {
    using D = double __attribute__((vector_size(16)));
    using F = float __attribute__((vector_size(8)));
};
template <> struct Lanes<4> {
    using D = double __attribute__((vector_size(32)));
    using F = float __attribute__((vector_size(16)));
};

// Loads and stores through references: vector values passed to or returned from a function
// compiled without AVX would change its ABI (clang warns), although these are always inlined.
template <int W> BENDRT_WAVELET_KERNEL void Load(typename Lanes<W>::D &v, const double *p) {
    std::memcpy(&v, p, sizeof v);
}
template <int W> BENDRT_WAVELET_KERNEL void Load(typename Lanes<W>::D &v, const float *p) {
    typename Lanes<W>::F f;
    std::memcpy(&f, p, sizeof f);
    v = __builtin_convertvector(f, typename Lanes<W>::D);
}
template <int W> BENDRT_WAVELET_KERNEL void Store(double *p, const typename Lanes<W>::D &v) {
    std::memcpy(p, &v, sizeof v);
}

// lo[x] = sum_j cl[j] src[j][x] and hi[x] = sum_j ch[j] src[j][x] for x < count (taps >= 1):
// one analysis step, a low-pass and a high-pass output from the same source runs.
template <int W, typename T>
BENDRT_WAVELET_KERNEL void TwoFilterSums(const T *const *src, const double *cl, const double *ch, int taps, int count,
                                         double *lo, double *hi) {
    using D = typename Lanes<W>::D;
    int x = 0;
    for (; x + 2 * W <= count; x += 2 * W) {  // two blocks of W: four independent accumulator chains
        D v0, v1;
        Load<W>(v0, src[0] + x);
        Load<W>(v1, src[0] + x + W);
        D a0 = cl[0] * v0, a1 = cl[0] * v1, d0 = ch[0] * v0, d1 = ch[0] * v1;
        for (int j = 1; j < taps; ++j) {
            Load<W>(v0, src[j] + x);
            Load<W>(v1, src[j] + x + W);
            a0 += cl[j] * v0;
            a1 += cl[j] * v1;
            d0 += ch[j] * v0;
            d1 += ch[j] * v1;
        }
        Store<W>(lo + x, a0);
        Store<W>(lo + x + W, a1);
        Store<W>(hi + x, d0);
        Store<W>(hi + x + W, d1);
    }
    for (; x < count; ++x) {
        double a = cl[0] * src[0][x], d = ch[0] * src[0][x];
        for (int j = 1; j < taps; ++j) {
            a += cl[j] * src[j][x];
            d += ch[j] * src[j][x];
        }
        lo[x] = a;
        hi[x] = d;
    }
}

// out[x] = sum_j (cl[j] lo[j][x] + ch[j] hi[j][x]) for x < count; zeros where taps == 0: one
// synthesis step, a low-pass and a high-pass input combined.
template <int W, typename TL, typename TH>
BENDRT_WAVELET_KERNEL void CombinedTapSums(const TL *const *lo, const TH *const *hi, const double *cl,
                                           const double *ch, int taps, int count, double *out) {
    using D = typename Lanes<W>::D;
    if (taps == 0) {
        for (int x = 0; x < count; ++x) out[x] = 0.0;
        return;
    }
    int x = 0;
    for (; x + 2 * W <= count; x += 2 * W) {  // low and high kept apart: four chains
        D l0, l1, h0, h1;
        Load<W>(l0, lo[0] + x);
        Load<W>(l1, lo[0] + x + W);
        Load<W>(h0, hi[0] + x);
        Load<W>(h1, hi[0] + x + W);
        D a0 = cl[0] * l0, a1 = cl[0] * l1, b0 = ch[0] * h0, b1 = ch[0] * h1;
        for (int j = 1; j < taps; ++j) {
            Load<W>(l0, lo[j] + x);
            Load<W>(l1, lo[j] + x + W);
            Load<W>(h0, hi[j] + x);
            Load<W>(h1, hi[j] + x + W);
            a0 += cl[j] * l0;
            a1 += cl[j] * l1;
            b0 += ch[j] * h0;
            b1 += ch[j] * h1;
        }
        Store<W>(out + x, a0 + b0);
        Store<W>(out + x + W, a1 + b1);
    }
    for (; x < count; ++x) {
        double a = cl[0] * lo[0][x] + ch[0] * hi[0][x];
        for (int j = 1; j < taps; ++j) a += cl[j] * lo[j][x] + ch[j] * hi[j][x];
        out[x] = a;
    }
}

}  // namespace bendrt::wavelet
