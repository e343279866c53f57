// Textures: functions of a surface point returning linear RGB. Float textures are the same
// objects, read through EvaluateFloat (the channel average, as pbrt-v4 does for images).
#pragma once
#include <array>
#include <map>
#include <memory>
#include <string>

#include "materials/editable_data.h"
#include "core/color.h"
#include "core/paramdict.h"
#include "core/spectra.h"
#include "core/transform.h"

namespace bendrt {

struct TextureEvalContext {
    Point3f p;  // render space
    Point2f uv;
    Normal3f n{};  // geometric normal (render space; zero where there is no surface, e.g. `bsdf`)
    // A pixel's footprint (pbrt-v4's ray differentials, from Camera::Approximate_dp_dxy): how p
    // and uv change per pixel step in x and y. Zero where unknown: image textures then read
    // their full resolution, bump mapping differences over 0.0005 in uv.
    Vector3f dpdx{}, dpdy{};
    float dudx = 0, dudy = 0, dvdx = 0, dvdy = 0;
};

class TextureMapping2D;

class Texture {
  public:
    virtual ~Texture() = default;
    virtual RGB Evaluate(const TextureEvalContext &ctx) const = 0;
    float EvaluateFloat(const TextureEvalContext &ctx) const { return Evaluate(ctx).Average(); }
    // The value at the path's wavelengths: the RGB lifted as `kind` says (pbrt-v4's
    // RGBAlbedoSpectrum / RGBUnboundedSpectrum / RGBIlluminantSpectrum), or a spectrum the
    // scene file gave.
    virtual SampledSpectrum EvaluateSpectrum(const TextureEvalContext &ctx, SpectrumKind kind,
                                             const SampledWavelengths &lambda) const {
        return LiftRGB(Evaluate(ctx), kind, lambda);
    }
    virtual std::string ToString() const = 0;
    // The texture's uv mapping, where it has one (image-like textures), else nullptr.
    virtual const TextureMapping2D *Mapping() const { return nullptr; }
    // Measured textures expose their data to the edit operators; others have none.
    virtual std::shared_ptr<const EditableData> EditData() const { return nullptr; }
    // The same texture (mapping, name) over edited data from its own EditData()'s WithEditedStack.
    virtual std::shared_ptr<const Texture> WithEditData(std::shared_ptr<const EditableData> data) const {
        return nullptr;
    }
};

// pbrt-v4's texture-coordinate mappings: uv (with scale/offset), spherical, cylindrical, planar.
class TextureMapping2D {
  public:
    static TextureMapping2D Create(const ParameterDictionary &params, const Transform &renderFromTexture,
                                   const FileLoc &loc);
    Point2f Map(const TextureEvalContext &ctx) const;
    // The mapped coordinates' changes over the context's pixel footprint: {ds/dx, ds/dy, dt/dx,
    // dt/dy} (analytic for uv and planar mappings, finite differences for the others).
    std::array<float, 4> MapDifferentials(const TextureEvalContext &ctx) const;
    // (uscale, vscale) of a uv mapping: d(s, t) = (su du, sv dv). nullopt for the 3D mappings.
    std::optional<Vector2f> UvScale() const {
        if (kind_ != Kind::UV) return std::nullopt;
        return Vector2f(su_, sv_);
    }

  private:
    enum class Kind { UV, Spherical, Cylindrical, Planar } kind_ = Kind::UV;
    float su_ = 1, sv_ = 1, du_ = 0, dv_ = 0;
    Transform textureFromRender_;
    Vector3f vs_{1, 0, 0}, vt_{0, 1, 0};
};

struct NamedTextures {
    std::map<std::string, std::shared_ptr<const Texture>> floats, spectra;
};

// Everything a texture's Create() may use.
struct TextureCreateContext {
    const ParameterDictionary &params;
    const FileLoc &loc;
    const Transform &renderFromTexture;
    const NamedTextures &textures;
    const std::string &searchDirectory;
    bool isFloat;
};

// Looks up a material/texture parameter that may be a value or a texture reference:
// "texture name" (must exist in the right namespace), "rgb"/"spectrum" or "float" values, or
// the default. Returns nullptr when absent and no default is given.
std::shared_ptr<const Texture> GetSpectrumTexture(const ParameterDictionary &params, const std::string &name,
                                                  std::optional<RGB> def, const NamedTextures &textures,
                                                  bool albedo);
std::shared_ptr<const Texture> GetFloatTexture(const ParameterDictionary &params, const std::string &name,
                                               std::optional<float> def, const NamedTextures &textures);

class ConstantTexture final : public Texture {
  public:
    explicit ConstantTexture(const RGB &value) : ConstantTexture(value, RGBColorSpace::SRGB()) {}
    // An RGB of colour space `cs` (the scene's ColorSpace): Evaluate gives it in linear sRGB, the
    // spectrum is lifted by cs's table.
    ConstantTexture(const RGB &value, const RGBColorSpace &cs)
        : value_(cs.Convert(value, RGBColorSpace::SRGB())), lifted_(value, cs) {}
    // A spectrum from the scene file (named, blackbody, pairs); `value` is its RGB.
    explicit ConstantTexture(const SpectralValue &value)
        : value_(value.rgb), lifted_(value.rgb, RGBColorSpace::SRGB()), spectrum_(value.spectrum) {}
    RGB Evaluate(const TextureEvalContext &) const override { return value_; }
    SampledSpectrum EvaluateSpectrum(const TextureEvalContext &ctx, SpectrumKind kind,
                                     const SampledWavelengths &lambda) const override {
        if (spectrum_ && !lambda.IsRGB()) return spectrum_->Sample(lambda);
        return lifted_.Sample(kind, lambda);
    }
    std::string ToString() const override;
    static std::shared_ptr<Texture> Create(const TextureCreateContext &ctx);

  private:
    RGB value_;  // linear sRGB
    LiftedRGB lifted_;
    std::shared_ptr<const Spectrum> spectrum_;
};

}  // namespace bendrt
