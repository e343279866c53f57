// Learning a cortex operator (thesis Ch. 5.3.1, Eq. 5.8–5.11): for each training pair (T, E T)
// the least-squares coefficients over the bank's responses, from the 517 x 517 normal equations
// built in the frequency domain (Parseval: Σ_f |T̂|² Γ̂_ξ Γ̂_ζ*), then the first right singular
// vector of the coefficient matrix A = (a_iξ), its sign and scale fixed by a least-squares fit to
// the pairs. The pooled least squares of Eq. 5.9 is there for comparison.
#pragma once
#include <complex>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "editops/cortex/gabor_bank.h"

namespace bendrt {

// One training example: a source texture T and its edit E T, same size, row-major.
struct CortexPair {
    std::vector<float> source, target;
    std::string label;  // where it came from (the operator file records it)
};

struct CortexTrainingSet {
    std::vector<CortexPair> pairs;
    int rows = 0, cols = 0;
    double texelsPerDegree = GaborBank::kRetinaTexelsPerDegree;
};

enum class CortexFit { Svd, Pooled };

struct CortexLearnOptions {
    CortexFit fit = CortexFit::Svd;
    // Tikhonov weight relative to the mean diagonal of the normal matrix: the 517 responses are
    // strongly correlated, and without it per-texture coefficients differ in directions the
    // data does not determine, which the SVD would then average.
    double ridge = 1e-7;
    std::function<void(int done, int total)> progress;  // called after each pair
};

struct CortexLearned {
    std::vector<double> coefficients;       // one per filter (0 for filters beyond Nyquist)
    // The identity learned on the same textures at the same sampling (pairs (T, T)): the G_I an
    // edit's strength is measured from. It shares the operator's normal equations, so it costs
    // one more right-hand side, and G − G_I then holds the edit and not the bank's sampling.
    std::vector<double> identityCoefficients;
    double residual = 0;                    // sqrt(Σ ||E T − G T||² / Σ ||E T||²)
    double editResidual = 0;                // sqrt(Σ ||E T − G T||² / Σ ||E T − T||²), 0 when E = I
    std::vector<double> pairResidual;       // per pair, relative to ||E T||
    std::vector<double> singularValues;     // of A (SVD fit), leading ones
};

// Throws std::invalid_argument for an empty set, mismatched sizes or non-finite data.
CortexLearned LearnCortexOperator(const GaborBank &bank, const CortexTrainingSet &set, const CortexLearnOptions &options = {});

// The transfer function of G = Σ a_ξ Γ_ξ (cross-correlation with each filter, Eq. 5.6) on a
// rows x cols grid: Σ a_ξ conj(Γ̂_ξ), in FFTW's half-spectrum layout. Filters beyond Nyquist at
// this sampling are left out.
std::vector<std::complex<double>> CortexTransfer(const GaborBank &bank, std::span<const double> coefficients, int rows,
                                                 int cols, double texelsPerDegree);

// G applied to one plane (periodic), through FFTW.
std::vector<float> ApplyCortexTransfer(std::span<const float> plane, int rows, int cols,
                                       const std::vector<std::complex<double>> &transfer);

// G δ: the operator's kernel centred in a rows x cols image (thesis Fig. 5.8).
std::vector<float> CortexKernelImage(const std::vector<std::complex<double>> &transfer, int rows, int cols);

}  // namespace bendrt
