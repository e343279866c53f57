// Material "conductor": metal, smooth or rough (Trowbridge-Reitz).
#include <sstream>

#include "materials/bxdfs/conductor_bxdf.h"
#include "materials/interface_parameters.h"
#include "materials/material_registry.h"
#include "core/spectrum.h"

namespace bendrt {

const char kConductorDoc[] = R"doc(### `conductor`
Metal: Trowbridge-Reitz (GGX) microfacets with the complex Fresnel term at each of the path's
wavelengths, a perfect mirror when the roughness is (effectively) zero. Visible-normal sampling.

| parameter | type | default | meaning |
|---|---|---|---|
| `eta` | spectrum texture, rgb or named spectrum | `metal-Cu-eta` | real part of the complex index of refraction |
| `k` | spectrum texture, rgb or named spectrum | `metal-Cu-k` | imaginary part (absorption) |
| `reflectance` | spectrum texture or rgb | — | instead of `eta`/`k`: the colour at normal incidence (eta = 1, k fitted) |
| `roughness` | float texture or float | 0 | sets both `uroughness` and `vroughness` |
| `uroughness` | float texture or float | `roughness` | along the tangent dP/du |
| `vroughness` | float texture or float | `roughness` | along the bitangent |
| `remaproughness` | bool | true | alpha = sqrt(roughness), as pbrt-v4 |

Named spectra: `metal-{Ag,Al,Au,Cu}-{eta,k}` (measured tables), `metal-CuZn-{eta,k}` (RGB, lifted).

    Material "conductor" "spectrum eta" "metal-Au-eta" "spectrum k" "metal-Au-k" "float roughness" 0.05
)doc";

namespace {
class ConductorMaterial final : public Material {
  public:
    ConductorMaterial(ConductorSpectra spectra, MicrofacetRoughness roughness)
        : spectra_(std::move(spectra)), roughness_(std::move(roughness)) {}

    const BxDF *GetBxDF(MaterialEvalContext &ctx, ScratchBuffer &scratch) const override {
        SampledSpectrum eta, k;
        spectra_.Evaluate(ctx.tex, ctx.lambda, &eta, &k);
        return scratch.Alloc<ConductorBxDF>(roughness_.Evaluate(ctx), eta, k);
    }
    std::string ToString() const override { return "conductor " + roughness_.ToString() + " " + spectra_.ToString(); }

  private:
    ConductorSpectra spectra_;
    MicrofacetRoughness roughness_;
};
}  // namespace

std::shared_ptr<Material> CreateConductorMaterial(const MaterialCreateContext &ctx) {
    return std::make_shared<ConductorMaterial>(GetConductorSpectra(ctx, ""),
                                               GetMicrofacetRoughness(ctx.params, "", ctx.textures));
}

}  // namespace bendrt
