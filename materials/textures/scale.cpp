// Texture "scale": tex * scale.
#include <sstream>

#include "materials/textures/texture_registry.h"

namespace bendrt {

const char kScaleTextureDoc[] = R"doc(### texture `scale`
The product of a texture and a factor.

| parameter | type | default | meaning |
|---|---|---|---|
| `tex` | texture (same kind) or value | 1 | the texture to scale |
| `scale` | float texture or float | 1 | the factor |

    Texture "dim" "spectrum" "scale" "texture tex" "wood" "float scale" 0.5
)doc";

namespace {
class ScaleTexture final : public Texture {
  public:
    ScaleTexture(std::shared_ptr<const Texture> tex, std::shared_ptr<const Texture> scale)
        : tex_(std::move(tex)), scale_(std::move(scale)) {}
    RGB Evaluate(const TextureEvalContext &ctx) const override {
        float s = scale_->EvaluateFloat(ctx);
        return s == 0 ? RGB(0.f) : tex_->Evaluate(ctx) * s;
    }
    std::string ToString() const override { return "scale (" + tex_->ToString() + ") * (" + scale_->ToString() + ")"; }

  private:
    std::shared_ptr<const Texture> tex_, scale_;
};
}  // namespace

std::shared_ptr<Texture> CreateScaleTexture(const TextureCreateContext &ctx) {
    auto tex = ctx.isFloat ? GetFloatTexture(ctx.params, "tex", 1.f, ctx.textures)
                           : GetSpectrumTexture(ctx.params, "tex", RGB(1.f), ctx.textures, false);
    auto scale = GetFloatTexture(ctx.params, "scale", 1.f, ctx.textures);
    return std::make_shared<ScaleTexture>(tex, scale);
}

}  // namespace bendrt
