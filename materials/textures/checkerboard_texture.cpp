// Texture "checkerboard": alternating tex1/tex2 squares in the mapped (s, t) plane
// (2D only; pbrt-v4's 3D variant and its antialiasing are not implemented).
//   texture tex1 (default 1), texture tex2 (default 0), integer dimension (2),
//   plus the mapping parameters (mapping, uscale, vscale, udelta, vdelta).
#include <cmath>

#include "materials/textures/texture_registry.h"

namespace bendrt {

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
