// Material "diffusetransmission": Lambertian reflection and transmission.
#include <sstream>

#include "materials/bxdfs/diffuse_transmission_bxdf.h"
#include "materials/material_registry.h"

namespace bendrt {

const char kDiffuseTransmissionDoc[] = R"doc(### `diffusetransmission`
Lambertian reflection R/π on the viewer's side and Lambertian transmission T/π to the other
side (pbrt-v4): thin translucent sheets such as leaves, paper or lamp shades. R + T ≤ 1
conserves energy.

| parameter | type | default | meaning |
|---|---|---|---|
| `reflectance` | spectrum texture, rgb, spectrum or float | 0.25 | R |
| `transmittance` | spectrum texture, rgb, spectrum or float | 0.25 | T |
| `scale` | float | 1 | multiplies both (each channel then clamped to [0, 1]) |

    Material "diffusetransmission" "rgb reflectance" [0.3 0.4 0.1] "rgb transmittance" [0.4 0.5 0.1]
)doc";

namespace {
RGB Clamp01(const RGB &c) {
    return RGB(std::clamp(c.r, 0.f, 1.f), std::clamp(c.g, 0.f, 1.f), std::clamp(c.b, 0.f, 1.f));
}

class DiffuseTransmissionMaterial final : public Material {
  public:
    DiffuseTransmissionMaterial(std::shared_ptr<const Texture> r, std::shared_ptr<const Texture> t, float scale)
        : r_(std::move(r)), t_(std::move(t)), scale_(scale) {}
    const BxDF *GetBxDF(MaterialEvalContext &ctx, ScratchBuffer &scratch) const override {
        auto lift = [&](const Texture &t) {
            return LiftRGB(Clamp01(t.Evaluate(ctx.tex) * scale_), SpectrumKind::Albedo, ctx.lambda);
        };
        return scratch.Alloc<DiffuseTransmissionBxDF>(lift(*r_), lift(*t_));
    }
    std::string ToString() const override {
        std::ostringstream s;
        s << "diffusetransmission reflectance=" << r_->ToString() << " transmittance=" << t_->ToString()
          << " scale=" << scale_;
        return s.str();
    }

  private:
    std::shared_ptr<const Texture> r_, t_;
    float scale_;
};
}  // namespace

std::shared_ptr<Material> CreateDiffuseTransmissionMaterial(const MaterialCreateContext &ctx) {
    return std::make_shared<DiffuseTransmissionMaterial>(
        GetSpectrumTexture(ctx.params, "reflectance", RGB(0.25f), ctx.textures, false),
        GetSpectrumTexture(ctx.params, "transmittance", RGB(0.25f), ctx.textures, false),
        ctx.params.GetOneFloat("scale", 1.f));
}

}  // namespace bendrt
