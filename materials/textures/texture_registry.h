// The texture classes, one table: name -> Create. A new class is one file plus one row.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "materials/textures/texture.h"
#include "core/file_path.h"
#include "core/registry.h"

namespace bendrt {

struct TextureType {
    const char *name;
    std::shared_ptr<Texture> (*create)(const TextureCreateContext &);
    const char *doc;
};
const Registry<TextureType> &TextureRegistry();

std::shared_ptr<Texture> CreateTexture(const std::string &type, const TextureCreateContext &ctx);

// Documentation blocks; each opens its texture class's file.
extern const char kConstantTextureDoc[], kScaleTextureDoc[], kMixTextureDoc[], kCheckerboardTextureDoc[], kImagemapTextureDoc[],
    kSvbrdfTextureDoc[], kBtfTextureDoc[], kDirectionMixTextureDoc[];

// Factories of the built-in classes (defined in their own files).
std::shared_ptr<Texture> CreateScaleTexture(const TextureCreateContext &ctx);
std::shared_ptr<Texture> CreateMixTexture(const TextureCreateContext &ctx);
// A blended operand ("tex1", "tex2") of mix-like textures: a texture or value of the texture's
// own kind (float or spectrum), `def` when absent.
std::shared_ptr<const Texture> GetMixOperand(const TextureCreateContext &ctx, const char *name, float def);
std::shared_ptr<Texture> CreateDirectionMixTexture(const TextureCreateContext &ctx);
std::shared_ptr<Texture> CreateCheckerboardTexture(const TextureCreateContext &ctx);
std::shared_ptr<Texture> CreateImageTexture(const TextureCreateContext &ctx);

}  // namespace bendrt
