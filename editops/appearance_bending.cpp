#include "editops/appearance_bending.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "editops/fourier_basis.h"

#include <tbb/parallel_for.h>

namespace bendrt {

namespace {
constexpr double kMmPerDegree = 12.211;

const BendPreset kPresets[] = {
    {"undulate", 0.0467, 0.1874, 2, 0.66},
    {"thicken", 0.1874, 0.3503, 3, 0.77},
    {"roughen", 0.5378, 1.2392, 6, 0.31},
    {"sparkle", 15.14 / kMmPerDegree, 19.42 / kMmPerDegree, 6, 0.0},
};

const BendPreset *FindPreset(const std::string &name) {
    for (const auto &p : kPresets)
        if (name == p.name) return &p;
    return nullptr;
}

// Raised-cosine ramp from 0 at log2(edge) - t/2 to 1 at log2(edge) + t/2.
double Ramp(double nu, double edge, double t) {
    if (t <= 0) return nu > edge ? 1 : 0;
    double x = (std::log2(nu) - std::log2(edge)) / t + 0.5;
    if (x <= 0) return 0;
    if (x >= 1) return 1;
    return 0.5 - 0.5 * std::cos(M_PI * x);
}

// The Fourier kernel D: gain k inside the ring, 1 outside, optional raised-cosine edges.
std::vector<float> FourierTable(int rows, int cols, const BendSettings &s, const ResolvedBend &r) {
    const double lo = r.loCpt, hi = r.hiCpt, k = r.gain, t = s.transition;
    return RadialGainTable(rows, cols, [&](double nu) {
        if (nu <= 0) return 1.0;
        double w = t > 0 ? Ramp(nu, lo, t) * (1 - Ramp(nu, hi, t)) : (nu > lo && nu < hi ? 1.0 : 0.0);
        return 1 + (k - 1) * w;
    });
}

// Edits one plane (in the range domain) in place.
void EditPlane(std::span<float> v, int rows, int cols, const BendSettings &s, const ResolvedBend &r,
               const std::vector<float> *fourierTable = nullptr) {
    if (s.basis == BendBasis::Fourier) {
        if (fourierTable) ApplyGainTable(v, rows, cols, *fourierTable);
        else ApplyGainTable(v, rows, cols, FourierTable(rows, cols, s, r));
        return;
    }
    const auto f = DaubechiesFilters::Db(r.waveletOrder);
    const int levels = *std::max_element(r.octaves.begin(), r.octaves.end());
    // Per thread and reused: fresh sub-band vectors for every plane cost page faults, which
    // the kernel serialises across threads (measured in BM_Bend).
    thread_local WaveletDecomposition d;
    Wavedec2(v, rows, cols, f, s.boundary, levels, &d);
    for (int j : r.octaves)
        for (auto *band : {&d.details[j - 1].H, &d.details[j - 1].V, &d.details[j - 1].D})
            for (float &c : *band) c = float(c * r.gain);
    Waverec2(d, f, s.boundary, v);
}
}  // namespace

std::span<const BendPreset> BendPresets() { return kPresets; }

namespace {
// The octave holding frequency f (cycles per texel): 2^-(j+1) < f <= 2^-j.
int HoldingOctave(double f, int maxOctave) { return std::clamp(int(std::floor(-std::log2(f))), 1, maxOctave); }

// Hold: finest..coarsest octave, the coarsest kept finer than `below` (the finest octave of the
// preset below, or 0 for none); a band left empty by that takes the next finer octave alone.
std::vector<int> HoldOctaves(double lo, double hi, int maxOctave, int below) {
    const int finest = HoldingOctave(hi, maxOctave);
    int coarsest = HoldingOctave(lo, maxOctave);
    if (below > 0) coarsest = std::min(coarsest, below - 1);
    std::vector<int> r;
    for (int j = finest; j <= coarsest; ++j) r.push_back(j);
    if (r.empty()) r.push_back(std::max(1, std::min(finest, coarsest)));
    return r;
}
}  // namespace

std::vector<int> OctavesForBand(double lo, double hi, int maxOctave, OctaveRule rule) {
    if (rule == OctaveRule::Hold) return HoldOctaves(lo, hi, maxOctave, 0);
    std::vector<int> r;
    double a = std::log2(lo), b = std::log2(hi);  // octave j spans [-(j+1), -j] in log2(cpt)
    for (int j = 1; j <= maxOctave; ++j) {
        double o0 = -(j + 1.0), o1 = -double(j);
        double cover = std::max(0.0, std::min(b, o1) - std::max(a, o0));
        if (cover > 0.5) r.push_back(j);
    }
    if (r.empty()) {
        int j = int(std::ceil(-(a + b) / 2 - 1));  // the octave holding the log-centre
        r.push_back(std::clamp(j, 1, maxOctave));
    }
    return r;
}

ResolvedBend ResolveBend(const BendSettings &s, int rows, int cols, float mmPerTexel) {
    ResolvedBend r;
    std::ostringstream ex;
    int forms = !s.preset.empty() + s.cpmm.has_value() + s.cyclesPerTexel.has_value() + !s.octaves.empty();
    if (forms == 0) throw EditParamError("band", "no band given (band, cpmm, cycles_per_texel or octaves)");
    if (forms > 1) throw EditParamError(!s.preset.empty() ? "band" : s.cpmm ? "cpmm" : "cycles_per_texel",
                                          "give exactly one of band, cpmm, cycles_per_texel, octaves");
    const BendPreset *preset = nullptr;
    const int maxOctave = std::max(1, int(std::floor(std::log2(double(std::min(rows, cols))))));
    if (!s.preset.empty()) {
        preset = FindPreset(s.preset);
        if (!preset)
            throw EditParamError("band", "unknown preset \"" + s.preset + "\" (undulate, thicken, roughen, sparkle)");
    }
    if (preset || s.cpmm) {
        double lo = preset ? preset->loCpmm : s.cpmm->first, hi = preset ? preset->hiCpmm : s.cpmm->second;
        const char *param = preset ? "band" : "cpmm";
        if (!(mmPerTexel > 0))
            throw EditParamError(param, "the texel size is unknown (no mmPerTexel): give cycles_per_texel instead");
        r.loCpt = lo * mmPerTexel;
        r.hiCpt = hi * mmPerTexel;
        ex << (preset ? std::string("preset ") + preset->name : std::string("band")) << ": " << lo << " - " << hi
           << " cycles/mm x " << mmPerTexel << " mm/texel = " << r.loCpt << " - " << r.hiCpt << " cycles/texel\n";
        if (!(r.loCpt < r.hiCpt) || r.loCpt <= 0 || r.hiCpt > 0.5)
            throw EditParamError(param, "the band " + std::to_string(r.loCpt) + " - " + std::to_string(r.hiCpt) +
                                            " cycles/texel lies outside (0, 0.5]");
    } else if (s.cyclesPerTexel) {
        r.loCpt = s.cyclesPerTexel->first;
        r.hiCpt = s.cyclesPerTexel->second;
        if (!(r.loCpt < r.hiCpt) || r.loCpt <= 0 || r.hiCpt > 0.5)
            throw EditParamError("cycles_per_texel", "the band must satisfy 0 < lo < hi <= 0.5");
        ex << "band: " << r.loCpt << " - " << r.hiCpt << " cycles/texel\n";
    }
    if (s.basis == BendBasis::Fourier) {
        if (!s.octaves.empty()) throw EditParamError("octaves", "only for \"string basis\" \"wavelet\"");
        if (s.fourierGain) throw EditParamError("fourier_gain", "only for \"string basis\" \"wavelet\"");
        r.gain = s.gain;
        ex << "basis: Fourier, gain " << r.gain << " on lo < |nu| < hi";
        if (s.transition > 0) ex << " with raised-cosine edges " << s.transition << " octaves wide";
        ex << "\n";
    } else {
        if (!s.octaves.empty()) {
            for (int j : s.octaves)
                if (j < 1 || j > maxOctave)
                    throw EditParamError("octaves", "octave " + std::to_string(j) + " outside 1.." +
                                                        std::to_string(maxOctave) + " for a " + std::to_string(rows) +
                                                        "x" + std::to_string(cols) + " plane");
            r.octaves = s.octaves;
        } else if (preset && s.octaveRule == OctaveRule::Hold) {
            // The presets below this one, in order, each starting finer than the one below.
            int below = 0;
            for (const BendPreset &p : kPresets) {
                r.octaves = HoldOctaves(p.loCpmm * mmPerTexel, p.hiCpmm * mmPerTexel, maxOctave, below);
                below = r.octaves.front();
                if (&p == preset) break;
            }
        } else {
            r.octaves = OctavesForBand(r.loCpt, r.hiCpt, maxOctave, s.octaveRule);
        }
        r.waveletOrder = s.waveletOrder > 0 ? s.waveletOrder : (preset ? preset->waveletOrder : 6);
        r.gain = s.gain;
        if (s.fourierGain) {
            if (!preset || preset->fourierToWavelet == 0)
                throw EditParamError("fourier_gain", "needs \"string band\" undulate, thicken or roughen");
            r.gain = 1 + preset->fourierToWavelet * (*s.fourierGain - 1);
            ex << "gain: Fourier gain " << *s.fourierGain << " -> wavelet gain " << r.gain << " (W-1 = "
               << preset->fourierToWavelet << " (F-1))\n";
        }
        if (s.octaves.empty())
            ex << "octave rule: " << (s.octaveRule == OctaveRule::Hold ? "hold (the octaves holding the cut-offs)" : "cover (octaves covered by more than half)") << "\n";
        ex << "basis: db" << r.waveletOrder << " wavelet, octaves";
        for (int j : r.octaves)
            ex << " " << j << " (" << std::pow(2.0, -(j + 1)) << " - " << std::pow(2.0, -j) << " cycles/texel)";
        ex << ", gain " << r.gain << " on all three detail sub-bands\n";
    }
    r.explanation = ex.str();
    return r;
}

void BendPlanes(EditPlanes &p, const BendSettings &s) {
    ResolvedBend r = ResolveBend(s, p.rows, p.cols, p.mmPerTexel);
    const std::vector<float> table =
        s.basis == BendBasis::Fourier ? FourierTable(p.rows, p.cols, s, r) : std::vector<float>();
    tbb::parallel_for(size_t(0), p.planes.size(), [&](size_t i) { EditPlane(p.planes[i], p.rows, p.cols, s, r, &table); });
}

void ApplyBend(TextureStack &stack, const std::vector<int> &planes, const BendSettings &s, std::span<const float> mask,
               EditRange range, EditMode mode) {
    ApplyEdit(kBendOperator, s, stack, planes, mode, range, mask);
}

}  // namespace bendrt
