// Material "conductor": metal, smooth or rough (Trowbridge-Reitz).
#include <sstream>

#include "materials/bxdfs/conductor_bxdf.h"
#include "materials/material_registry.h"
#include "renderer/core/spectrum.h"

namespace bendrt {

const char kConductorDoc[] = R"doc(### `conductor`
Metal: Trowbridge-Reitz (GGX) microfacets with the complex Fresnel term per RGB channel, a
perfect mirror when the roughness is (effectively) zero. Visible-normal sampling.

| parameter | type | default | meaning |
|---|---|---|---|
| `eta` | spectrum texture, rgb or named spectrum | `metal-Cu-eta` | real part of the complex index of refraction |
| `k` | spectrum texture, rgb or named spectrum | `metal-Cu-k` | imaginary part (absorption) |
| `reflectance` | spectrum texture or rgb | — | instead of `eta`/`k`: the colour at normal incidence (eta = 1, k fitted) |
| `roughness` | float texture or float | 0 | sets both `uroughness` and `vroughness` |
| `uroughness` | float texture or float | `roughness` | along the tangent dP/du |
| `vroughness` | float texture or float | `roughness` | along the bitangent |
| `remaproughness` | bool | true | alpha = sqrt(roughness), as pbrt-v4 |

Named spectra: `metal-{Ag,Al,Au,Cu,CuZn}-{eta,k}`.

    Material "conductor" "spectrum eta" "metal-Au-eta" "spectrum k" "metal-Au-k" "float roughness" 0.05
)doc";

namespace {
class ConductorMaterial final : public Material {
  public:
    ConductorMaterial(std::shared_ptr<const Texture> eta, std::shared_ptr<const Texture> k,
                      std::shared_ptr<const Texture> reflectance, std::shared_ptr<const Texture> ur,
                      std::shared_ptr<const Texture> vr, bool remap)
        : eta_(std::move(eta)), k_(std::move(k)), reflectance_(std::move(reflectance)), ur_(std::move(ur)),
          vr_(std::move(vr)), remap_(remap) {}

    const BxDF *GetBxDF(MaterialEvalContext &ctx, ScratchBuffer &scratch) const override {
        float u = ur_->EvaluateFloat(ctx.tex), v = vr_->EvaluateFloat(ctx.tex);
        if (remap_) {
            u = TrowbridgeReitzDistribution::RoughnessToAlpha(u);
            v = TrowbridgeReitzDistribution::RoughnessToAlpha(v);
        }
        RGB eta, k;
        if (reflectance_) {
            // pbrt-v4: eta = 1 and k = 2 sqrt(r) / sqrt(1 - r) reproduce reflectance r at normal incidence.
            RGB r = reflectance_->Evaluate(ctx.tex);
            eta = RGB(1.f);
            for (int c = 0; c < 3; ++c) {
                float rc = std::clamp(r[c], 0.f, 0.9999f);
                k[c] = 2 * std::sqrt(rc) / std::sqrt(1 - rc);
            }
        } else {
            eta = eta_->Evaluate(ctx.tex);
            k = k_->Evaluate(ctx.tex);
        }
        return scratch.Alloc<ConductorBxDF>(TrowbridgeReitzDistribution(u, v), eta, k);
    }
    std::string ToString() const override {
        std::ostringstream s;
        s << "conductor uroughness=" << ur_->ToString() << " vroughness=" << vr_->ToString();
        if (reflectance_) s << " reflectance=" << reflectance_->ToString();
        else s << " eta=" << eta_->ToString() << " k=" << k_->ToString();
        return s.str();
    }

  private:
    std::shared_ptr<const Texture> eta_, k_, reflectance_, ur_, vr_;
    bool remap_;
};
}  // namespace

std::shared_ptr<Material> CreateConductorMaterial(const MaterialCreateContext &ctx) {
    const auto &p = ctx.params;
    auto reflectance = GetSpectrumTexture(p, "reflectance", std::nullopt, ctx.textures, true);
    std::shared_ptr<const Texture> eta, k;
    if (reflectance) {
        if (p.Find("eta") || p.Find("k"))
            throw UserError(ctx.loc, "conductor: give either \"reflectance\" or \"eta\"/\"k\", not both");
    } else {
        eta = GetSpectrumTexture(p, "eta", *NamedSpectrumRGB("metal-Cu-eta"), ctx.textures, false);
        k = GetSpectrumTexture(p, "k", *NamedSpectrumRGB("metal-Cu-k"), ctx.textures, false);
    }
    auto rough = GetFloatTexture(p, "roughness", 0.f, ctx.textures);
    auto ur = GetFloatTexture(p, "uroughness", std::nullopt, ctx.textures);
    auto vr = GetFloatTexture(p, "vroughness", std::nullopt, ctx.textures);
    bool remap = p.GetOneBool("remaproughness", true);
    return std::make_shared<ConductorMaterial>(eta, k, reflectance, ur ? ur : rough, vr ? vr : rough, remap);
}

}  // namespace bendrt
