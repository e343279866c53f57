// Texture "mix": (1 - amount) tex1 + amount tex2 (pbrt-v4's MixTexture).
#include "materials/textures/texture_registry.h"

namespace bendrt {

const char kMixTextureDoc[] = R"doc(### texture `mix`
Linear interpolation of two textures by a third, as pbrt-v4: (1 − amount)·tex1 + amount·tex2.
A texture whose weight is 0 is not evaluated.

| parameter | type | default | meaning |
|---|---|---|---|
| `tex1` | texture (same kind) or value | 0 | at amount 0 |
| `tex2` | texture (same kind) or value | 1 | at amount 1 |
| `amount` | float texture or float | 0.5 | the weight of tex2 (not clamped: values outside [0, 1] extrapolate, as pbrt-v4) |

    Texture "moss" "spectrum" "mix" "texture tex1" "stone" "texture tex2" "green" "texture amount" "noise"
)doc";

namespace {
class MixTexture final : public Texture {
  public:
    MixTexture(std::shared_ptr<const Texture> a, std::shared_ptr<const Texture> b, std::shared_ptr<const Texture> amount)
        : a_(std::move(a)), b_(std::move(b)), amount_(std::move(amount)) {}
    RGB Evaluate(const TextureEvalContext &ctx) const override {
        float t = amount_->EvaluateFloat(ctx);
        RGB a = t != 1 ? a_->Evaluate(ctx) : RGB(0.f), b = t != 0 ? b_->Evaluate(ctx) : RGB(0.f);
        return a * (1 - t) + b * t;
    }
    std::string ToString() const override {
        return "mix (" + a_->ToString() + ", " + b_->ToString() + ") by (" + amount_->ToString() + ")";
    }

  private:
    std::shared_ptr<const Texture> a_, b_, amount_;
};
}  // namespace

std::shared_ptr<const Texture> GetMixOperand(const TextureCreateContext &ctx, const char *name, float def) {
    return ctx.isFloat ? GetFloatTexture(ctx.params, name, def, ctx.textures)
                       : GetSpectrumTexture(ctx.params, name, RGB(def), ctx.textures, false);
}

std::shared_ptr<Texture> CreateMixTexture(const TextureCreateContext &ctx) {
    auto a = GetMixOperand(ctx, "tex1", 0.f), b = GetMixOperand(ctx, "tex2", 1.f);
    return std::make_shared<MixTexture>(a, b, GetFloatTexture(ctx.params, "amount", 0.5f, ctx.textures));
}

}  // namespace bendrt
