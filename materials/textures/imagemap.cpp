// Texture "imagemap": an image file, MIP-mapped and filtered at the pixel footprint (pbrt-v4).
#include <cmath>

#include "materials/textures/image.h"
#include "materials/textures/mipmap.h"
#include "materials/textures/texture_registry.h"

namespace bendrt {

const char kImagemapTextureDoc[] = R"doc(### texture `imagemap`
An image file (EXR and PNG read directly, HDR, TIFF, JPEG, ... through OpenImageIO). As in
pbrt-v4, t = 0 is the image's bottom row, and each lookup reads a MIP level chosen from the
pixel's footprint on the surface (pbrt-v4's approximation from the camera, scaled by
max(1/8, 1/√spp)): distant or grazing textures are prefiltered, not aliased.

| parameter | type | default | meaning |
|---|---|---|---|
| `filename` | string | (required) | image path, relative to the scene file |
| `encoding` | string | `sRGB` | `sRGB`, `linear` or `gamma G` for 8/16-bit files; float files are linear |
| `wrap` | string | `repeat` | `repeat`, `clamp` or `black` |
| `filter` | string | `bilinear` | `point` or `bilinear` at the level the footprint selects; `trilinear` between the two nearest levels; `ewa` is read trilinearly (no anisotropic filter) |
| `scale` | float | 1 | multiplies the value |
| `invert` | bool | false | 1 − value |

Mapping parameters (all 2D textures): `mapping` = `uv` (with `uscale`, `vscale`, `udelta`,
`vdelta`), `spherical`, `cylindrical` or `planar` (with `v1`, `v2`, `udelta`, `vdelta`).

    Texture "wood" "spectrum" "imagemap" "string filename" "wood.png"
)doc";

namespace {
class ImageTexture final : public Texture {
  public:
    ImageTexture(TextureMapping2D mapping, std::shared_ptr<const MIPMap> mipmap, WrapMode wrap, MIPFilter filter,
                 float scale, bool invert, std::string filename)
        : mapping_(mapping), mipmap_(std::move(mipmap)), wrap_(wrap), filter_(filter), scale_(scale),
          invert_(invert), filename_(std::move(filename)) {}

    RGB Evaluate(const TextureEvalContext &ctx) const override {
        Point2f st = mapping_.Map(ctx);
        st.y = 1 - st.y;
        RGB v = mipmap_->Filter(st, mapping_.MapDifferentials(ctx), filter_, wrap_);
        v *= scale_;
        return invert_ ? ClampZero(RGB(1.f) - v) : v;
    }
    std::string ToString() const override { return "imagemap \"" + filename_ + "\""; }

  private:
    TextureMapping2D mapping_;
    std::shared_ptr<const MIPMap> mipmap_;
    WrapMode wrap_;
    MIPFilter filter_;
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
    if (filter == "ewa" || filter == "EWA")
        Warning(&p.Find("filter")->loc, "\"filter\" \"" + filter + "\": no anisotropic filtering; trilinear lookups are used");
    p.Ignore("maxanisotropy", "no EWA filtering; trilinear lookups are used");
    float scale = p.GetOneFloat("scale", 1);
    bool invert = p.GetOneBool("invert", false);
    auto mapping = TextureMapping2D::Create(p, ctx.renderFromTexture, ctx.loc);
    std::shared_ptr<const Image> img;
    try {
        img = ReadImageCached(path, encoding, gamma);
    } catch (const UserError &e) {
        throw e.At(ctx.loc);
    }
    const MIPFilter mipFilter = filter == "point"      ? MIPFilter::Point
                                : filter == "bilinear" ? MIPFilter::Bilinear
                                                       : MIPFilter::Trilinear;
    return std::make_shared<ImageTexture>(mapping, MIPMapOf(img), wrap, mipFilter, scale, invert, filename);
}

}  // namespace bendrt
