// FactorMatrix: one factor of a factorised BTF channel — U (one row per light x view pair) or
// SxV (one row per texel) — k values per row, row-major as DFMF files store them, in the file's
// precision (half or float). A loaded BTF's factors point into the memory-mapped file: nothing is
// converted or copied, so a BTF occupies about its file size; built and edited BTFs own theirs.
// The kernels read half rows with F16C (checked at run time) and have a portable fallback.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

namespace bendrt {

class FactorMatrix {
  public:
    enum class Scalar : uint8_t { Half, Float };
    FactorMatrix() = default;
    // Owned values, stored as `scalar` (Half rounds them as the DFMF writer would).
    static FactorMatrix FromFloats(std::vector<float> values, size_t rows, uint32_t k, Scalar scalar);
    // A view of rows * k values at `data` (any alignment), kept alive by `owner`.
    static FactorMatrix View(std::shared_ptr<const void> owner, const void *data, size_t rows, uint32_t k, Scalar scalar);

    size_t Rows() const { return rows_; }
    uint32_t K() const { return k_; }
    Scalar Type() const { return scalar_; }
    size_t ScalarBytes() const { return scalar_ == Scalar::Half ? 2 : 4; }
    const void *Row(size_t r) const { return bytes_ + r * k_ * ScalarBytes(); }
    float At(size_t r, uint32_t j) const;
    // All values as floats (row-major); column j (Rows() values).
    std::vector<float> ToFloats() const;
    void Column(uint32_t j, float *out) const;
    // Every column (k planes of Rows() values), in one pass over the rows.
    std::vector<std::vector<float>> Columns() const;
    // An owned matrix from k columns of `rows` values each (the inverse of Columns).
    static FactorMatrix FromColumns(const std::vector<const float *> &columns, size_t rows, Scalar scalar);

  private:
    std::shared_ptr<const void> owner_;
    const uint8_t *bytes_ = nullptr;
    size_t rows_ = 0;
    uint32_t k_ = 0;
    Scalar scalar_ = Scalar::Float;
};

// Asks the cache for rows[0..n) of m (issued for every row an evaluation reads before the
// first is used, so that their misses overlap instead of queueing behind each other).
void PrefetchRows(const FactorMatrix &m, const size_t *rows, int n);
// out[j] = sum_i w[i] rows[i][j] for j < k: rows of one matrix, interpolated.
void WeightedRowSum(const FactorMatrix &m, const size_t *rows, const float *w, int n, float *out);
// sum_j (sum_i w[i] rows[i][j]) s[j]: interpolated rows of m dotted with a float row s.
float WeightedRowsDot(const FactorMatrix &m, const size_t *rows, const float *w, int n, const float *s);
// The index of the first non-finite value among n halves (or floats) at p, or n. In parallel.
size_t FirstNonFinite(const void *p, size_t n, FactorMatrix::Scalar scalar);
// The kernels in use: "avx2-f16c" where the CPU has AVX2, FMA and F16C, else "portable".
// ForcePortableFactorKernels(true) selects the portable ones (tests run both).
const char *FactorKernels();
void ForcePortableFactorKernels(bool portable);

}  // namespace bendrt
