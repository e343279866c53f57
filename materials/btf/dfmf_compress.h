// DFMF compression: a (light x view) x texel matrix factorised by a truncated SVD into
// U (rows x k, angular) and SxV (cols x k, spatial, singular values multiplied in), as the
// UBO2014 files store it. Eigen does the linear algebra: a randomized range finder (Halko,
// Martinsson and Tropp 2011; oversampling 10, two power iterations, QR re-orthonormalisation)
// for large matrices, then an exact SVD of the small projected matrix.
#pragma once
#include <cstdint>
#include <functional>
#include <vector>

#include "materials/btf/ubo2014_file.h"

namespace bendrt {

struct FactorisationResult {
    BtfFactors factors;
    double relativeError;  // ||A - U SxV^T||_F / ||A||_F
};

// A is rows x cols, column-major (A[c * rows + r]), single precision. k <= min(rows, cols).
FactorisationResult FactoriseTruncatedSvd(const std::vector<float> &A, uint32_t rows, uint32_t cols, uint32_t k,
                                          int scalarSize, uint64_t seed = 1);

// The same for matrices too large to hold, given one row at a time (a BTF from per-direction
// images: row = one light/view pair's image, cols = texels), for several matrices at once (the
// channels of one image). Four passes over the rows (range, one power iteration, projection);
// memory: the l x cols projection and cols x l sketch per matrix, l = k + 10. The error is
// ||A − U SxVᵀ||_F / ||A||_F from ||A||² − ||B||² + Σ_{j>k} σ_j² in double precision.
using MatrixRows = std::function<void(uint32_t row, std::vector<std::vector<float>> &values)>;
std::vector<FactorisationResult> FactoriseStreamingSvd(const MatrixRows &rows, uint32_t rowCount, uint32_t cols,
                                                       const std::vector<uint32_t> &k, int scalarSize, uint64_t seed = 1);

}  // namespace bendrt
