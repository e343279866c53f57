// GaborBank: the 517 real Gabor filters of the cortex model (thesis Ch. 5.2, Eq. 5.3–5.5), with
// parameters drawn from the neurophysiology the thesis cites and a fixed seed, so that every
// machine builds the same bank. Filters live in visual angle (cycles per degree, degrees); a
// texture's texels per degree turns them into texel units, so one operator means the same thing
// on textures of any resolution. Spectra are analytic (the DFT of the filter sampled on the
// texel grid and wrapped periodically), computed once per plane size and cached.
#pragma once
#include <complex>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace bendrt {

// One filter (Eq. 5.3–5.4): gamma(u, v) = exp(-(u²/σu² + v²/σv²)/2) cos(2πνu + β) / (2π σu σv),
// u = x cos φ + y sin φ, v = -x sin φ + y cos φ (x right, y down, in degrees of visual angle).
struct GaborFilter {
    double frequency;     // ν, cycles per degree
    double bandwidth;     // B, half-amplitude full bandwidth in octaves (Eq. 5.5)
    double sigmaU;        // σu, degrees (along the wave vector)
    double sigmaV;        // σv, degrees (along the bars)
    double phase;         // β, radians
    double orientation;   // φ, radians (iπ/8)
    int bin;              // frequency bin index
};

// The frequency bins (half-octave, cycles per degree) and how many filters each holds.
struct FrequencyBin {
    double lo, hi;         // edges, c/°
    double label;          // the thesis' label for the bin (0.4 … 20.8)
    double deValoisPercent;  // merged foveal/parafoveal histogram, % (0 for the added bin)
    double fittedPercent;    // the extended Gaussian's mass, %
    int count;               // filters in the bank
};

class GaborBank {
  public:
    static constexpr int kVersion = 1;
    static constexpr int kFilterCount = 517;
    static constexpr uint64_t kDefaultSeed = 20180517;
    static constexpr double kRetinaTexelsPerDegree = 51.2;  // 256 texels over 5°
    static constexpr int kRetinaSize = 256;
    static constexpr double kDefaultViewingDistanceCm = 57;

    // The bank for a seed (same seed, same bank, on every machine).
    static std::shared_ptr<const GaborBank> Create(uint64_t seed = kDefaultSeed);

    uint64_t Seed() const { return seed_; }
    const std::vector<GaborFilter> &Filters() const { return filters_; }
    const std::vector<FrequencyBin> &Bins() const { return bins_; }
    int Size() const { return int(filters_.size()); }

    // The DFT of filter i sampled on a rows x cols texel grid at `texelsPerDegree`, periodic,
    // in FFTW's half-spectrum layout (rows x (cols/2 + 1)), unnormalised (sum over texels).
    void Spectrum(int i, int rows, int cols, double texelsPerDegree, std::complex<double> *out) const;
    // Whether filter i exists on a grid of this sampling: its frequency is below Nyquist.
    bool Resolvable(int i, double texelsPerDegree) const;

    // All spectra for one size, filter-major (Size() blocks of rows*(cols/2+1)); cached (the
    // most recent two sizes), shared between threads.
    std::shared_ptr<const std::vector<std::complex<double>>> Spectra(int rows, int cols, double texelsPerDegree) const;

    // A human-readable table of the bins and counts (`bendrt cortex bank`, README).
    std::string BinTable() const;

  private:
    uint64_t seed_ = 0;
    std::vector<GaborFilter> filters_;
    std::vector<FrequencyBin> bins_;
};

// Texels per degree of visual angle for a texel of `mmPerTexel` seen from `distanceCm`
// (the retina's 51.2 when the texel size is unknown, mmPerTexel <= 0).
double TexelsPerDegree(double mmPerTexel, double distanceCm = GaborBank::kDefaultViewingDistanceCm);
// Its inverse: the texel size that has `texelsPerDegree` at `distanceCm`.
double MmPerTexel(double texelsPerDegree, double distanceCm = GaborBank::kDefaultViewingDistanceCm);

// ν·σv as a function of ν·σu (Ringach 2002, Fig. 4), the cubic through the conditional means.
double RingachNy(double nx);

}  // namespace bendrt
