// Material "thindielectric": pbrt-v4's ThinDielectricMaterial, a thin pane of glass.
#include "materials/bxdfs/thin_dielectric_bxdf.h"
#include "materials/interface_parameters.h"
#include "materials/material_registry.h"

namespace bendrt {

const char kThinDielectricDoc[] = R"doc(### `thindielectric`
A thin dielectric slab (a window pane): specular reflection and straight-through transmission,
each including the light bounced inside the slab, as pbrt-v4's `thindielectric`.

| parameter | type | default | meaning |
|---|---|---|---|
| `eta` | float, spectrum or named spectrum | 1.5 | the slab's index of refraction; one varying with wavelength keeps the path's hero wavelength only (pbrt-v4) |
)doc";

namespace {
class ThinDielectricMaterial final : public Material {
  public:
    ThinDielectricMaterial(float eta, std::shared_ptr<const Spectrum> spectralEta)
        : eta_(eta), spectralEta_(std::move(spectralEta)) {}
    const BxDF *GetBxDF(MaterialEvalContext &ctx, ScratchBuffer &scratch) const override {
        return scratch.Alloc<ThinDielectricBxDF>(IORAt(eta_, spectralEta_.get(), ctx.lambda));
    }
    std::string ToString() const override { return "thindielectric eta=" + std::to_string(eta_); }

  private:
    float eta_;
    std::shared_ptr<const Spectrum> spectralEta_;
};
}  // namespace

std::shared_ptr<Material> CreateThinDielectricMaterial(const MaterialCreateContext &ctx) {
    return std::make_shared<ThinDielectricMaterial>(GetScalarIOR(ctx.params, "eta", 1.5f), GetDispersiveIOR(ctx.params, "eta"));
}

}  // namespace bendrt
