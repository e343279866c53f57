// Material "hair": pbrt-v4's HairMaterial over HairBxDF (Chiang et al. 2016), for `curve`.
#include <sstream>

#include "materials/bxdfs/hair_bxdf.h"
#include "materials/material_registry.h"
#include "core/error.h"

namespace bendrt {

const char kHairDoc[] = R"doc(### `hair`
Hair and fur fibres (Chiang et al. 2016, as pbrt-v4's HairBxDF): a rough dielectric cylinder
with a pigmented interior. The colour comes from one of `sigma_a`, `reflectance`, or the melanin
concentrations (default: `eumelanin` 1.3, brown hair). Meant for the `curve` shape, whose v
coordinate runs across the fibre (the model needs where across its width a ray hit).

| parameter | type | default | meaning |
|---|---|---|---|
| `sigma_a` | spectrum texture or rgb | — | absorption coefficient inside the fibre, per unit of its diameter |
| `reflectance` | spectrum texture or rgb | — | instead: the colour the hair should have (Chiang's inversion) |
| `eumelanin` | float texture or float | 1.3 when no colour is given | dark pigment concentration (0.3 blond … 8 black) |
| `pheomelanin` | float texture or float | 0 | red pigment concentration |
| `eta` | float texture or float | 1.55 | index of refraction of the fibre |
| `beta_m` | float texture or float | 0.3 | longitudinal roughness, in [0, 1] |
| `beta_n` | float texture or float | 0.3 | azimuthal roughness, in [0, 1] |
| `alpha` | float texture or float | 2 | tilt of the cuticle scales, degrees |

    Material "hair" "float eumelanin" 0.3 "float beta_m" 0.25
)doc";

namespace {
class HairMaterial final : public Material {
  public:
    HairMaterial(std::shared_ptr<const Texture> sigma_a, std::shared_ptr<const Texture> reflectance,
                 std::shared_ptr<const Texture> eumelanin, std::shared_ptr<const Texture> pheomelanin,
                 std::shared_ptr<const Texture> eta, std::shared_ptr<const Texture> beta_m,
                 std::shared_ptr<const Texture> beta_n, std::shared_ptr<const Texture> alpha)
        : sigma_a_(std::move(sigma_a)), reflectance_(std::move(reflectance)), eumelanin_(std::move(eumelanin)),
          pheomelanin_(std::move(pheomelanin)), eta_(std::move(eta)), beta_m_(std::move(beta_m)),
          beta_n_(std::move(beta_n)), alpha_(std::move(alpha)) {}
    const BxDF *GetBxDF(MaterialEvalContext &ctx, ScratchBuffer &scratch) const override {
        float bm = std::clamp(beta_m_->EvaluateFloat(ctx.tex), 0.f, 1.f);
        float bn = std::clamp(beta_n_->EvaluateFloat(ctx.tex), 0.f, 1.f);
        RGB sa;
        if (sigma_a_) sa = ClampZero(sigma_a_->Evaluate(ctx.tex));
        else if (reflectance_) sa = HairBxDF::SigmaAFromReflectance(ClampZero(reflectance_->Evaluate(ctx.tex)), bn);
        else
            sa = HairBxDF::SigmaAFromConcentration(std::max(0.f, eumelanin_->EvaluateFloat(ctx.tex)),
                                                   std::max(0.f, pheomelanin_->EvaluateFloat(ctx.tex)));
        // pbrt-v4: the offset across the fibre is the curve's v, from -1 to 1.
        float h = -1 + 2 * ctx.tex.uv.y;
        return scratch.Alloc<HairBxDF>(h, eta_->EvaluateFloat(ctx.tex), LiftRGB(sa, SpectrumKind::Unbounded, ctx.lambda),
                                       bm, bn, alpha_->EvaluateFloat(ctx.tex));
    }
    std::string ToString() const override {
        std::ostringstream s;
        s << "hair eta=" << eta_->ToString() << " beta_m=" << beta_m_->ToString() << " beta_n=" << beta_n_->ToString();
        return s.str();
    }

  private:
    std::shared_ptr<const Texture> sigma_a_, reflectance_, eumelanin_, pheomelanin_, eta_, beta_m_, beta_n_, alpha_;
};
}  // namespace

std::shared_ptr<Material> CreateHairMaterial(const MaterialCreateContext &ctx) {
    const auto &p = ctx.params;
    auto sigma_a = GetSpectrumTexture(p, "sigma_a", std::nullopt, ctx.textures, false);
    auto reflectance = GetSpectrumTexture(p, "reflectance", std::nullopt, ctx.textures, true);
    auto eumelanin = GetFloatTexture(p, "eumelanin", std::nullopt, ctx.textures);
    auto pheomelanin = GetFloatTexture(p, "pheomelanin", std::nullopt, ctx.textures);
    int given = !!sigma_a + !!reflectance + !!(eumelanin || pheomelanin);
    if (given > 1)
        throw UserError(ctx.loc, "hair: give one of \"sigma_a\", \"reflectance\" or \"eumelanin\"/\"pheomelanin\"");
    if (given == 0) eumelanin = GetFloatTexture(p, "eumelanin", 1.3f, ctx.textures);
    if (!eumelanin) eumelanin = GetFloatTexture(p, "eumelanin", 0.f, ctx.textures);
    if (!pheomelanin) pheomelanin = GetFloatTexture(p, "pheomelanin", 0.f, ctx.textures);
    return std::make_shared<HairMaterial>(sigma_a, reflectance, eumelanin, pheomelanin,
                                          GetFloatTexture(p, "eta", 1.55f, ctx.textures),
                                          GetFloatTexture(p, "beta_m", 0.3f, ctx.textures),
                                          GetFloatTexture(p, "beta_n", 0.3f, ctx.textures),
                                          GetFloatTexture(p, "alpha", 2.f, ctx.textures));
}

}  // namespace bendrt
