// Material "dielectric": glass-like interface, smooth or rough.
#include <sstream>

#include "materials/bxdfs/dielectric_bxdf.h"
#include "materials/material_registry.h"

namespace bendrt {

const char kDielectricDoc[] = R"doc(### `dielectric`
A glass-like interface: smooth (specular reflection and refraction chosen by Fresnel) or rough
(Trowbridge-Reitz microfacets, Walter et al. 2007). Transmitted radiance is scaled by 1/η².

| parameter | type | default | meaning |
|---|---|---|---|
| `eta` | float, spectrum or named spectrum | 1.5 | index of refraction inside / outside; a spectrum is averaged (no dispersion) |
| `roughness` | float texture or float | 0 | sets both `uroughness` and `vroughness` |
| `uroughness` | float texture or float | `roughness` | along the tangent dP/du |
| `vroughness` | float texture or float | `roughness` | along the bitangent |
| `remaproughness` | bool | true | alpha = sqrt(roughness) |

    Material "dielectric" "float eta" 1.5
)doc";

namespace {
class DielectricMaterial final : public Material {
  public:
    DielectricMaterial(float eta, std::shared_ptr<const Texture> ur, std::shared_ptr<const Texture> vr, bool remap)
        : eta_(eta), ur_(std::move(ur)), vr_(std::move(vr)), remap_(remap) {}
    const BxDF *GetBxDF(MaterialEvalContext &ctx, ScratchBuffer &scratch) const override {
        float u = ur_->EvaluateFloat(ctx.tex), v = vr_->EvaluateFloat(ctx.tex);
        if (remap_) {
            u = TrowbridgeReitzDistribution::RoughnessToAlpha(u);
            v = TrowbridgeReitzDistribution::RoughnessToAlpha(v);
        }
        return scratch.Alloc<DielectricBxDF>(eta_, TrowbridgeReitzDistribution(u, v));
    }
    std::string ToString() const override {
        std::ostringstream s;
        s << "dielectric eta=" << eta_ << " uroughness=" << ur_->ToString() << " vroughness=" << vr_->ToString();
        return s.str();
    }

  private:
    float eta_;
    std::shared_ptr<const Texture> ur_, vr_;
    bool remap_;
};

}  // namespace

std::shared_ptr<Material> CreateDielectricMaterial(const MaterialCreateContext &ctx) {
    const auto &p = ctx.params;
    float eta = 1.5f;
    if (const ParsedParameter *e = p.Find("eta")) {
        if (e->type == "float") eta = p.GetOneFloat("eta", 1.5f);
        else eta = p.GetOneRGB("eta", RGB(1.5f)).Average();
        if (!(eta > 0)) throw UserError(e->loc, "\"eta\": must be positive");
    }
    auto rough = GetFloatTexture(p, "roughness", 0.f, ctx.textures);
    auto ur = GetFloatTexture(p, "uroughness", std::nullopt, ctx.textures);
    auto vr = GetFloatTexture(p, "vroughness", std::nullopt, ctx.textures);
    bool remap = p.GetOneBool("remaproughness", true);
    return std::make_shared<DielectricMaterial>(eta, ur ? ur : rough, vr ? vr : rough, remap);
}

}  // namespace bendrt
