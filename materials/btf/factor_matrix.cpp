#include "materials/btf/factor_matrix.h"

#include <immintrin.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <stdexcept>

#include "core/mapped_file.h"
#include "core/page_buffer.h"
#include "materials/btf/ubo2014_file.h"
#include "platform/cpu_features.h"

namespace bendrt {

namespace {

// AVX2 + FMA + F16C, checked once (clang's __builtin_cpu_supports does not know "f16c").
bool CpuHasAvx2F16c() {
    static const bool yes = CpuHasF16c() && CpuHasAvx2Fma();
    return yes;
}

std::atomic<bool> forcePortable{false};

bool UseAvx2() { return CpuHasAvx2F16c() && !forcePortable.load(std::memory_order_relaxed); }

template <bool Half> inline float LoadScalar(const uint8_t *row, uint32_t j) {
    if constexpr (Half) {
        uint16_t h;
        std::memcpy(&h, row + 2 * size_t(j), 2);
        return HalfToFloat(h);
    } else {
        float f;
        std::memcpy(&f, row + 4 * size_t(j), 4);
        return f;
    }
}

// Eight values from column j on; `left` < 8 reads only that many (the rest zero), so the tail of
// a row needs no scalar loop.
template <bool Half>
__attribute__((target("avx2,fma,f16c"))) inline __m256 Load8(const uint8_t *row, uint32_t j, uint32_t left = 8) {
    if (left < 8) {
        alignas(32) uint8_t tmp[32] = {};
        std::memcpy(tmp, row + (Half ? 2 : 4) * size_t(j), left * (Half ? 2 : 4));
        return Load8<Half>(tmp, 0);
    }
    if constexpr (Half)
        return _mm256_cvtph_ps(_mm_loadu_si128(reinterpret_cast<const __m128i *>(row + 2 * size_t(j))));
    else
        return _mm256_loadu_ps(reinterpret_cast<const float *>(row + 4 * size_t(j)));
}

__attribute__((target("avx2,fma,f16c"))) inline __m256 LoadFloats8(const float *s, uint32_t left) {
    if (left >= 8) return _mm256_loadu_ps(s);
    alignas(32) float tmp[8] = {};
    std::memcpy(tmp, s, left * 4);
    return _mm256_load_ps(tmp);
}

__attribute__((target("avx2,fma,f16c"))) inline float HorizontalSum(__m256 v) {
    __m128 h = _mm_add_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
    h = _mm_add_ps(h, _mm_movehl_ps(h, h));
    h = _mm_add_ss(h, _mm_shuffle_ps(h, h, 1));
    return _mm_cvtss_f32(h);
}

// Lanes [0, 8 - left) zero and the last `left` set: the mask of a row's last block when it is
// read as the 8 values ending at the row's end (overlapping the block before it).
alignas(32) constexpr int32_t kTailMaskBits[16] = {0, 0, 0, 0, 0, 0, 0, 0, -1, -1, -1, -1, -1, -1, -1, -1};
__attribute__((target("avx2,fma,f16c"))) inline __m256 TailMask(uint32_t left) {
    return _mm256_castsi256_ps(_mm256_loadu_si256(reinterpret_cast<const __m256i *>(kTailMaskBits + left)));
}

// Why the tails overlap: a partial block copied through a zeroed buffer (memset: rep stos, slow
// to start on AMD) was 13 % of the evaluation in a render; rows of k >= 8 values instead read
// their last 8 values in place.
template <bool Half>
__attribute__((target("avx2,fma,f16c"))) inline __m256 WeightedBlock(const uint8_t *const *r, const float *w, int n,
                                                                     uint32_t j, uint32_t left = 8) {
    __m256 acc = _mm256_mul_ps(_mm256_set1_ps(w[0]), Load8<Half>(r[0], j, left));
    for (int i = 1; i < n; ++i) acc = _mm256_fmadd_ps(_mm256_set1_ps(w[i]), Load8<Half>(r[i], j, left), acc);
    return acc;
}

template <bool Half>
__attribute__((target("avx2,fma,f16c"))) void RowSumAvx2(const uint8_t *const *r, const float *w, int n, uint32_t k,
                                                         float *out) {
    uint32_t j = 0;
    for (; j + 8 <= k; j += 8) _mm256_storeu_ps(out + j, WeightedBlock<Half>(r, w, n, j));
    if (j == k) return;
    if (k >= 8) {  // the last 8 columns again: the overlap is rewritten with the same values
        _mm256_storeu_ps(out + k - 8, WeightedBlock<Half>(r, w, n, k - 8));
        return;
    }
    alignas(32) float tmp[8];
    _mm256_store_ps(tmp, WeightedBlock<Half>(r, w, n, 0, k));
    std::memcpy(out, tmp, k * 4);
}

// N rows, each dotted with s in its own accumulator (N independent FMA chains), weighted at the end.
template <bool Half, int N>
__attribute__((target("avx2,fma,f16c"))) float RowsDotAvx2N(const uint8_t *const *r, const float *w, uint32_t k,
                                                            const float *s) {
    __m256 acc[N];
#pragma GCC unroll 16
    for (int i = 0; i < N; ++i) acc[i] = _mm256_setzero_ps();
    uint32_t j = 0;
    for (; j + 8 <= k; j += 8) {
        const __m256 sv = _mm256_loadu_ps(s + j);
#pragma GCC unroll 16
        for (int i = 0; i < N; ++i) acc[i] = _mm256_fmadd_ps(Load8<Half>(r[i], j), sv, acc[i]);
    }
    if (j < k) {
        const uint32_t left = k - j;
        // k >= 8: the 8 values ending at k, with s masked to the `left` new ones.
        const __m256 sv = k >= 8 ? _mm256_and_ps(_mm256_loadu_ps(s + k - 8), TailMask(left)) : LoadFloats8(s, left);
        const uint32_t from = k >= 8 ? k - 8 : 0, count = k >= 8 ? 8 : left;
#pragma GCC unroll 16
        for (int i = 0; i < N; ++i) acc[i] = _mm256_fmadd_ps(Load8<Half>(r[i], from, count), sv, acc[i]);
    }
    __m256 total = _mm256_mul_ps(_mm256_set1_ps(w[0]), acc[0]);
#pragma GCC unroll 16
    for (int i = 1; i < N; ++i) total = _mm256_fmadd_ps(_mm256_set1_ps(w[i]), acc[i], total);
    return HorizontalSum(total);
}

template <bool Half>
__attribute__((target("avx2,fma,f16c"))) float RowsDotAvx2(const uint8_t *const *r, const float *w, int n, uint32_t k,
                                                           const float *s) {
    switch (n) {
    case 1: return RowsDotAvx2N<Half, 1>(r, w, k, s);
    case 2: return RowsDotAvx2N<Half, 2>(r, w, k, s);
    case 3: return RowsDotAvx2N<Half, 3>(r, w, k, s);
    case 4: return RowsDotAvx2N<Half, 4>(r, w, k, s);
    case 6: return RowsDotAvx2N<Half, 6>(r, w, k, s);
    case 9: return RowsDotAvx2N<Half, 9>(r, w, k, s);
    default: {  // 5, 7, 8 and more: in groups
        float sum = 0;
        int i = 0;
        for (; i + 3 <= n; i += 3) sum += RowsDotAvx2N<Half, 3>(r + i, w + i, k, s);
        for (; i < n; ++i) sum += RowsDotAvx2N<Half, 1>(r + i, w + i, k, s);
        return sum;
    }
    }
}

template <bool Half> void RowSumPortable(const uint8_t *const *r, const float *w, int n, uint32_t k, float *out) {
    for (uint32_t j = 0; j < k; ++j) {
        float a = 0;
        for (int i = 0; i < n; ++i) a += w[i] * LoadScalar<Half>(r[i], j);
        out[j] = a;
    }
}

template <bool Half> float RowsDotPortable(const uint8_t *const *r, const float *w, int n, uint32_t k, const float *s) {
    float sum = 0;
    for (uint32_t j = 0; j < k; ++j) {
        float u = 0;
        for (int i = 0; i < n; ++i) u += w[i] * LoadScalar<Half>(r[i], j);
        sum += u * s[j];
    }
    return sum;
}

constexpr int kMaxRows = 16;

}  // namespace

const char *FactorKernels() { return UseAvx2() ? "avx2-f16c" : "portable"; }

void ForcePortableFactorKernels(bool portable) { forcePortable = portable; }

FactorMatrix FactorMatrix::FromFloats(std::vector<float> values, size_t rows, uint32_t k, Scalar scalar) {
    FactorMatrix m;
    m.rows_ = rows;
    m.k_ = k;
    m.scalar_ = scalar;
    m.pitch_ = m.RowBytes();
    if (scalar == Scalar::Float) {
        auto owned = std::make_shared<std::vector<float>>(std::move(values));
        m.bytes_ = reinterpret_cast<const uint8_t *>(owned->data());
        m.owner_ = owned;
    } else {
        auto owned = std::make_shared<std::vector<uint16_t>>(values.size());
        uint16_t *h = owned->data();
        tbb::parallel_for(size_t(0), values.size(), size_t(1) << 16, [&](size_t i) {
            for (size_t e = std::min(values.size(), i + (size_t(1) << 16)); i < e; ++i) h[i] = FloatToHalf(values[i]);
        });
        m.bytes_ = reinterpret_cast<const uint8_t *>(owned->data());
        m.owner_ = owned;
    }
    return m;
}

FactorMatrix FactorMatrix::View(std::shared_ptr<const void> owner, const void *data, size_t rows, uint32_t k,
                                Scalar scalar, size_t pitch) {
    FactorMatrix m;
    m.owner_ = std::move(owner);
    m.bytes_ = static_cast<const uint8_t *>(data);
    m.rows_ = rows;
    m.k_ = k;
    m.scalar_ = scalar;
    m.pitch_ = pitch ? pitch : m.RowBytes();
    return m;
}

FactorMatrix FactorMatrix::FileView(std::shared_ptr<const MappedFile> file, const void *data, size_t rows, uint32_t k,
                                    Scalar scalar) {
    const MappedFile *f = file.get();
    FactorMatrix m = View(std::move(file), data, rows, k, scalar);
    m.file_ = f;
    return m;
}

void FactorMatrix::ReleaseRows(size_t begin, size_t end) const {
    if (file_ && begin < end) file_->Release(Row(begin), (end - begin) * pitch_);
}

std::vector<FactorMatrix> InterleaveRows(const std::vector<const FactorMatrix *> &ms, size_t blockBytes) {
    size_t pitch = 0;
    for (const FactorMatrix *m : ms) {
        if (m->Rows() != ms[0]->Rows() || m->Type() != ms[0]->Type())
            throw std::invalid_argument("InterleaveRows: matrices of different row counts or types");
        pitch += m->RowBytes();
    }
    const size_t rows = ms.empty() ? 0 : ms[0]->Rows();
    // Uninitialised: every byte is copied below, in parallel (zero-filling it first was 15 % of a
    // `btf edit`, on one thread).
    std::shared_ptr<uint8_t[]> owned = AllocatePageBuffer(rows * pitch);
    uint8_t *base = owned.get();
    // Blocks of blockBytes of output: what is resident of the sources at once.
    const size_t block = std::max<size_t>(1, blockBytes / std::max<size_t>(pitch, 1));
    for (size_t b0 = 0; b0 < rows; b0 += block) {
        const size_t b1 = std::min(rows, b0 + block);
        tbb::parallel_for(b0, b1, size_t(1024), [&](size_t r) {
            for (size_t e = std::min(b1, r + 1024); r < e; ++r) {
                uint8_t *dst = base + r * pitch;
                for (const FactorMatrix *m : ms) {
                    std::memcpy(dst, m->Row(r), m->RowBytes());
                    dst += m->RowBytes();
                }
            }
        });
        // Every row copied so far, so that a page two blocks share goes with the second.
        for (const FactorMatrix *m : ms) m->ReleaseRows(0, b1);
    }
    std::vector<FactorMatrix> out;
    size_t offset = 0;
    for (const FactorMatrix *m : ms) {
        out.push_back(FactorMatrix::View(owned, base + offset, rows, m->K(), m->Type(), pitch));
        offset += m->RowBytes();
    }
    return out;
}

float FactorMatrix::At(size_t r, uint32_t j) const {
    const uint8_t *row = static_cast<const uint8_t *>(Row(r));
    return scalar_ == Scalar::Half ? LoadScalar<true>(row, j) : LoadScalar<false>(row, j);
}

std::vector<float> FactorMatrix::ToFloats() const {
    std::vector<float> out(rows_ * k_);
    tbb::parallel_for(size_t(0), rows_, [&](size_t r) {
        for (uint32_t j = 0; j < k_; ++j) out[r * k_ + j] = At(r, j);
    });
    return out;
}

void FactorMatrix::Column(uint32_t j, float *out) const {
    tbb::parallel_for(size_t(0), rows_, size_t(4096), [&](size_t r) {
        for (size_t e = std::min(rows_, r + 4096); r < e; ++r) out[r] = At(r, j);
    });
}

std::vector<std::vector<float>> FactorMatrix::Columns() const {
    std::vector<std::vector<float>> out(k_);
    tbb::parallel_for(uint32_t(0), k_, [&](uint32_t j) { out[j].resize(rows_); });
    // Blocks of rows small enough to stay in cache: read once (row by row), written column by
    // column, so every store stream is sequential (row-outer order scattered each row's values
    // over k pages: 4x slower, measured in BM_BtfEditProcess).
    constexpr size_t kBlock = 64;
    tbb::parallel_for(size_t(0), (rows_ + kBlock - 1) / kBlock, [&](size_t b) {
        const size_t r0 = b * kBlock, r1 = std::min(rows_, r0 + kBlock);
        for (uint32_t j = 0; j < k_; ++j) {
            float *dst = out[j].data();
            if (scalar_ == Scalar::Half)
                for (size_t r = r0; r < r1; ++r) dst[r] = LoadScalar<true>(static_cast<const uint8_t *>(Row(r)), j);
            else
                for (size_t r = r0; r < r1; ++r) dst[r] = LoadScalar<false>(static_cast<const uint8_t *>(Row(r)), j);
        }
    });
    return out;
}

FactorMatrix FactorMatrix::FromColumns(const std::vector<const float *> &columns, size_t rows, Scalar scalar) {
    return InterleavedFromColumns({columns}, rows, scalar)[0];
}

std::vector<FactorMatrix> InterleavedFromColumns(const std::vector<std::vector<const float *>> &matrices, size_t rows,
                                                 FactorMatrix::Scalar scalar) {
    uint32_t pitchValues = 0;
    std::vector<uint32_t> offsets;
    for (const auto &columns : matrices) {
        offsets.push_back(pitchValues);
        pitchValues += uint32_t(columns.size());
    }
    const size_t bytes = scalar == FactorMatrix::Scalar::Half ? 2 : 4;
    // Uninitialised: every value is written below, in parallel.
    std::shared_ptr<uint8_t[]> owned = AllocatePageBuffer(rows * pitchValues * bytes);
    auto fill = [&](auto *data) {  // in cache-sized row blocks, column by column (see Columns)
        constexpr size_t kBlock = 64;
        tbb::parallel_for(size_t(0), (rows + kBlock - 1) / kBlock, [&](size_t b) {
            const size_t r0 = b * kBlock, r1 = std::min(rows, r0 + kBlock);
            for (size_t m = 0; m < matrices.size(); ++m)
                for (uint32_t j = 0; j < matrices[m].size(); ++j) {
                    const float *src = matrices[m][j];
                    auto *dst = data + offsets[m] + j;
                    for (size_t r = r0; r < r1; ++r) {
                        if constexpr (sizeof(*data) == 2) dst[r * pitchValues] = FloatToHalf(src[r]);
                        else dst[r * pitchValues] = src[r];
                    }
                }
        });
    };
    if (scalar == FactorMatrix::Scalar::Half) fill(reinterpret_cast<uint16_t *>(owned.get()));
    else fill(reinterpret_cast<float *>(owned.get()));
    std::vector<FactorMatrix> out;
    for (size_t m = 0; m < matrices.size(); ++m)
        out.push_back(FactorMatrix::View(owned, owned.get() + offsets[m] * bytes, rows, uint32_t(matrices[m].size()), scalar,
                                         pitchValues * bytes));
    return out;
}

void PrefetchRows(const FactorMatrix &m, const size_t *rows, int n, size_t bytes) {
    for (int i = 0; i < n; ++i) {
        const char *p = static_cast<const char *>(m.Row(rows[i]));
        for (size_t b = 0; b < bytes; b += 64) __builtin_prefetch(p + b);
        __builtin_prefetch(p + bytes - 1);
    }
}

void WeightedRowSum(const FactorMatrix &m, const size_t *rows, const float *w, int n, float *out) {
    const uint8_t *r[kMaxRows];
    for (int i = 0; i < n; ++i) r[i] = static_cast<const uint8_t *>(m.Row(rows[i]));
    const bool half = m.Type() == FactorMatrix::Scalar::Half;
    if (UseAvx2()) half ? RowSumAvx2<true>(r, w, n, m.K(), out) : RowSumAvx2<false>(r, w, n, m.K(), out);
    else half ? RowSumPortable<true>(r, w, n, m.K(), out) : RowSumPortable<false>(r, w, n, m.K(), out);
}

float WeightedRowsDot(const FactorMatrix &m, const size_t *rows, const float *w, int n, const float *s) {
    const uint8_t *r[kMaxRows];
    for (int i = 0; i < n; ++i) r[i] = static_cast<const uint8_t *>(m.Row(rows[i]));
    const bool half = m.Type() == FactorMatrix::Scalar::Half;
    if (UseAvx2()) return half ? RowsDotAvx2<true>(r, w, n, m.K(), s) : RowsDotAvx2<false>(r, w, n, m.K(), s);
    return half ? RowsDotPortable<true>(r, w, n, m.K(), s) : RowsDotPortable<false>(r, w, n, m.K(), s);
}

size_t FirstNonFinite(const void *data, size_t n, FactorMatrix::Scalar scalar) {
    const uint8_t *p = static_cast<const uint8_t *>(data);
    const bool half = scalar == FactorMatrix::Scalar::Half;
    constexpr size_t kChunk = size_t(1) << 18;
    std::atomic<size_t> first{n};
    tbb::parallel_for(size_t(0), (n + kChunk - 1) / kChunk, [&](size_t c) {
        const size_t b = c * kChunk, e = std::min(n, b + kChunk);
        // A branch-free pass (vectorised) finds whether the chunk has one; only then its index.
        unsigned bad = 0;
        if (half) {
            for (size_t i = b; i < e; ++i) {
                uint16_t h;
                std::memcpy(&h, p + 2 * i, 2);
                bad |= (h & 0x7c00u) == 0x7c00u;
            }
        } else {
            for (size_t i = b; i < e; ++i) {
                uint32_t f;
                std::memcpy(&f, p + 4 * i, 4);
                bad |= (f & 0x7f800000u) == 0x7f800000u;
            }
        }
        if (!bad) return;
        for (size_t i = b; i < e; ++i) {
            bool nf;
            if (half) {
                uint16_t h;
                std::memcpy(&h, p + 2 * i, 2);
                nf = (h & 0x7c00u) == 0x7c00u;
            } else {
                uint32_t f;
                std::memcpy(&f, p + 4 * i, 4);
                nf = (f & 0x7f800000u) == 0x7f800000u;
            }
            if (nf) {
                size_t cur = first.load();
                while (i < cur && !first.compare_exchange_weak(cur, i)) {}
                return;
            }
        }
    });
    return first.load();
}

}  // namespace bendrt
