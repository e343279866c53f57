#include "materials/textures/texture_registry.h"


namespace bendrt {

namespace {
struct Entry {
    const char *name;
    std::shared_ptr<Texture> (*create)(const TextureCreateContext &);
};
const Entry kTextures[] = {
    {"constant", ConstantTexture::Create},
    {"scale", CreateScaleTexture},
    {"checkerboard", CreateCheckerboardTexture},
    {"imagemap", CreateImageTexture},
};
}  // namespace

bool IsRegisteredTexture(const std::string &type) {
    for (const auto &e : kTextures)
        if (type == e.name) return true;
    return false;
}

std::shared_ptr<Texture> CreateTexture(const std::string &type, const TextureCreateContext &ctx) {
    for (const auto &e : kTextures)
        if (type == e.name) {
            auto t = e.create(ctx);
            ctx.params.ReportUnused();
            return t;
        }
    throw UserError(ctx.loc, type + ": texture type unknown.");
}

}  // namespace bendrt
