#include "materials/textures/texture_registry.h"

#include "materials/textures/btf_texture.h"
#include "materials/textures/svbrdf_texture.h"

namespace bendrt {

namespace {
const TextureType kTextures[] = {
    {"constant", ConstantTexture::Create, kConstantTextureDoc},
    {"scale", CreateScaleTexture, kScaleTextureDoc},
    {"mix", CreateMixTexture, kMixTextureDoc},
    {"directionmix", CreateDirectionMixTexture, kDirectionMixTextureDoc},
    {"checkerboard", CreateCheckerboardTexture, kCheckerboardTextureDoc},
    {"imagemap", CreateImageTexture, kImagemapTextureDoc},
    {"svbrdf", CreateSvbrdfTexture, kSvbrdfTextureDoc},
    {"btf", CreateBtfTexture, kBtfTextureDoc},
};
}  // namespace

const Registry<TextureType> &TextureRegistry() {
    static const Registry<TextureType> r(kTextures, "texture type");
    return r;
}

std::shared_ptr<Texture> CreateTexture(const std::string &type, const TextureCreateContext &ctx) {
    auto t = TextureRegistry().Get(type, ctx.loc).create(ctx);
    ctx.params.ReportUnused();
    return t;
}

}  // namespace bendrt
