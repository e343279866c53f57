// The last step of pushpins (thesis 3.3.9, Eqs. 3.8-3.11): threshold the recombined mask at
// 0.5; texels with a corner neighbour of the other class (the boundary, Eq. 3.11) and their
// neighbours get an alpha that is the foreground's area share (Eq. 3.8: rho_i = alpha rho_F +
// (1 - alpha) rho_B), estimated by unmixing the texel's colour between the mean colours of the
// nearby pure foreground and pure background texels (colours mix linearly with area; the
// classifier's probability does not, and places the 0.5 level a texel off on soft edges).
// Where no pure texel of one class is near, or the two colours coincide (a metal whose
// regions differ only in their exponents), the texel keeps the recombined alpha (Eq. 3.11).
#pragma once
#include <cstddef>
#include <vector>

namespace bendrt {

struct AreaShareResult {
    std::vector<float> alpha;
    size_t unmixed = 0, kept = 0;  // boundary texels unmixed / left at the recombined alpha
};

// `colour`: 3 floats per texel, linear (the diffuse colour or a BTF's frontal slice); may be
// empty (every boundary texel keeps its alpha).
AreaShareResult BoundaryAreaShare(const std::vector<float> &alpha, const std::vector<float> &colour, int width,
                                  int height);

}  // namespace bendrt
