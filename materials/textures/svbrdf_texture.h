// Texture "svbrdf": Ashikhmin-Shirley parameter maps (SvbrdfMaps) from one EXR, looked up
// bilinearly with wrap through the uv mapping. As a colour texture it evaluates to Rd; the
// svbrdf material reads all parameters. As for imagemap, t = 0 is the image's bottom row.
#pragma once
#include <memory>

#include "materials/svbrdf_maps.h"
#include "materials/textures/texture.h"

namespace bendrt {

class SvbrdfTexture final : public Texture {
  public:
    SvbrdfTexture(TextureMapping2D mapping, std::shared_ptr<const SvbrdfMaps> maps, std::string filename)
        : mapping_(mapping), maps_(std::move(maps)), filename_(std::move(filename)) {}
    RGB Evaluate(const TextureEvalContext &ctx) const override { return Parameters(ctx).Rd; }
    AsParameters Parameters(const TextureEvalContext &ctx) const {
        Point2f st = mapping_.Map(ctx);
        return maps_->Lookup(Point2f(st.x, 1 - st.y));
    }
    const SvbrdfMaps &Maps() const { return *maps_; }
    std::shared_ptr<const SvbrdfMaps> SharedMaps() const { return maps_; }
    // The same texture (mapping, name) over other maps: how edits replace a texture's data.
    std::shared_ptr<SvbrdfTexture> WithMaps(std::shared_ptr<const SvbrdfMaps> maps) const {
        return std::make_shared<SvbrdfTexture>(mapping_, std::move(maps), filename_ + " (edited)");
    }
    const TextureMapping2D *Mapping() const override { return &mapping_; }
    std::shared_ptr<const EditableData> EditData() const override { return maps_; }
    std::shared_ptr<const Texture> WithEditData(std::shared_ptr<const EditableData> data) const override {
        return WithMaps(std::dynamic_pointer_cast<const SvbrdfMaps>(std::move(data)));
    }
    std::string ToString() const override { return "svbrdf \"" + filename_ + "\""; }

  private:
    TextureMapping2D mapping_;
    std::shared_ptr<const SvbrdfMaps> maps_;
    std::string filename_;
};

std::shared_ptr<Texture> CreateSvbrdfTexture(const TextureCreateContext &ctx);

}  // namespace bendrt
