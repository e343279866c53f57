// Material "btf": a measured BTF (the btf texture) as a BSDF.
#include "materials/bxdfs/btf_bxdf.h"
#include "materials/material_registry.h"
#include "materials/measured_texture_material.h"
#include "materials/textures/btf_texture.h"

namespace bendrt {

const char kBtfDoc[] = R"doc(### `btf`
A measured bidirectional texture function as a BSDF: the `btf` texture's value for the light and
view directions in the shading frame (+x = tangent dP/du, so φ = 0 runs along u), divided by
cos θ_i when the file's `cosine_flag` says the light's foreshortening is in the data. Sampled
cosine-weighted, with MIS against light sampling. Two-sided.

| parameter | type | default | meaning |
|---|---|---|---|
| `btf` | texture (a `btf` texture) | (required) | the BTF |

    Texture "wool" "spectrum" "btf" "string filename" "wool.btf"
    Material "btf" "texture btf" "wool"
)doc";

namespace {
class BtfMaterial final : public MeasuredTextureMaterial<BtfTexture> {
  public:
    using MeasuredTextureMaterial::MeasuredTextureMaterial;
    const BxDF *GetBxDF(MaterialEvalContext &ctx, ScratchBuffer &scratch) const override {
        return scratch.Alloc<BtfBxDF>(&tex_->Measured(), tex_->St(ctx.tex), ctx.lambda);
    }
};
}  // namespace

std::shared_ptr<Material> CreateBtfMaterial(const MaterialCreateContext &ctx) { return std::make_shared<BtfMaterial>(ctx); }

}  // namespace bendrt
