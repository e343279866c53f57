// The orthogonal Daubechies wavelets db1..db6 and a separable multilevel 2D discrete wavelet
// transform that matches PyWavelets' wavedec2/waverec2 (pywt 1.1, Debian's python3-pywt) for the
// boundary modes "periodization" and "symmetric" (half-sample symmetric). Filter conventions
// are pywt's: dec_lo is rec_lo reversed, rec_hi[k] = (-1)^k dec_lo[k], dec_hi = reversed(rec_hi).
// Detail octave j = 1 is the finest level (periods of 2-4 texels).
#pragma once
#include <span>
#include <string>
#include <vector>

namespace bendrt {

struct DaubechiesFilters {
    int order = 1;  // N of dbN: N vanishing moments, 2N taps
    std::vector<double> decLo, decHi, recLo, recHi;
    int Length() const { return int(decLo.size()); }
    // Throws std::invalid_argument unless 1 <= order <= 6.
    static DaubechiesFilters Db(int order);
    // "db1" .. "db6"; throws std::invalid_argument naming the value otherwise.
    static DaubechiesFilters FromName(const std::string &name);
};

enum class WaveletBoundary { Periodization, Symmetric };
// "periodization" | "symmetric"; throws std::invalid_argument naming the value otherwise.
WaveletBoundary ParseWaveletBoundary(const std::string &name);

// Coefficient count of one analysis step on n samples (pywt's dwt_coeff_len).
int DwtCoeffLength(int n, int filterLength, WaveletBoundary mode);
// pywt's dwt_max_level: floor(log2(n / (L - 1))), 0 when n < L - 1.
int DwtMaxLevel(int n, int filterLength);

// One level's detail sub-bands, each rows x cols, row-major. Naming as pywt: H = low-pass
// along x and high-pass along y (horizontal edges), V = high along x, low along y, D = both high.
struct WaveletDetail {
    int rows = 0, cols = 0;
    std::vector<float> H, V, D;
};

struct WaveletDecomposition {
    int rows = 0, cols = 0;          // the input plane
    int approxRows = 0, approxCols = 0;
    std::vector<float> approx;       // the coarsest approximation
    std::vector<WaveletDetail> details;  // details[j - 1] = octave j (finest first)
    std::vector<std::pair<int, int>> levelInputSize;  // (rows, cols) each level analysed
};

// Multilevel 2D analysis of a rows x cols row-major plane over `levels` levels (>= 1). Computed
// in double precision. Throws std::invalid_argument for levels < 1 or an empty plane.
WaveletDecomposition Wavedec2(std::span<const float> plane, int rows, int cols, const DaubechiesFilters &f,
                              WaveletBoundary mode, int levels);
// The same into an existing decomposition, whose vectors are reused (no allocation once warm).
void Wavedec2(std::span<const float> plane, int rows, int cols, const DaubechiesFilters &f, WaveletBoundary mode,
              int levels, WaveletDecomposition *out);
// The inverse: a rows x cols plane (cropped like pywt's waverec2 for odd sizes), returned or
// written to `out` (rows x cols values).
std::vector<float> Waverec2(const WaveletDecomposition &d, const DaubechiesFilters &f, WaveletBoundary mode);
void Waverec2(const WaveletDecomposition &d, const DaubechiesFilters &f, WaveletBoundary mode, std::span<float> out);

// The filter-bank kernels in use: "avx2-fma" where the CPU has both, else "portable".
// ForcePortableWaveletKernels(true) selects the portable ones (tests run both).
const char *WaveletKernels();
void ForcePortableWaveletKernels(bool portable);

}  // namespace bendrt
