// DFMF compression: a (light x view) x texel matrix factorised by a truncated SVD into
// U (rows x k, angular) and SxV (cols x k, spatial, singular values multiplied in), as the
// UBO2014 files store it. Eigen does the linear algebra: a randomized range finder (Halko,
// Martinsson and Tropp 2011; oversampling 10, two power iterations, QR re-orthonormalisation)
// for large matrices, then an exact SVD of the small projected matrix.
#pragma once
#include <cstdint>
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

}  // namespace bendrt
