#include "renderer/samplers/sobol_sequence.h"

#include <array>
#include <boost/random/sobol.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "renderer/samplers/sobol_2d.h"

namespace bendrt {

namespace {

// Boost's engine walks the sequence in Gray-code order, point n being the XOR of the columns
// selected by n ^ (n >> 1); two consecutive points 2^k - 1 and 2^k differ in column k alone,
// so each column is read off the engine's public interface (seed jumps to any position).
std::vector<uint32_t> BuildSobolMatrices() {
    boost::random::sobol_engine<uint64_t, 64> engine(kSobolDimensions);
    std::vector<uint32_t> columns(size_t(kSobolDimensions) * kSobolMatrixSize);
    std::vector<uint64_t> before(kSobolDimensions);
    for (int k = 0; k < kSobolMatrixSize; ++k) {
        // After seed(s) the engine's next point is point s + 1 (point 0, the origin, is never output).
        if (k > 0) {
            engine.seed((uint64_t(1) << k) - 2);
            for (int d = 0; d < kSobolDimensions; ++d) before[size_t(d)] = engine();
        }
        engine.seed((uint64_t(1) << k) - 1);
        for (int d = 0; d < kSobolDimensions; ++d)
            columns[size_t(d) * kSobolMatrixSize + size_t(k)] = uint32_t((before[size_t(d)] ^ engine()) >> 32);
    }
    return columns;
}

const std::vector<uint32_t> &SobolMatrices() {
    static const std::vector<uint32_t> matrices = BuildSobolMatrices();
    return matrices;
}

}  // namespace

uint32_t SobolMatrixColumn(int dimension, int column) {
    return SobolMatrices()[size_t(dimension) * kSobolMatrixSize + size_t(column)];
}

uint32_t SobolSampleBits(uint64_t index, int dimension) {
    const uint32_t *m = SobolMatrices().data() + size_t(dimension) * kSobolMatrixSize;
    uint32_t v = 0;
    for (int c = 0; index != 0 && c < kSobolMatrixSize; index >>= 1, ++c)
        if (index & 1) v ^= m[c];
    return v;
}

uint32_t RandomizeSobol(uint32_t v, SobolRandomization r, uint32_t hash) {
    switch (r) {
    case SobolRandomization::None: return v;
    case SobolRandomization::PermuteDigits: return v ^ hash;  // a random permutation of each binary digit
    case SobolRandomization::FastOwen: return FastOwenScrambleInline(v, hash);
    case SobolRandomization::Owen: return OwenScramble(v, hash);
    }
    return v;
}

SobolPixelIndex::SobolPixelIndex(int log2Scale) : m_(log2Scale) {
    if (m_ < 0 || 2 * m_ > 2 * 26)
        throw std::invalid_argument("sobol sampler: image side 2^" + std::to_string(m_) + " is larger than 2^26");
    const int n = 2 * m_;
    if (n == 0) return;
    // Column c of the system: the pixel word (top m bits of dimension 0, then of dimension 1)
    // that index bit c alone produces. Gauss-Jordan elimination on [A | I] over GF(2), rows
    // held as bit masks, gives A^-1.
    auto pixelWord = [&](uint32_t x, uint32_t y) { return (uint64_t(x >> (32 - m_)) << m_) | (y >> (32 - m_)); };
    std::vector<uint64_t> rowsA(size_t(n), 0), rowsInv(size_t(n), 0);
    for (int c = 0; c < n; ++c) {
        uint64_t w = pixelWord(SobolMatrixColumn(0, c), SobolMatrixColumn(1, c));
        for (int r = 0; r < n; ++r)
            if (w >> r & 1) rowsA[size_t(r)] |= uint64_t(1) << c;
    }
    for (int r = 0; r < n; ++r) rowsInv[size_t(r)] = uint64_t(1) << r;
    for (int c = 0; c < n; ++c) {
        int pivot = c;
        while (pivot < n && !(rowsA[size_t(pivot)] >> c & 1)) ++pivot;
        if (pivot == n) throw std::logic_error("sobol sampler: the first two generator matrices are singular");
        std::swap(rowsA[size_t(c)], rowsA[size_t(pivot)]);
        std::swap(rowsInv[size_t(c)], rowsInv[size_t(pivot)]);
        for (int r = 0; r < n; ++r)
            if (r != c && (rowsA[size_t(r)] >> c & 1)) {
                rowsA[size_t(r)] ^= rowsA[size_t(c)];
                rowsInv[size_t(r)] ^= rowsInv[size_t(c)];
            }
    }
    // Row r of A^-1 gives index bit r; inverse_[c] collects column c (the index bits pixel bit c sets).
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c)
            if (rowsInv[size_t(r)] >> c & 1) inverse_[c] |= uint64_t(1) << r;
}

uint64_t SobolPixelIndex::operator()(uint64_t sampleIndex, Point2i pixel) const {
    if (m_ == 0) return sampleIndex;
    const int n = 2 * m_;
    uint64_t high = sampleIndex << n;
    // The high index bits move the pixel too; what the low bits must produce is the target XOR that.
    uint32_t hx = SobolSampleBits(high, 0), hy = SobolSampleBits(high, 1);
    uint64_t target = ((uint64_t(uint32_t(pixel.x)) << m_) | uint32_t(pixel.y)) ^
                      ((uint64_t(hx >> (32 - m_)) << m_) | (hy >> (32 - m_)));
    uint64_t low = 0;
    for (int c = 0; target != 0; target >>= 1, ++c)
        if (target & 1) low ^= inverse_[c];
    return high | low;
}

}  // namespace bendrt
