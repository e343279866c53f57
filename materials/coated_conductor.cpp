// Material "coatedconductor": a dielectric coat over a metal (pbrt-v4's
// CoatedConductorMaterial), evaluated by the layered random walk.
#include "materials/bxdfs/conductor_bxdf.h"
#include "materials/bxdfs/dielectric_bxdf.h"
#include "materials/interface_parameters.h"
#include "materials/material_registry.h"

namespace bendrt {

const char kCoatedConductorDoc[] = R"doc(### `coatedconductor`
A dielectric coat over a conductor, each smooth or rough (Trowbridge-Reitz), with an optional
scattering medium between them: pbrt-v4's layered BSDF (a stochastic random walk; f, sampling
and pdf are Monte Carlo estimates, deterministic per direction pair). The metal's eta and k are
taken relative to the coat (divided by `interface.eta`), as pbrt-v4. Two-sided.

| parameter | type | default | meaning |
|---|---|---|---|
| `interface.eta` | float or spectrum | 1.5 | the coat's index of refraction; a spectrum that varies disperses (the path keeps its hero wavelength, as pbrt-v4) |
| `interface.roughness` | float texture or float | 0 | the coat's; sets `interface.uroughness` and `interface.vroughness` |
| `interface.uroughness`, `interface.vroughness` | float texture or float | `interface.roughness` | |
| `conductor.eta` | spectrum texture, rgb or named spectrum | `metal-Cu-eta` | the metal's IOR (real part) |
| `conductor.k` | spectrum texture, rgb or named spectrum | `metal-Cu-k` | its absorption |
| `reflectance` | spectrum texture or rgb | — | instead of `conductor.eta`/`k`: the metal's colour at normal incidence |
| `conductor.roughness` | float texture or float | 0 | sets `conductor.uroughness` and `conductor.vroughness` |
| `conductor.uroughness`, `conductor.vroughness` | float texture or float | `conductor.roughness` | |
| `remaproughness` | bool | true | alpha = sqrt(roughness), for both interfaces |
| `thickness`, `albedo`, `g`, `maxdepth`, `nsamples` | | 0.01, 0, 0, 10, 1 | the slab, as `coateddiffuse` |

    Material "coatedconductor" "float interface.roughness" 0.05 "spectrum conductor.eta" "metal-Au-eta"
        "spectrum conductor.k" "metal-Au-k" "float conductor.roughness" 0.2
)doc";

namespace {
class CoatedConductorMaterial final : public Material {
  public:
    CoatedConductorMaterial(float interfaceEta, std::shared_ptr<const Spectrum> spectralEta,
                            MicrofacetRoughness interfaceRoughness, ConductorSpectra metal,
                            MicrofacetRoughness metalRoughness, CoatingSlab slab)
        : interfaceEta_(interfaceEta), spectralEta_(std::move(spectralEta)),
          interfaceRoughness_(std::move(interfaceRoughness)), metal_(std::move(metal)),
          metalRoughness_(std::move(metalRoughness)), slab_(std::move(slab)) {}
    const BxDF *GetBxDF(MaterialEvalContext &ctx, ScratchBuffer &scratch) const override {
        // A dispersive coat first: it may terminate the secondary wavelengths the metal then sees.
        const float coatEta = IORAt(interfaceEta_, spectralEta_.get(), ctx.lambda);
        SampledSpectrum eta, k;
        metal_.Evaluate(ctx.tex, ctx.lambda, &eta, &k);
        // The metal borders the coat, not the outside.
        eta /= coatEta;
        k /= coatEta;
        const BxDF *top = scratch.Alloc<DielectricBxDF>(coatEta, interfaceRoughness_.Evaluate(ctx));
        const BxDF *bottom = scratch.Alloc<ConductorBxDF>(metalRoughness_.Evaluate(ctx), eta, k);
        return scratch.Alloc<LayeredBxDF>(top, bottom, slab_.Evaluate(ctx.tex, ctx.lambda));
    }
    std::string ToString() const override {
        return "coatedconductor interface.eta=" + std::to_string(interfaceEta_) + " interface." +
               interfaceRoughness_.ToString() + " conductor." + metalRoughness_.ToString() + " " +
               metal_.ToString() + " " + slab_.ToString();
    }

  private:
    float interfaceEta_;
    std::shared_ptr<const Spectrum> spectralEta_;  // nullptr: no dispersion
    MicrofacetRoughness interfaceRoughness_;
    ConductorSpectra metal_;
    MicrofacetRoughness metalRoughness_;
    CoatingSlab slab_;
};
}  // namespace

std::shared_ptr<Material> CreateCoatedConductorMaterial(const MaterialCreateContext &ctx) {
    return std::make_shared<CoatedConductorMaterial>(
        GetScalarIOR(ctx.params, "interface.eta", 1.5f), GetDispersiveIOR(ctx.params, "interface.eta"),
        GetMicrofacetRoughness(ctx.params, "interface.", ctx.textures),
        GetConductorSpectra(ctx, "conductor."), GetMicrofacetRoughness(ctx.params, "conductor.", ctx.textures),
        GetCoatingSlab(ctx));
}

}  // namespace bendrt
