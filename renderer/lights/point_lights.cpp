#include "renderer/lights/point_lights.h"

#include <sstream>

namespace bendrt {

static std::string Str(const SpectralValue &v) {
    const RGB &c = v.rgb;
    std::ostringstream s;
    s << "[" << c.r << " " << c.g << " " << c.b << "]";
    return s.str();
}

std::optional<LightLiSample> PointLight::SampleLi(const LightSampleContext &ctx, const Point2f &, float) const {
    Vector3f d = p_ - ctx.p;
    float d2 = LengthSquared(d);
    if (d2 == 0) return std::nullopt;
    return LightLiSample{I_.At(ctx.lambda) / d2, d / std::sqrt(d2), 1, p_, Normal3f()};
}
std::optional<LightBounds> PointLight::Bounds() const {
    LightBounds b;
    b.bounds.Extend(p_);
    b.phi = 4 * Pi * I_.rgb.MaxComponent();
    b.cosTheta_o = -1;  // every direction
    b.cosTheta_e = 0;
    return b;
}
std::string PointLight::ToString() const { return "point I=" + Str(I_); }

SpotLight::SpotLight(const Point3f &p, const Vector3f &dir, const SpectralValue &I, float coneAngleDeg, float coneDeltaDeg)
    : Light(LightType::DeltaPosition), p_(p), dir_(Normalize(dir)), I_(I),
      cosFalloffStart_(std::cos(Radians(coneAngleDeg - coneDeltaDeg))), cosFalloffEnd_(std::cos(Radians(coneAngleDeg))) {}

float SpotLight::Falloff(float cosTheta) const {
    if (cosFalloffStart_ == cosFalloffEnd_) return cosTheta >= cosFalloffEnd_ ? 1.f : 0.f;
    float t = std::clamp((cosTheta - cosFalloffEnd_) / (cosFalloffStart_ - cosFalloffEnd_), 0.f, 1.f);
    return t * t * (3 - 2 * t);  // smoothstep
}

std::optional<LightLiSample> SpotLight::SampleLi(const LightSampleContext &ctx, const Point2f &, float) const {
    Vector3f d = p_ - ctx.p;
    float d2 = LengthSquared(d);
    if (d2 == 0) return std::nullopt;
    Vector3f wi = d / std::sqrt(d2);
    float f = Falloff(Dot(-wi, dir_));
    if (f == 0) return std::nullopt;
    return LightLiSample{I_.At(ctx.lambda) * (f / d2), wi, 1, p_, Normal3f()};
}

std::optional<LightBounds> SpotLight::Bounds() const {
    LightBounds b;
    b.bounds.Extend(p_);
    b.w = dir_;
    // pbrt-v4 bounds the spot by an isotropic point's power, its full-strength cone and the
    // fall-off band beyond it.
    b.phi = 4 * Pi * I_.rgb.MaxComponent();
    b.cosTheta_o = cosFalloffStart_;
    b.cosTheta_e = std::cos(SafeACos(cosFalloffEnd_) - SafeACos(cosFalloffStart_));
    return b;
}

float SpotLight::Power() const {
    return I_.rgb.Average() * 2 * Pi * ((1 - cosFalloffStart_) + (cosFalloffStart_ - cosFalloffEnd_) / 2);
}
std::string SpotLight::ToString() const { return "spot I=" + Str(I_); }

std::optional<LightLiSample> DistantLight::SampleLi(const LightSampleContext &ctx, const Point2f &, float) const {
    Point3f pOutside = ctx.p + w_ * (2 * std::max(radius_, 1.f) + Length(ctx.p - center_));
    return LightLiSample{L_.At(ctx.lambda), w_, 1, pOutside, Normal3f()};
}
std::string DistantLight::ToString() const { return "distant L=" + Str(L_); }

}  // namespace bendrt
