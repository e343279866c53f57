// Light sources, emitting spectra (core/spectra.h): "rgb L/I" as pbrt-v4's RGB illuminant (the
// colour times the colour space's illuminant, so rgb (1, 1, 1) is D65 of luminance 1), other
// spectra ("blackbody", named, pairs) normalised to luminance 1 as pbrt-v4 does, times "scale".
#pragma once
#include <memory>
#include <optional>
#include <string>

#include "core/color.h"
#include "core/spectra.h"
#include "core/transform.h"
#include "renderer/lights/light_bounds.h"
#include "renderer/shapes/interaction.h"

namespace bendrt {

enum class LightType { DeltaPosition, DeltaDirection, Area, Infinite };

struct LightSampleContext {
    Point3f p{};
    Normal3f n{};   // zero when not on a surface
    Normal3f ns{};  // the shading normal (the light BVH's importance uses it, as pbrt-v4)
    SampledWavelengths lambda = SampledWavelengths::RGB();  // what SampleLi's L is for
    // pbrt-v4's allowIncompletePDF: the caller also samples the BSDF and weighs both by MIS, so
    // a light may leave to BSDF sampling the directions it would sample no better: the uniform
    // infinite light samples nothing (density 0), the image light only where it is brighter
    // than its average (its compensated distribution). The path integrator sets it.
    bool allowIncompletePDF = false;
};

struct LightLiSample {
    SampledSpectrum L;
    Vector3f wi;   // unit, towards the light
    float pdf;     // solid angle (1 for delta lights)
    Point3f pLight;
    Normal3f nLight;  // zero for infinite/delta lights
};

class Light {
  public:
    explicit Light(LightType type) : type_(type) {}
    virtual ~Light() = default;
    LightType Type() const { return type_; }
    bool IsDelta() const { return type_ == LightType::DeltaPosition || type_ == LightType::DeltaDirection; }

    // Called once the scene bounds are known (distant and infinite lights need them).
    virtual void Preprocess(const Bounds3f &sceneBounds) {}
    virtual std::optional<LightLiSample> SampleLi(const LightSampleContext &ctx, const Point2f &u, float u0) const = 0;
    // Solid-angle density of SampleLi producing direction wi; for area lights `pOnLight`
    // and `nOnLight` are where the ray along wi hit the light.
    virtual float PDF_Li(const LightSampleContext &ctx, const Vector3f &wi, const Point3f &pOnLight,
                         const Normal3f &nOnLight) const = 0;
    // Emitted radiance of an area light at a surface point towards w. (No emission texture
    // reads uv yet; light samples carry none.)
    virtual SampledSpectrum L(const Point3f &p, const Normal3f &n, const Vector3f &w,
                              const SampledWavelengths &lambda) const {
        return SampledSpectrum(0.f);
    }
    // Radiance arriving along an escaped ray (infinite lights).
    virtual SampledSpectrum Le(const Ray &ray, const SampledWavelengths &lambda) const { return SampledSpectrum(0.f); }
    // Total emitted power (scalar), for choosing lights in proportion to it.
    virtual float Power() const = 0;
    // Where the light is and which way it emits, for the light BVH; nullopt for lights at
    // infinity (distant, infinite), which the BVH sampler chooses apart.
    virtual std::optional<LightBounds> Bounds() const { return std::nullopt; }
    virtual std::string ToString() const = 0;

  private:
    LightType type_;
};

}  // namespace bendrt
