// Texture "svbrdf": Ashikhmin-Shirley parameter maps (SvbrdfMaps) from one EXR, looked up
// bilinearly with wrap through the uv mapping. As a colour texture it evaluates to Rd; the
// svbrdf material reads all parameters. As for imagemap, t = 0 is the image's bottom row.
#pragma once
#include <memory>

#include "materials/svbrdf_maps.h"
#include "materials/textures/measured_texture.h"

namespace bendrt {

class SvbrdfTexture final : public MeasuredTexture<SvbrdfMaps, SvbrdfTexture> {
  public:
    static constexpr const char *kType = "svbrdf", *kArticle = "an";
    using MeasuredTexture::MeasuredTexture;
    RGB Evaluate(const TextureEvalContext &ctx) const override { return Parameters(ctx).Rd; }
    AsParameters Parameters(const TextureEvalContext &ctx) const { return Measured().Lookup(St(ctx)); }
};

std::shared_ptr<Texture> CreateSvbrdfTexture(const TextureCreateContext &ctx);

}  // namespace bendrt
