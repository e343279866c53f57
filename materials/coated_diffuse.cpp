// Material "coateddiffuse": a dielectric coat over a Lambertian base (pbrt-v4's
// CoatedDiffuseMaterial), evaluated by the layered random walk.
#include "materials/bxdfs/dielectric_bxdf.h"
#include "materials/bxdfs/diffuse_bxdf.h"
#include "materials/interface_parameters.h"
#include "materials/material_registry.h"

namespace bendrt {

const char kCoatedDiffuseDoc[] = R"doc(### `coateddiffuse`
A dielectric coat (smooth or rough) over a Lambertian base, with an optional scattering medium
between them: pbrt-v4's layered BSDF, a stochastic random walk between the two interfaces
(f, sampling and pdf are Monte Carlo estimates, deterministic per direction pair). Two-sided.
One deliberate difference: where f's random walk leaves through a rough coat, its MIS weight
uses the density of the strategy it competes with for that direction (pbrt-v4 uses the exit's
density for the opposite direction, which makes f ~8 % brighter than what Sample_f converges to
for a rough coat — pbrt-v4 issue #187); and the pdf counts the coat's reflection with its
Fresnel probability. Renders converge to the image of Sample_f's random walk.

| parameter | type | default | meaning |
|---|---|---|---|
| `reflectance` | spectrum texture, rgb or float | 0.5 | the base's albedo |
| `eta` | float or spectrum | 1.5 | the coat's index of refraction; a spectrum that varies disperses (the path keeps its hero wavelength, as pbrt-v4) |
| `roughness` | float texture or float | 0 | the coat's; sets `uroughness` and `vroughness` |
| `uroughness`, `vroughness` | float texture or float | `roughness` | along dP/du and the bitangent |
| `remaproughness` | bool | true | alpha = sqrt(roughness) |
| `thickness` | float texture or float | 0.01 | of the slab, in units of its mean free path |
| `albedo` | spectrum texture or rgb | 0 | single-scattering albedo of the slab (0: it only attenuates) |
| `g` | float texture or float | 0 | Henyey-Greenstein asymmetry of the slab's scattering |
| `maxdepth` | integer | 10 | scattering events per random walk |
| `nsamples` | integer | 1 | random walks averaged per evaluation |

    Material "coateddiffuse" "rgb reflectance" [0.6 0.2 0.1] "float roughness" 0.02
)doc";

namespace {
class CoatedDiffuseMaterial final : public Material {
  public:
    CoatedDiffuseMaterial(std::shared_ptr<const Texture> reflectance, float eta, std::shared_ptr<const Spectrum> spectralEta,
                          MicrofacetRoughness roughness, CoatingSlab slab)
        : reflectance_(std::move(reflectance)), eta_(eta), spectralEta_(std::move(spectralEta)),
          roughness_(std::move(roughness)), slab_(std::move(slab)) {}
    const BxDF *GetBxDF(MaterialEvalContext &ctx, ScratchBuffer &scratch) const override {
        SampledSpectrum r = ClampZero(reflectance_->EvaluateSpectrum(ctx.tex, SpectrumKind::Albedo, ctx.lambda));
        const BxDF *top = scratch.Alloc<DielectricBxDF>(IORAt(eta_, spectralEta_.get(), ctx.lambda), roughness_.Evaluate(ctx));
        const BxDF *bottom = scratch.Alloc<DiffuseBxDF>(Map(r, [](float x) { return std::min(x, 1.f); }));
        return scratch.Alloc<LayeredBxDF>(top, bottom, slab_.Evaluate(ctx.tex, ctx.lambda));
    }
    std::string ToString() const override {
        return "coateddiffuse reflectance=" + reflectance_->ToString() + " eta=" + std::to_string(eta_) + " " +
               roughness_.ToString() + " " + slab_.ToString();
    }

  private:
    std::shared_ptr<const Texture> reflectance_;
    float eta_;
    std::shared_ptr<const Spectrum> spectralEta_;  // nullptr: no dispersion
    MicrofacetRoughness roughness_;
    CoatingSlab slab_;
};
}  // namespace

std::shared_ptr<Material> CreateCoatedDiffuseMaterial(const MaterialCreateContext &ctx) {
    return std::make_shared<CoatedDiffuseMaterial>(
        GetSpectrumTexture(ctx.params, "reflectance", RGB(0.5f), ctx.textures, true),
        GetScalarIOR(ctx.params, "eta", 1.5f), GetDispersiveIOR(ctx.params, "eta"), GetMicrofacetRoughness(ctx.params, "", ctx.textures),
        GetCoatingSlab(ctx));
}

}  // namespace bendrt
