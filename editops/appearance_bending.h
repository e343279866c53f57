// Appearance bending (thesis Ch. 4): E = R^-1 o M^-1 o D o M o R on the planes of a
// TextureStack group. R is the range transform (edit_pipeline: log or linear, with the RGB
// luminance handling and the mask blend), M the basis (Fourier, or an orthogonal Daubechies
// wavelet for local edits) and D a gain kernel that scales one frequency band by k. This file
// is M^-1 o D o M on planes already in the range domain; bend_operator.cpp is its registry row.
//
// Bands: presets in cycles per mm (thesis Table 4.3; sparkle from Table 4.1 at 12.211 mm per
// degree), or explicit cycles per mm / per texel, or (wavelet) explicit octaves. Octave j covers
// (2^-(j+1), 2^-j] cycles per texel, j = 1 finest (periods of 2-4 texels). Which octaves a band
// selects (OctaveRule):
//   - Hold (the default: the thesis' text, Sec. 4.2.1, "we round the given cutoff frequencies
//     upwards to the nearest octave, avoiding that the resulting bands overlap"): from the octave
//     holding the lower cut-off to the one holding the upper; a preset whose coarsest octave the
//     preset below it already holds starts at the next finer one, so presets never share one.
//     For the thesis' 256^2 at 6.92 px/mm this gives Table 4.2's undulate (coarse-first octaves
//     1-3), thicken 4 and roughen 5-6, where the printed table has 4-5 and 5 (two rows sharing
//     octave 5, which the text rules out).
//   - Cover (bendrt's earlier rule): the octaves the band covers for more than half their width on
//     a log-frequency axis, or the octave holding a narrower band's log-centre.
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

enum class OctaveRule { Hold, Cover };

struct BendSettings : EditOpSettings {
    BendBasis basis = BendBasis::Fourier;
    int waveletOrder = 0;  // 0: the preset's recommendation, else db6
    WaveletBoundary boundary = WaveletBoundary::Periodization;
    std::string preset;                       // one of the band forms below
    std::optional<std::pair<double, double>> cpmm, cyclesPerTexel;
    std::vector<int> octaves;                 // wavelet only
    OctaveRule octaveRule = OctaveRule::Hold;  // wavelet only: how a band selects octaves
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

// The octaves a band [lo, hi] (cycles per texel) selects by `rule` (Hold without a preset below
// it), ascending, within [1, maxOctave].
std::vector<int> OctavesForBand(double loCpt, double hiCpt, int maxOctave, OctaveRule rule);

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
