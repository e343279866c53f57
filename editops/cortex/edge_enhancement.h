// The example edits of the `edge` operator (thesis Ch. 5.4.2): random linear edge enhancements
// built from Sobel kernels SX = (1,2,1)' ⊗ (1,0,-1), SY = SX' and Gabor kernels of random
// parameters (not in the bank). Each edit is E = I + Σ_j s_j K_j' K_j with random s_j > 0:
// K' K has the transfer |K̂|² ≥ 0, so every edit enhances the intensity of what its kernels
// detect and never suppresses anything — "intensities were always enhanced". Averaged over the
// draws this is a sign-inverted Laplacian with diagonal weights (K' K of a Sobel kernel is a
// smoothed second derivative), the shape the thesis' learned filter has (Fig. 5.8).
#pragma once
#include <complex>
#include <cstdint>
#include <vector>

namespace bendrt {

struct EdgeEnhancement {
    double sobelX = 0, sobelY = 0;  // s for SX' SX and SY' SY, |K̂|² scaled to peak 1
    double gabor = 0;               // s for the Gabor kernel's K' K, scaled to peak 1
    double gaborFrequency = 0, gaborOrientation = 0, gaborSigma = 0;  // cycles/texel, radians, texels
};

// Draw number `index` of the random edits for `seed` (portable: the same on every machine).
EdgeEnhancement DrawEdgeEnhancement(uint64_t seed, int index);

// Its transfer function H = 1 + Σ s_j |K̂_j|² on a rows x cols grid (FFTW half spectrum, real).
std::vector<double> EdgeEnhancementTransfer(const EdgeEnhancement &e, int rows, int cols);

// The mean transfer over the draws 0..count-1 (the operator the learning should find).
std::vector<double> MeanEdgeEnhancementTransfer(uint64_t seed, int count, int rows, int cols);

// E applied to a plane (periodic).
void ApplyEdgeEnhancement(std::vector<float> &plane, int rows, int cols, const std::vector<double> &transfer);

}  // namespace bendrt
