// The `bend` row of the edit-operator registry: appearance bending (thesis Ch. 4) read from
// scene parameters. The band machinery is appearance_bending.cpp.
#include <cmath>

#include "editops/appearance_bending.h"

namespace bendrt {

namespace {

const char kBendDoc[] = R"(### edit `bend`

Appearance bending (thesis Ch. 4): E = R⁻¹ ∘ M⁻¹ ∘ D ∘ M ∘ R scales one frequency band by a gain,
in a Fourier basis (global, FFTW) or an orthogonal Daubechies wavelet basis (local).
Linear in the range domain, so it is exact on a BTF's eigen-textures.

| parameter | default | meaning |
|---|---|---|
| `string basis` | `fourier` | `fourier` (FFTW) or `wavelet` (orthogonal Daubechies, PyWavelets-compatible) |
| `string wavelet` | per band: db2 undulate, db3 thicken, db6 otherwise | `db1` … `db6` |
| `string boundary` | `periodization` | wavelet borders: `periodization` or `symmetric` |
| `string band` | — | preset `undulate` (0.0467–0.1874 cycles/mm), `thicken` (0.1874–0.3503), `roughen` (0.5378–1.2392), `sparkle` (1.2399–1.5904: Table 4.1 at 12.211 mm/°) |
| `float cpmm` | — | [lo hi] cycles per mm (needs the texture's `mmPerTexel`) |
| `float cycles_per_texel` | — | [lo hi] within (0, 0.5] |
| `integer octaves` | — | wavelet only: octaves j, 1 = finest (periods 2–4 texels); octave j covers (2^-(j+1), 2^-j] cycles/texel |
| `string octave_rule` | `hold` | wavelet only: how a band or preset selects octaves — `hold` (the thesis' rule) or `cover` (see below) |
| `float gain` | 1 | k ≥ 0: the band's coefficients are multiplied by k |
| `float fourier_gain` | — | wavelet only, instead of `gain`: converted with W−1 = 0.66/0.77/0.31 (F−1) for undulate/thicken/roughen |
| `float transition` | 0 | Fourier: raised-cosine edges of the ring, in octaves |

Exactly one band form is given. Fourier semantics: bin (ky, kx) of an H×W plane has
ν = (kx′/W, ky′/H) (kx′ = kx − W above W/2); the plane is multiplied by k where ν_lo < |ν| < ν_hi
and the output is real. Wavelet semantics: all three detail sub-bands (horizontal, vertical,
diagonal) of each selected octave are multiplied by k. A cpmm band or preset selects, by the
thesis' rule (`hold`, Sec. 4.2.1: cut-offs rounded up to the octave holding them, presets never
sharing an octave), the octaves from the one holding its lower cut-off to the one holding its
upper; a preset whose coarsest octave the preset below already holds starts one finer. At the
thesis' 256² and 6.92 px/mm that is undulate, thicken, roughen = coarse-first octaves 1–3, 4, 5–6
(Table 4.2 prints 1–3, 4–5, 5: its last two rows share octave 5, which its text rules out).
`cover` selects the octaves a band covers for more than half their width on a log-frequency axis
(2–3, 4, 5–6 there). `--explain` prints the resolution.

```
Edit "leather" "bend" "string band" "roughen" "float gain" 2
Edit "leather" "bend" "string basis" "wavelet" "integer octaves" [2 3] "float gain" 0.5 "string group" "Rs"
```
)";

const EditParamSpec kBendParams[] = {
    {"string", "band", 1, "roughen", 0, 0, "undulate|thicken|roughen|sparkle", "preset band (Table 4.1)"},
    {"float", "gain", 1, "1", 0, 4, "", "k >= 0: the band's coefficients are multiplied by k"},
    {"string", "basis", 1, "fourier", 0, 0, "fourier|wavelet", "Fourier (global) or Daubechies wavelets (local)"},
    {"string", "wavelet", 1, "", 0, 0, "db1|db2|db3|db4|db5|db6", "wavelet only: the Daubechies filter"},
    {"string", "boundary", 1, "", 0, 0, "periodization|symmetric", "wavelet borders"},
    {"float", "cpmm", 2, "", 0, 0, "", "instead of band: [lo hi] cycles per mm"},
    {"float", "cycles_per_texel", 2, "", 0, 0.5, "", "instead of band: [lo hi] within (0, 0.5]"},
    {"integer", "octaves", 0, "", 1, 8, "", "wavelet only, instead of band: octaves, 1 = finest"},
    {"string", "octave_rule", 1, "hold", 0, 0, "hold|cover", "wavelet only: how a band selects octaves"},
    {"float", "fourier_gain", 1, "", 0, 4, "", "wavelet only, instead of gain: the Fourier gain it matches"},
    {"float", "transition", 1, "", 0, 2, "", "Fourier: raised-cosine ring edges, in octaves"},
};

std::pair<double, double> Pair(const EditParams &p, const char *name) {
    auto v = p.Floats(name);
    if (v.size() != 2) p.Fail(name, "expected two values [lo hi]");
    return {v[0], v[1]};
}

std::shared_ptr<const EditOpSettings> ParseBend(const EditParams &p) {
    auto s = std::make_shared<BendSettings>();
    std::string basis = p.String("basis").value_or("fourier");
    if (basis == "wavelet") s->basis = BendBasis::Wavelet;
    else if (basis != "fourier") p.Fail("basis", "\"" + basis + "\" unknown (fourier, wavelet)");
    if (auto w = p.String("wavelet")) {
        try {
            s->waveletOrder = DaubechiesFilters::FromName(*w).order;
        } catch (const std::invalid_argument &e) {
            p.Fail("wavelet", e.what());
        }
        if (s->basis != BendBasis::Wavelet) p.Fail("wavelet", "only with \"string basis\" \"wavelet\"");
    }
    if (auto b = p.String("boundary")) {
        try {
            s->boundary = ParseWaveletBoundary(*b);
        } catch (const std::invalid_argument &e) {
            p.Fail("boundary", e.what());
        }
    }
    s->preset = p.String("band").value_or("");
    if (p.Has("cpmm")) s->cpmm = Pair(p, "cpmm");
    if (p.Has("cycles_per_texel")) s->cyclesPerTexel = Pair(p, "cycles_per_texel");
    s->octaves = p.Ints("octaves");
    if (auto rule = p.String("octave_rule")) {
        if (*rule == "cover") s->octaveRule = OctaveRule::Cover;
        else if (*rule != "hold") p.Fail("octave_rule", "\"" + *rule + "\" unknown (hold, cover)");
        if (s->basis != BendBasis::Wavelet) p.Fail("octave_rule", "only with \"string basis\" \"wavelet\"");
        if (!s->octaves.empty()) p.Fail("octave_rule", "not with explicit \"octaves\"");
    }
    s->gain = p.Float("gain").value_or(1);
    if (!(s->gain >= 0) || !std::isfinite(s->gain)) p.Fail("gain", "must be a finite number >= 0");
    s->fourierGain = p.Float("fourier_gain");
    if (s->fourierGain && !std::isfinite(*s->fourierGain)) p.Fail("fourier_gain", "must be finite");
    if (p.Has("gain") && s->fourierGain) p.Fail("fourier_gain", "give either \"gain\" or \"fourier_gain\"");
    s->transition = p.Float("transition").value_or(0);
    if (!(s->transition >= 0)) p.Fail("transition", "must be >= 0 (octaves)");
    return s;
}

void ApplyBendOp(EditPlanes &planes, const EditOpSettings &s) {
    BendPlanes(planes, static_cast<const BendSettings &>(s));
}

std::string ExplainBend(const EditOpSettings &s, int rows, int cols, float mm) {
    return ResolveBend(static_cast<const BendSettings &>(s), rows, cols, mm).explanation;
}

}  // namespace

const EditOperator kBendOperator = {"bend", kBendDoc, /*linear=*/true, ParseBend, ApplyBendOp, ExplainBend, kBendParams};

}  // namespace bendrt
