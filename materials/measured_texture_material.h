// What the btf and svbrdf materials share: every parameter comes from one measured texture, which
// the material names by "texture <kType>" and exposes (Material::MeasuredTexture) to the G-buffer
// and the comparisons. Derived supplies GetBxDF.
#pragma once
#include <memory>
#include <string>

#include "core/error.h"
#include "materials/material.h"
#include "materials/textures/measured_texture.h"

namespace bendrt {

// The texture a measured material names by `"texture <param>"`, which must be a T: errors name
// the parameter and, for a texture of another kind, what it is.
template <typename T> std::shared_ptr<const T> GetMeasuredTexture(const MaterialCreateContext &ctx, const char *param) {
    const std::string type = T::kType, article = std::string(T::kArticle) + " ";
    std::string name = ctx.params.GetTexture(param);
    if (name.empty()) throw UserError(ctx.loc, type + ": \"texture " + param + "\" must name " + article + type + " texture");
    auto it = ctx.textures.spectra.find(name);
    if (it == ctx.textures.spectra.end())
        throw UserError(ctx.params.Find(param)->loc, "\"" + name + "\": couldn't find spectrum texture named \"" + name +
                                                         "\" for parameter \"" + param + "\"");
    auto tex = std::dynamic_pointer_cast<const T>(it->second);
    if (!tex)
        throw UserError(ctx.params.Find(param)->loc, "\"" + std::string(param) + "\": texture \"" + name + "\" is not " +
                                                         article + type + " texture (" + it->second->ToString() + ")");
    return tex;
}

template <typename T> class MeasuredTextureMaterial : public Material {
  public:
    explicit MeasuredTextureMaterial(const MaterialCreateContext &ctx)
        : tex_(GetMeasuredTexture<T>(ctx, T::kType)) {}
    std::string ToString() const override { return std::string(T::kType) + " " + tex_->ToString(); }
    const Texture *MeasuredTexture() const override { return tex_.get(); }

  protected:
    std::shared_ptr<const T> tex_;
};

}  // namespace bendrt
