// FactorMatrix: one factor of a factorised BTF channel — U (one row per light x view pair) or
// SxV (one row per texel) — k values per row, row-major, in the file's precision (half or
// float). Rows are Pitch() bytes apart: K() values as DFMF files store them, or more when the
// rows of several channels' matrices are interleaved (InterleaveRows), so that what one
// evaluation reads of all channels lies side by side. Matrices own or share their storage.
// The kernels read half rows with F16C (checked at run time) and have a portable fallback.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

namespace bendrt {

class MappedFile;

class FactorMatrix {
  public:
    enum class Scalar : uint8_t { Half, Float };
    FactorMatrix() = default;
    // Owned values, stored as `scalar` (Half rounds them as the DFMF writer would).
    static FactorMatrix FromFloats(std::vector<float> values, size_t rows, uint32_t k, Scalar scalar);
    // A view of rows of k values at `data` (any alignment), `pitch` bytes apart (0: packed),
    // kept alive by `owner`.
    static FactorMatrix View(std::shared_ptr<const void> owner, const void *data, size_t rows, uint32_t k, Scalar scalar,
                             size_t pitch = 0);
    // A view of packed rows inside a mapped file: as View, and ReleaseRows can drop its pages.
    static FactorMatrix FileView(std::shared_ptr<const MappedFile> file, const void *data, size_t rows, uint32_t k,
                                 Scalar scalar);

    size_t Rows() const { return rows_; }
    uint32_t K() const { return k_; }
    Scalar Type() const { return scalar_; }
    size_t ScalarBytes() const { return scalar_ == Scalar::Half ? 2 : 4; }
    size_t RowBytes() const { return k_ * ScalarBytes(); }
    size_t Pitch() const { return pitch_; }
    bool Packed() const { return pitch_ == RowBytes(); }  // rows back to back, as in a file
    const void *Row(size_t r) const { return bytes_ + r * pitch_; }
    // Rows [begin, end) of a FileView leave the resident set (MappedFile::Release): for a reader
    // done with them, as InterleaveRows is. The values stay readable. A no-op for other matrices.
    void ReleaseRows(size_t begin, size_t end) const;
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
    const MappedFile *file_ = nullptr;  // FileView: the mapping owner_ keeps alive
    const uint8_t *bytes_ = nullptr;
    size_t rows_ = 0;
    uint32_t k_ = 0;
    size_t pitch_ = 0;
    Scalar scalar_ = Scalar::Float;
};

// The matrices (equal row counts and scalar types) copied into one buffer whose row r holds
// each matrix's row r in turn; the results are views into it (in parallel). Evaluation reads
// the same row of every channel: interleaved, that is one run of memory and one page instead
// of three (BM_BtfEval, BM_BtfSphereRender). Copied in blocks of rows, each block's source rows
// released (ReleaseRows) once copied, so a file's mapping and its interleaved copy are not both
// resident (BM_BtfLoad's peak). blockBytes: the output copied per block (tests make it small to
// run several).
std::vector<FactorMatrix> InterleaveRows(const std::vector<const FactorMatrix *> &matrices,
                                         size_t blockBytes = size_t(16) << 20);
// Matrices from columns (each matrix k columns of `rows` values), written straight into one
// buffer with their rows interleaved as InterleaveRows leaves them: an edit that replaces every
// channel makes its factors in one pass instead of two.
std::vector<FactorMatrix> InterleavedFromColumns(const std::vector<std::vector<const float *>> &matrices, size_t rows,
                                                 FactorMatrix::Scalar scalar);

// Asks the cache for `bytes` from the start of rows[0..n) of m (issued for every row an
// evaluation reads before the first is used, so that their misses overlap instead of queueing
// behind each other); bytes = m.RowBytes(), or m.Pitch() for every channel interleaved with m.
void PrefetchRows(const FactorMatrix &m, const size_t *rows, int n, size_t bytes);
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
