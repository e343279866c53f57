// Texture "imagemap": an image file, bilinearly filtered.
#include <cmath>

#include "materials/textures/image.h"
#include "materials/textures/texture_registry.h"

namespace bendrt {

const char kImagemapTextureDoc[] = R"doc(### texture `imagemap`
An image file (EXR and PNG read directly, HDR, TIFF, JPEG, ... through OpenImageIO), bilinearly filtered.
As in pbrt-v4, t = 0 is the image's bottom row.

| parameter | type | default | meaning |
|---|---|---|---|
| `filename` | string | (required) | image path, relative to the scene file |
| `encoding` | string | `sRGB` | `sRGB`, `linear` or `gamma G` for 8/16-bit files; float files are linear |
| `wrap` | string | `repeat` | `repeat`, `clamp` or `black` |
| `filter` | string | `bilinear` | `point` or `bilinear` (`trilinear`/`ewa` are filtered bilinearly) |
| `scale` | float | 1 | multiplies the value |
| `invert` | bool | false | 1 − value |

Mapping parameters (all 2D textures): `mapping` = `uv` (with `uscale`, `vscale`, `udelta`,
`vdelta`), `spherical`, `cylindrical` or `planar` (with `v1`, `v2`, `udelta`, `vdelta`).

    Texture "wood" "spectrum" "imagemap" "string filename" "wood.png"
)doc";

namespace {
class ImageTexture final : public Texture {
  public:
    ImageTexture(TextureMapping2D mapping, std::shared_ptr<const Image> image, WrapMode wrap, bool point,
                 float scale, bool invert, std::string filename)
        : mapping_(mapping), image_(std::move(image)), wrap_(wrap), point_(point), scale_(scale),
          invert_(invert), filename_(std::move(filename)) {}

    RGB Evaluate(const TextureEvalContext &ctx) const override {
        Point2f st = mapping_.Map(ctx);
        st.y = 1 - st.y;
        float x = st.x * image_->Width(), y = st.y * image_->Height();
        RGB v = point_ ? image_->Texel(int(std::floor(x)), int(std::floor(y)), wrap_) : image_->Bilerp(x, y, wrap_);
        v *= scale_;
        return invert_ ? ClampZero(RGB(1.f) - v) : v;
    }
    std::string ToString() const override { return "imagemap \"" + filename_ + "\""; }

  private:
    TextureMapping2D mapping_;
    std::shared_ptr<const Image> image_;
    WrapMode wrap_;
    bool point_;
    float scale_;
    bool invert_;
    std::string filename_;
};
}  // namespace

std::shared_ptr<Texture> CreateImageTexture(const TextureCreateContext &ctx) {
    const auto &p = ctx.params;
    std::string filename = p.GetOneString("filename", "");
    if (filename.empty()) throw UserError(ctx.loc, "\"filename\" must be specified for imagemap texture");
    std::string path = ResolveFilePath(ctx.searchDirectory, filename);
    std::string enc = p.GetOneString("encoding", "sRGB");
    ColorEncoding encoding = ColorEncoding::SRGB;
    float gamma = 2.2f;
    if (enc == "linear") encoding = ColorEncoding::Linear;
    else if (enc.rfind("gamma ", 0) == 0) {
        encoding = ColorEncoding::Gamma;
        gamma = std::stof(enc.substr(6));
    } else if (enc != "sRGB") {
        throw UserError(p.Find("encoding")->loc, "\"" + enc + "\": unknown color encoding");
    }
    std::string wrapName = p.GetOneString("wrap", "repeat");
    WrapMode wrap = wrapName == "repeat" ? WrapMode::Repeat : wrapName == "clamp" ? WrapMode::Clamp : WrapMode::Black;
    if (wrapName != "repeat" && wrapName != "clamp" && wrapName != "black")
        throw UserError(p.Find("wrap")->loc, "\"" + wrapName + "\": wrap mode unknown");
    std::string filter = p.GetOneString("filter", "bilinear");
    if (filter != "point" && filter != "bilinear" && filter != "trilinear" && filter != "ewa" && filter != "EWA")
        throw UserError(p.Find("filter")->loc, "\"" + filter + "\": unknown filter");
    if (filter == "trilinear" || filter == "ewa" || filter == "EWA")
        Warning(&p.Find("filter")->loc, "\"filter\" \"" + filter + "\": no MIP map; bilinear lookups are used");
    p.Ignore("maxanisotropy", "no EWA filtering; bilinear lookups are used");
    float scale = p.GetOneFloat("scale", 1);
    bool invert = p.GetOneBool("invert", false);
    auto mapping = TextureMapping2D::Create(p, ctx.renderFromTexture, ctx.loc);
    std::shared_ptr<const Image> img;
    try {
        img = ReadImageCached(path, encoding, gamma);
    } catch (const UserError &e) {
        throw e.At(ctx.loc);
    }
    return std::make_shared<ImageTexture>(mapping, img, wrap, filter == "point", scale, invert, filename);
}

}  // namespace bendrt
