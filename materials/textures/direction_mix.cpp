// Texture "directionmix": tex1 where the surface faces `dir`, tex2 where it turns away
// (pbrt-v4's DirectionMixTexture).
#include "materials/textures/texture_registry.h"
#include "core/error.h"
#include "core/transform.h"

namespace bendrt {

const char kDirectionMixTextureDoc[] = R"doc(### texture `directionmix`
Blends two textures by how much the surface faces a direction, as pbrt-v4: with
amount = |n · dir| (n the geometric normal), amount·tex1 + (1 − amount)·tex2 — e.g. snow on
the upward faces. A texture whose weight is 0 is not evaluated.

| parameter | type | default | meaning |
|---|---|---|---|
| `tex1` | texture (same kind) or value | 0 | where the surface faces `dir` |
| `tex2` | texture (same kind) or value | 1 | where it is perpendicular to `dir` |
| `dir` | vector3 | 0 1 0 | in the texture's coordinate system (the CTM at its definition) |

    Texture "snowy" "spectrum" "directionmix" "texture tex1" "snow" "texture tex2" "rock" "vector3 dir" [0 0 1]
)doc";

namespace {
class DirectionMixTexture final : public Texture {
  public:
    DirectionMixTexture(std::shared_ptr<const Texture> a, std::shared_ptr<const Texture> b, const Vector3f &dir)
        : a_(std::move(a)), b_(std::move(b)), dir_(dir) {}
    RGB Evaluate(const TextureEvalContext &ctx) const override {
        float t = std::min(1.f, AbsDot(ctx.n, dir_));
        RGB a = t != 0 ? a_->Evaluate(ctx) : RGB(0.f), b = t != 1 ? b_->Evaluate(ctx) : RGB(0.f);
        return a * t + b * (1 - t);
    }
    std::string ToString() const override {
        return "directionmix (" + a_->ToString() + ", " + b_->ToString() + ") dir [" + std::to_string(dir_.x) + " " +
               std::to_string(dir_.y) + " " + std::to_string(dir_.z) + "]";
    }

  private:
    std::shared_ptr<const Texture> a_, b_;
    Vector3f dir_;
};
}  // namespace

std::shared_ptr<Texture> CreateDirectionMixTexture(const TextureCreateContext &ctx) {
    auto a = GetMixOperand(ctx, "tex1", 0.f), b = GetMixOperand(ctx, "tex2", 1.f);
    Vector3f dir = ctx.renderFromTexture.ApplyVector(ctx.params.GetOneVector3f("dir", Vector3f(0, 1, 0)));
    if (!(LengthSquared(dir) > 0))
        throw UserError(ctx.params.Find("dir") ? ctx.params.Find("dir")->loc : ctx.loc,
                        "directionmix: \"dir\" must not be the zero vector");
    return std::make_shared<DirectionMixTexture>(a, b, Normalize(dir));
}

}  // namespace bendrt
