// Texture "checkerboard": alternating squares in the mapped plane.
#include <cmath>

#include "materials/textures/texture_registry.h"

namespace bendrt {

const char kCheckerboardTextureDoc[] = R"doc(### texture `checkerboard`
Alternating `tex1`/`tex2` squares over the mapped (s, t) plane; 2D only.

| parameter | type | default | meaning |
|---|---|---|---|
| `tex1` | texture or value | 1 | squares where floor(s) + floor(t) is even |
| `tex2` | texture or value | 0 | the others |
| `dimension` | integer | 2 | only 2 is supported |

Mapping parameters (all 2D textures): `mapping` = `uv` (with `uscale`, `vscale`, `udelta`,
`vdelta`), `spherical`, `cylindrical` or `planar` (with `v1`, `v2`, `udelta`, `vdelta`).

    Texture "checks" "spectrum" "checkerboard" "float uscale" 8 "float vscale" 8 "rgb tex1" [1 1 1] "rgb tex2" [0 0 0]
)doc";

namespace {
class CheckerboardTexture final : public Texture {
  public:
    CheckerboardTexture(TextureMapping2D mapping, std::shared_ptr<const Texture> a, std::shared_ptr<const Texture> b)
        : mapping_(mapping), tex1_(std::move(a)), tex2_(std::move(b)) {}
    RGB Evaluate(const TextureEvalContext &ctx) const override {
        Point2f st = mapping_.Map(ctx);
        bool even = (int(std::floor(st.x)) + int(std::floor(st.y))) % 2 == 0;
        return even ? tex1_->Evaluate(ctx) : tex2_->Evaluate(ctx);
    }
    std::string ToString() const override {
        return "checkerboard (" + tex1_->ToString() + ", " + tex2_->ToString() + ")";
    }

  private:
    TextureMapping2D mapping_;
    std::shared_ptr<const Texture> tex1_, tex2_;
};
}  // namespace

std::shared_ptr<Texture> CreateCheckerboardTexture(const TextureCreateContext &ctx) {
    int dim = ctx.params.GetOneInt("dimension", 2);
    if (dim != 2) throw UserError(ctx.loc, "checkerboard: only \"dimension\" 2 is supported");
    auto mapping = TextureMapping2D::Create(ctx.params, ctx.renderFromTexture, ctx.loc);
    auto t1 = ctx.isFloat ? GetFloatTexture(ctx.params, "tex1", 1.f, ctx.textures)
                          : GetSpectrumTexture(ctx.params, "tex1", RGB(1.f), ctx.textures, false);
    auto t2 = ctx.isFloat ? GetFloatTexture(ctx.params, "tex2", 0.f, ctx.textures)
                          : GetSpectrumTexture(ctx.params, "tex2", RGB(0.f), ctx.textures, false);
    return std::make_shared<CheckerboardTexture>(mapping, t1, t2);
}

}  // namespace bendrt
