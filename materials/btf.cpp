// Material "btf": a measured BTF (the btf texture) as a BSDF.
#include "materials/bxdfs/btf_bxdf.h"
#include "materials/material_registry.h"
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
class BtfMaterial final : public Material {
  public:
    explicit BtfMaterial(std::shared_ptr<const BtfTexture> tex) : tex_(std::move(tex)) {}
    const BxDF *GetBxDF(MaterialEvalContext &ctx, ScratchBuffer &scratch) const override {
        return scratch.Alloc<BtfBxDF>(&tex_->Btf(), tex_->St(ctx.tex));
    }
    std::string ToString() const override { return "btf " + tex_->ToString(); }

    const Texture *MeasuredTexture() const override { return tex_.get(); }

  private:
    std::shared_ptr<const BtfTexture> tex_;
};
}  // namespace

std::shared_ptr<Material> CreateBtfMaterial(const MaterialCreateContext &ctx) {
    std::string name = ctx.params.GetTexture("btf");
    if (name.empty()) throw UserError(ctx.loc, "btf: \"texture btf\" must name a btf texture");
    auto it = ctx.textures.spectra.find(name);
    if (it == ctx.textures.spectra.end())
        throw UserError(ctx.params.Find("btf")->loc,
                        "\"" + name + "\": couldn't find spectrum texture named \"" + name + "\" for parameter \"btf\"");
    auto tex = std::dynamic_pointer_cast<const BtfTexture>(it->second);
    if (!tex)
        throw UserError(ctx.params.Find("btf")->loc,
                        "\"btf\": texture \"" + name + "\" is not a btf texture (" + it->second->ToString() + ")");
    return std::make_shared<BtfMaterial>(tex);
}

}  // namespace bendrt
