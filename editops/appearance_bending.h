// Appearance bending (thesis Ch. 4): E = R^-1 o M^-1 o D o M o R on the planes of a
// TextureStack group. R is the range transform (edit_pipeline: log or linear, with the RGB
// luminance handling and the mask blend), M the basis (Fourier, or an orthogonal Daubechies
// wavelet for local edits) and D a gain kernel that scales one frequency band by k. This file
// is M^-1 o D o M on planes already in the range domain; bend_operator.cpp is its registry row.
//
// Bands: presets in cycles per mm (thesis Table 4.3; sparkle from Table 4.1 at 12.211 mm per
// degree), or explicit cycles per mm / per texel, or (wavelet) explicit octaves. Octave j covers
// (2^-(j+1), 2^-j] cycles per texel, j = 1 finest (periods of 2-4 texels). A band selects the
// octaves it covers for more than half of their width on a log-frequency axis (the thesis' "round
// the cut-offs to the nearest octave"; disjoint bands never share an octave); a band narrower
// than that selects the octave holding its log-centre.
#pragma once
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "editops/daubechies_wavelet.h"
#include "editops/edit_pipeline.h"
#include "editops/texture_stack.h"

namespace bendrt {

enum class BendBasis { Fourier, Wavelet };

struct BendPreset {
    const char *name;
    double loCpmm, hiCpmm;
    int waveletOrder;      // the thesis' recommendation (Fig. 4.7)
    double fourierToWavelet;  // W_k - 1 = c (F_k - 1) (thesis' regressions); 0 = none
};
// undulate, thicken, roughen, sparkle.
std::span<const BendPreset> BendPresets();

struct BendSettings : EditOpSettings {
    BendBasis basis = BendBasis::Fourier;
    int waveletOrder = 0;  // 0: the preset's recommendation, else db6
    WaveletBoundary boundary = WaveletBoundary::Periodization;
    std::string preset;                       // one of the band forms below
    std::optional<std::pair<double, double>> cpmm, cyclesPerTexel;
    std::vector<int> octaves;                 // wavelet only
    double gain = 1;
    std::optional<double> fourierGain;        // wavelet only, with undulate/thicken/roughen
    double transition = 0;                    // Fourier: raised-cosine edge width in octaves
};

// The band resolved for a plane: cycles per texel and (for wavelets) octaves, the gain
// actually applied and a human-readable account of the resolution (--explain).
struct ResolvedBend {
    double loCpt = 0, hiCpt = 0;
    std::vector<int> octaves;
    int waveletOrder = 6;
    double gain = 1;
    std::string explanation;
};

// Throws EditParamError naming the offending parameter: no band or more than one, a band
// outside (0, 0.5] cycles per texel, cpmm without a known mmPerTexel, octaves with Fourier,
// octaves beyond the plane's depth, fourier_gain without a matching preset.
ResolvedBend ResolveBend(const BendSettings &s, int rows, int cols, float mmPerTexel);

// The octaves a band [lo, hi] (cycles per texel) selects by the rule above.
std::vector<int> OctavesForBand(double loCpt, double hiCpt, int maxOctave);

// M^-1 o D o M on every plane (range domain), one band resolution and one gain table for all,
// planes in parallel (TBB).
void BendPlanes(EditPlanes &planes, const BendSettings &s);

// The bend operator through the edit pipeline (range, RGB luminance, mask): for code that holds
// BendSettings rather than scene parameters (tests, benchmarks).
void ApplyBend(TextureStack &stack, const std::vector<int> &planes, const BendSettings &s,
               std::span<const float> mask = {}, EditRange range = EditRange::Log, EditMode mode = EditMode::Image);

// The registry row (bend_operator.cpp).
extern const EditOperator kBendOperator;

}  // namespace bendrt
