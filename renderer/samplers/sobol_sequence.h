// The Sobol' sequence in 1024 dimensions, as pbrt-v4's global SobolSampler draws it: generator
// matrices from Joe and Kuo's direction numbers (new-joe-kuo-6.21201, through Boost.Random's
// table), the four randomisations pbrt-v4 offers, and the inverse that finds the index of the
// n-th sample falling in a pixel (the first two dimensions, scaled, are the film position).
#pragma once
#include <cstdint>

#include "core/rng.h"

namespace bendrt {

constexpr int kSobolDimensions = 1024;
// Index bits per dimension: pixels x samples of up to 2^52 in one image.
constexpr int kSobolMatrixSize = 52;

enum class SobolRandomization { None, PermuteDigits, FastOwen, Owen };

// Column c of dimension d's generator matrix, as a 32-bit fixed-point fraction (bit 31 = 1/2).
uint32_t SobolMatrixColumn(int dimension, int column);

// The unrandomised value of sample `index` in `dimension`, 32-bit fixed point.
uint32_t SobolSampleBits(uint64_t index, int dimension);

// Nested uniform (Owen) scrambling: bit 31-b flips by a hash of the b bits above it, so every
// elementary interval is permuted as a whole and the net structure survives.
inline uint32_t OwenScramble(uint32_t v, uint32_t seed) {
    if (seed & 1) v ^= 1u << 31;
    for (int b = 1; b < 32; ++b) {
        uint32_t above = v & (~0u << (32 - b));
        if (uint32_t(MixBits(above ^ seed)) & (1u << b)) v ^= 1u << (31 - b);
    }
    return v;
}

uint32_t RandomizeSobol(uint32_t v, SobolRandomization r, uint32_t hash);

inline float SobolSample(uint64_t index, int dimension, SobolRandomization r, uint32_t hash) {
    uint32_t v = RandomizeSobol(SobolSampleBits(index, dimension), r, hash);
    return v * 0x1p-32f < OneMinusEpsilon ? v * 0x1p-32f : OneMinusEpsilon;
}

// For an image of 2^log2Scale x 2^log2Scale pixels: the index of the `sampleIndex`-th Sobol' point
// whose first two dimensions, times 2^log2Scale, fall in `pixel`. The low 2*log2Scale bits of the
// index are the solution of a linear system over GF(2) (the top log2Scale bits of dimensions 0
// and 1 as a function of those index bits), solved once per scale.
class SobolPixelIndex {
  public:
    explicit SobolPixelIndex(int log2Scale);
    uint64_t operator()(uint64_t sampleIndex, Point2i pixel) const;
    int Log2Scale() const { return m_; }

  private:
    int m_;
    // inverse_[c]: the low index bits that set bit c of the packed (x << m | y) pixel word alone.
    uint64_t inverse_[2 * 26] = {};
};

}  // namespace bendrt
