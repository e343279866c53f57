// The `cortex` row of the edit-operator registry: a learned cortex operator (thesis Ch. 5) applied
// as one linear filter per plane. The machinery is gabor_bank and cortex_learning.
#include <tbb/parallel_for.h>

#include <cmath>
#include <cstdio>
#include <mutex>

#include "editops/cortex/cortex_learning.h"
#include "editops/cortex/cortex_operator_file.h"
#include "editops/edit_operator.h"
#include "editops/fourier_basis.h"

namespace bendrt {

namespace {

const char kCortexDoc[] = R"(### edit `cortex`

A linear operator learned in a model of the visual cortex (thesis Ch. 5): G = Σ a_ξ Γ_ξ over the
517 Gabor filters of `bendrt cortex bank`, with the coefficients a_ξ learned from example edits by
`bendrt cortex learn` (identity, edge, bandpass, spotlight). G is one linear filter, applied as one
FFT convolution per plane (periodic borders), so it is exact on a BTF's eigen-textures.

| parameter | default | meaning |
|---|---|---|
| `string operator` | — | the operator file (`bendrt cortex learn … -o OP.json`), relative to the scene file |
| `float strength` | 1 | r: the plane becomes x + r·(G − G_I)x, G_I the identity learned with the operator (same textures, same sampling) |

An operator is a filter on texels: it acts at the texel size it was learned at (the file's
`texels_per_degree`; `cortex learn --mm-per-texel`, 0.194 mm at 57 cm by default, a BTF's own
texels for `spotlight`). Learned coefficients do not carry over to another sampling of the bank
(the 517 responses are too correlated for that), so learn an operator at the texel size of the
textures it is for; `--explain` prints both. The thesis writes the strength as rG = r(G − G_I) +
G_I; bendrt uses x + r(G − G_I)x, which equals it where G_I reproduces x (within 2·10⁻³ on held-out
photographs) and, unlike it, leaves what the bank does not cover untouched and is the identity at
r = 0.

```
Edit "leather" "cortex" "string operator" "cortex/edge.json" "float strength" 1
Edit "knit" "cortex" "string operator" "cortex/spotlight+15.json" "string group" "Y"
```
)";

struct CortexSettings final : EditOpSettings {
    CortexOperatorFile op;
    std::vector<double> identity;
    double strength = 1;
    std::shared_ptr<const GaborBank> bank;
    // r (K_G − K_I) / (rows cols) per plane size and sampling, computed once for all planes.
    mutable std::mutex mutex;
    mutable int rows = 0, cols = 0;
    mutable double tpd = 0;
    mutable std::shared_ptr<const std::vector<std::complex<float>>> delta;

    std::shared_ptr<const std::vector<std::complex<float>>> Delta(int r, int c, double t) const {
        {
            std::lock_guard<std::mutex> lock(mutex);
            if (r == rows && c == cols && t == tpd) return delta;
        }
        // Computed outside the lock: CortexTransfer runs parallel loops, whose work stealing may
        // run another plane's Delta on this thread (a deadlock if the mutex were held).
        std::vector<double> diff(op.coefficients.size());
        for (size_t i = 0; i < diff.size(); ++i) diff[i] = op.coefficients[i] - identity[i];
        auto k = CortexTransfer(*bank, diff, r, c, t);
        auto d = std::make_shared<std::vector<std::complex<float>>>(k.size());
        const double norm = strength / (double(r) * c);
        for (size_t i = 0; i < k.size(); ++i) (*d)[i] = std::complex<float>(k[i] * norm);
        std::lock_guard<std::mutex> lock(mutex);
        rows = r, cols = c, tpd = t, delta = d;
        return d;
    }
};

std::shared_ptr<const EditOpSettings> ParseCortex(const EditParams &p) {
    auto s = std::make_shared<CortexSettings>();
    auto file = p.Path("operator");
    if (!file) p.Fail("operator", "required: the operator file from bendrt cortex learn");
    try {
        s->op = ReadCortexOperatorFile(*file);
    } catch (const std::invalid_argument &e) {
        p.Fail("operator", e.what());
    }
    s->identity = s->op.identityCoefficients;
    s->strength = p.Float("strength").value_or(1);
    if (!std::isfinite(s->strength)) p.Fail("strength", "must be a finite number");
    s->bank = GaborBank::Create(s->op.bankSeed);
    return s;
}

void ApplyCortex(EditPlanes &planes, const EditOpSettings &base) {
    const auto &s = static_cast<const CortexSettings &>(base);
    const double tpd = s.op.texelsPerDegree;
    auto delta = s.Delta(planes.rows, planes.cols, tpd);
    tbb::parallel_for(size_t(0), planes.planes.size(),
                      [&](size_t i) { ApplyTransferDelta(planes.planes[i], planes.rows, planes.cols, *delta); });
}

std::string ExplainCortex(const EditOpSettings &base, int rows, int cols, float mm) {
    const auto &s = static_cast<const CortexSettings &>(base);
    const double tpd = s.op.texelsPerDegree;
    const double opMm = MmPerTexel(tpd);
    int resolvable = 0;
    for (int i = 0; i < s.bank->Size(); ++i) resolvable += s.bank->Resolvable(i, tpd);
    char line[640];
    std::snprintf(line, sizeof line,
                  "cortex operator: %s (%s fit, training residual %.3g), strength %g\n"
                  "learned at %.2f texels/degree (%.3f mm/texel at 57 cm): %d of %d filters below Nyquist\n",
                  s.op.operatorName.c_str(), s.op.fit.c_str(), s.op.residual, s.strength, tpd, opMm, resolvable, s.bank->Size());
    std::string out = line;
    if (mm > 0 && std::abs(mm / opMm - 1) > 0.02) {
        std::snprintf(line, sizeof line,
                      "this texture has %.3f mm/texel: the operator acts at %.2f x the physical scale it was learned at "
                      "(learn it with --mm-per-texel %.3g for this texture)\n",
                      mm, mm / opMm, mm);
        out += line;
    }
    return out;
}

}  // namespace

extern const EditOperator kCortexOperator;
namespace {
const EditParamSpec kCortexParams[] = {
    {"string", "operator", 1, "", 0, 0, "", "the operator file (bendrt cortex learn), relative to the scene file"},
    {"float", "strength", 1, "1", -1, 3, "", "r: the plane becomes x + r (G - G_I) x"},
};
}  // namespace

const EditOperator kCortexOperator = {"cortex",      kCortexDoc,    /*linear=*/true, ParseCortex,
                                      ApplyCortex,   ExplainCortex, kCortexParams};

}  // namespace bendrt
