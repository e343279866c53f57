// What the measured textures (btf, svbrdf) share: a uv mapping over editable data read from one
// file, looked up like imagemap (t = 0 is the image's bottom row), with edits replacing the data
// through EditData / WithEditData (Mitsuba's traverse). Derived supplies kType (its registry
// name), kArticle ("a" / "an", for messages) and Evaluate.
#pragma once
#include <memory>
#include <string>

#include "core/error.h"
#include "core/file_path.h"
#include "materials/editable_data.h"
#include "materials/textures/texture.h"

namespace bendrt {

template <typename Data, typename Derived> class MeasuredTexture : public Texture {
  public:
    MeasuredTexture(TextureMapping2D mapping, std::shared_ptr<const Data> data, std::string filename)
        : mapping_(mapping), data_(std::move(data)), filename_(std::move(filename)) {}

    // Texture position: as imagemap, t = 0 is the image's bottom row (file row H - 1).
    Point2f St(const TextureEvalContext &ctx) const {
        Point2f st = mapping_.Map(ctx);
        return {st.x, 1 - st.y};
    }
    const Data &Measured() const { return *data_; }
    // The same texture (mapping, name) over other data: how edits replace a texture's data.
    std::shared_ptr<Derived> WithData(std::shared_ptr<const Data> data) const {
        return std::make_shared<Derived>(mapping_, std::move(data), filename_ + " (edited)");
    }

    const TextureMapping2D *Mapping() const override { return &mapping_; }
    std::shared_ptr<const EditableData> EditData() const override { return data_; }
    std::shared_ptr<const Texture> WithEditData(std::shared_ptr<const EditableData> data) const override {
        return WithData(std::dynamic_pointer_cast<const Data>(std::move(data)));
    }
    std::string ToString() const override { return std::string(Derived::kType) + " \"" + filename_ + "\""; }

  private:
    TextureMapping2D mapping_;
    std::shared_ptr<const Data> data_;
    std::string filename_;
};

// The parameters every measured texture reads: "filename" (required, relative to the scene) and
// the mapping. `load(path)` reads the data; its UserError is reported at the directive.
template <typename T, typename Load>
std::shared_ptr<Texture> CreateMeasuredTexture(const TextureCreateContext &ctx, Load &&load) {
    if (ctx.isFloat) throw UserError(ctx.loc, std::string(T::kType) + ": the texture must be declared \"spectrum\"");
    std::string filename = ctx.params.GetOneString("filename", "");
    if (filename.empty()) throw UserError(ctx.loc, "\"filename\" must be specified for " + std::string(T::kType) + " texture");
    auto mapping = TextureMapping2D::Create(ctx.params, ctx.renderFromTexture, ctx.loc);
    const std::string path = ResolveFilePath(ctx.searchDirectory, filename);
    try {
        return std::make_shared<T>(mapping, load(path), filename);
    } catch (const UserError &e) {
        throw e.At(ctx.loc);
    } catch (const std::invalid_argument &e) {
        throw UserError(ctx.loc, path + ": " + e.what());
    }
}

}  // namespace bendrt
