// Texture "btf": a factorised BTF (UBO2014 DFMF/FMF file) looked up through the uv mapping.
// As a colour texture it evaluates to the value for light and view along the normal; the btf
// material evaluates it for actual directions.
#pragma once
#include <memory>

#include "materials/btf/dfmf_btf.h"
#include "materials/textures/texture.h"

namespace bendrt {

class BtfTexture final : public Texture {
  public:
    BtfTexture(TextureMapping2D mapping, std::shared_ptr<const DfmfBtf> btf, std::string filename)
        : mapping_(mapping), btf_(std::move(btf)), filename_(std::move(filename)) {}
    RGB Evaluate(const TextureEvalContext &ctx) const override {
        return btf_->Eval(St(ctx), Vector3f(0, 0, 1), Vector3f(0, 0, 1));
    }
    // Texture position: as imagemap, t = 0 is the image's bottom row (file row H - 1).
    Point2f St(const TextureEvalContext &ctx) const {
        Point2f st = mapping_.Map(ctx);
        return {st.x, 1 - st.y};
    }
    const DfmfBtf &Btf() const { return *btf_; }
    std::shared_ptr<BtfTexture> WithBtf(std::shared_ptr<const DfmfBtf> btf) const {
        return std::make_shared<BtfTexture>(mapping_, std::move(btf), filename_ + " (edited)");
    }
    const TextureMapping2D *Mapping() const override { return &mapping_; }
    std::shared_ptr<const EditableData> EditData() const override { return btf_; }
    std::shared_ptr<const Texture> WithEditData(std::shared_ptr<const EditableData> data) const override {
        return WithBtf(std::dynamic_pointer_cast<const DfmfBtf>(std::move(data)));
    }
    std::string ToString() const override { return "btf \"" + filename_ + "\""; }

  private:
    TextureMapping2D mapping_;
    std::shared_ptr<const DfmfBtf> btf_;
    std::string filename_;
};

std::shared_ptr<Texture> CreateBtfTexture(const TextureCreateContext &ctx);

}  // namespace bendrt
