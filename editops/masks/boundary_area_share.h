// The last step of pushpins (thesis 3.3.9, Eqs. 3.8-3.11): threshold the recombined mask at
// 0.5; texels with a corner neighbour of the other class (the boundary, Eq. 3.11) and their
// neighbours get an alpha that is the foreground's area share (Eq. 3.8: rho_i = alpha rho_F +
// (1 - alpha) rho_B), estimated by least-squares unmixing of the texel's reflectances (R_d and
// R_s) between the means of the nearby pure foreground and pure background texels
// (reflectances mix linearly with area; the classifier's probability does not, and places the
// 0.5 level a texel off on soft edges). Where no pure texel of one class is near, or the two
// means coincide (a metal whose regions differ only in their exponents), or the texel is not a
// mix of the two (more than 0.3 |F - B| off the segment between them, or its share beyond
// [-0.2, 1.2]: shading, a cavity, per-texel noise above the contrast), the texel keeps the
// recombined alpha (Eq. 3.11).
#pragma once
#include <cstddef>
#include <vector>

namespace bendrt {

struct AreaShareResult {
    std::vector<float> alpha;
    size_t unmixed = 0, kept = 0;  // boundary texels unmixed / left at the recombined alpha
    // The model checked on the pure texels 2-3 texels beyond the boundary, whose share is known
    // (their class): their mean |share - class|. Where it exceeds 0.1 the material does not mix
    // by area and no texel is unmixed.
    double modelError = 0;
    bool modelHolds = false;
};

// `mixture`: `channels` floats per texel that mix linearly by area; may be empty (every boundary
// texel keeps its alpha).
AreaShareResult BoundaryAreaShare(const std::vector<float> &alpha, const std::vector<float> &mixture, int channels,
                                  int width, int height);

}  // namespace bendrt
