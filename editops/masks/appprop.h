// AppProp (An & Pellacini 2008), the thesis' edit-propagation baseline (3.4.1), on the same
// texel descriptors: minimise
//     sum_{i,j} w_j z_ij (e_i - g_j)^2 + lambda sum_{i,j} z_ij (e_i - e_j)^2,
//     z_ij = exp(-|f_i - f_j|^2 / sigma_a)
// (g = 1 on foreground strokes, 0 on background strokes, w = 1 on stroke texels; the spatial
// factor is left out, as in the thesis; lambda = sum_j w_j / n as An & Pellacini balance it —
// the thesis' lambda = 1 with unnormalised sums lets the n^2 smoothness weights flatten e). The stationarity condition is
// (diag(Z w) + 2 lambda (diag(Z 1) - Z)) e = Z (w g); Z is approximated by Nystrom columns at
// seeded random texels (Z ~ P P^T, P = C W^-1/2 from Eigen's eigendecomposition of the
// landmark block) and the system solved exactly by the Woodbury identity. sigma_a is the
// median squared descriptor distance between landmarks (the thesis tuned it per material by
// hand). The thesis thresholded e by hand; alpha = e rescaled so that the foreground strokes'
// mean is 1 and the background strokes' 0, clamped to [0, 1].
#pragma once
#include <cstdint>
#include <vector>

#include "editops/masks/stroke_labels.h"
#include "editops/masks/texel_descriptors.h"

namespace bendrt {

struct AppPropOptions {
    uint64_t seed = 1;
    int landmarks = 200;
    double lambda = 1;  // times An & Pellacini's sum_j w_j / n
};

struct AppPropResult {
    std::vector<float> alpha;
    double sigmaA = 0;
    int rank = 0;  // kept eigenvalues of the landmark block
    double strokeMeans[2] = {0, 0};  // mean e over the foreground and the background strokes
};

AppPropResult AppPropMask(const TexelDescriptors &descriptors, const StrokeLabels &strokes, const AppPropOptions &options);

}  // namespace bendrt
