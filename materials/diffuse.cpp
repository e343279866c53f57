// Material "diffuse": Lambertian reflection.
#include "materials/bxdfs/diffuse_bxdf.h"
#include "materials/material_registry.h"

namespace bendrt {

const char kDiffuseDoc[] = R"doc(### `diffuse`
Lambertian reflection, R/π.

| parameter | type | default | meaning |
|---|---|---|---|
| `reflectance` | spectrum texture, rgb, spectrum or float | 0.5 | albedo; each channel in [0, 1] |

    Material "diffuse" "rgb reflectance" [ 0.8 0.2 0.1 ]
)doc";

namespace {
class DiffuseMaterial final : public Material {
  public:
    explicit DiffuseMaterial(std::shared_ptr<const Texture> reflectance) : reflectance_(std::move(reflectance)) {}
    const BxDF *GetBxDF(MaterialEvalContext &ctx, ScratchBuffer &scratch) const override {
        SampledSpectrum r = ClampZero(reflectance_->EvaluateSpectrum(ctx.tex, SpectrumKind::Albedo, ctx.lambda));
        return scratch.Alloc<DiffuseBxDF>(Map(r, [](float x) { return std::min(x, 1.f); }));
    }
    std::string ToString() const override { return "diffuse reflectance=" + reflectance_->ToString(); }

  private:
    std::shared_ptr<const Texture> reflectance_;
};
}  // namespace

std::shared_ptr<Material> CreateDiffuseMaterial(const MaterialCreateContext &ctx) {
    return std::make_shared<DiffuseMaterial>(
        GetSpectrumTexture(ctx.params, "reflectance", RGB(0.5f), ctx.textures, true));
}

}  // namespace bendrt
