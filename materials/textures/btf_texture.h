// Texture "btf": a factorised BTF (UBO2014 DFMF/FMF file) looked up through the uv mapping.
// As a colour texture it evaluates to the value for light and view along the normal; the btf
// material evaluates it for actual directions.
#pragma once
#include <memory>

#include "materials/btf/dfmf_btf.h"
#include "materials/textures/measured_texture.h"

namespace bendrt {

// DfmfBtf::Load through the one file cache (core/file_cache.h): a scene may name a file many
// times; a file changed on disk since is loaded again.
std::shared_ptr<const DfmfBtf> LoadDfmfBtfCached(const std::string &path, bool nearest = false);

class BtfTexture final : public MeasuredTexture<DfmfBtf, BtfTexture> {
  public:
    static constexpr const char *kType = "btf", *kArticle = "a";
    using MeasuredTexture::MeasuredTexture;
    RGB Evaluate(const TextureEvalContext &ctx) const override {
        return Measured().Eval(St(ctx), Vector3f(0, 0, 1), Vector3f(0, 0, 1));
    }
};

std::shared_ptr<Texture> CreateBtfTexture(const TextureCreateContext &ctx);

}  // namespace bendrt
