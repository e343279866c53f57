// The first two dimensions of the Sobol' (0,2)-sequence with Owen scrambling, shared by the
// samplers that pad 2D Sobol' points across dimensions (zsobol, paddedsobol).
#pragma once
#include <array>
#include <cstdint>

#include "core/rng.h"

namespace bendrt {

inline uint32_t ReverseBits32(uint32_t n) {
    n = __builtin_bswap32(n);
    n = ((n & 0x0f0f0f0f) << 4) | ((n & 0xf0f0f0f0) >> 4);
    n = ((n & 0x33333333) << 2) | ((n & 0xcccccccc) >> 2);
    n = ((n & 0x55555555) << 1) | ((n & 0xaaaaaaaa) >> 1);
    return n;
}

// Laine-Karras style hashing of a bit-reversed value: with the reversals around it, a
// nested uniform (Owen) scramble of v.
inline uint32_t OwenScrambleReversed(uint32_t v, uint32_t seed) {
    v ^= v * 0x3d20adea;
    v += seed;
    v *= (seed >> 16) | 1;
    v ^= v * 0x05526c56;
    v ^= v * 0x53a22864;
    return ReverseBits32(v);
}
inline uint32_t FastOwenScrambleInline(uint32_t v, uint32_t seed) {
    return OwenScrambleReversed(ReverseBits32(v), seed);
}
// Dimension 0 is the van der Corput sequence, ReverseBits32(a); Owen scrambling starts by
// reversing the bits again, so the two reversals cancel.
inline uint32_t OwenScrambledDim0(uint64_t a, uint32_t seed) {
    return OwenScrambleReversed(uint32_t(a), seed);
}
// Per-dimension scrambling seeds (pbrt-v4 hashes (dimension, seed) with MurmurHash).
inline uint64_t DimensionSeed(int dimension, int seed) {
    return MixBits((uint64_t(uint32_t(dimension)) << 32) ^ uint64_t(uint32_t(seed)) ^ 0x9e3779b97f4a7c15ull);
}
// Dimension 1 through a byte-wise table of the XOR of its generator columns.
inline uint32_t SobolDim1(uint64_t a) {
    static const auto table = [] {
        std::array<std::array<uint32_t, 256>, 8> t{};
        uint32_t col[64];
        col[0] = 0x80000000u;
        // Columns past 32 keep the recurrence; their low bits fall off the 32-bit fixed point.
        for (int i = 1; i < 64; ++i) col[i] = col[i - 1] ^ (col[i - 1] >> 1);
        for (int byte = 0; byte < 8; ++byte)
            for (int v = 0; v < 256; ++v) {
                uint32_t r = 0;
                for (int bit = 0; bit < 8; ++bit)
                    if (v & (1 << bit)) r ^= col[byte * 8 + bit];
                t[byte][v] = r;
            }
        return t;
    }();
    uint32_t r = 0;
    for (int byte = 0; a; ++byte, a >>= 8) r ^= table[byte][a & 0xff];
    return r;
}


}  // namespace bendrt
