#include "materials/textures/texture_registry.h"

#include "materials/textures/btf_texture.h"
#include "materials/textures/svbrdf_texture.h"


namespace bendrt {

namespace {
struct Entry {
    const char *name;
    std::shared_ptr<Texture> (*create)(const TextureCreateContext &);
    const char *doc;
};
const Entry kTextures[] = {
    {"constant", ConstantTexture::Create, kConstantTextureDoc},
    {"scale", CreateScaleTexture, kScaleTextureDoc},
    {"checkerboard", CreateCheckerboardTexture, kCheckerboardTextureDoc},
    {"imagemap", CreateImageTexture, kImagemapTextureDoc},
    {"svbrdf", CreateSvbrdfTexture, kSvbrdfTextureDoc},
    {"btf", CreateBtfTexture, kBtfTextureDoc},
};
}  // namespace

bool IsRegisteredTexture(const std::string &type) {
    for (const auto &e : kTextures)
        if (type == e.name) return true;
    return false;
}

std::vector<std::string> RegisteredTextures() {
    std::vector<std::string> r;
    for (const auto &e : kTextures) r.push_back(e.name);
    return r;
}

const char *TextureDoc(const std::string &type) {
    for (const auto &e : kTextures)
        if (type == e.name) return e.doc;
    return nullptr;
}

std::string TextureReferenceMarkdown() {
    std::string s;
    for (const auto &e : kTextures) s += std::string(s.empty() ? "" : "\n") + e.doc;
    return s;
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
