// Delta lights: point, spot (pbrt-v4's smoothstep falloff) and distant.
#pragma once
#include "renderer/lights/light.h"

namespace bendrt {

class PointLight final : public Light {
  public:
    PointLight(const Point3f &p, const SpectralValue &I) : Light(LightType::DeltaPosition), p_(p), I_(I) {}
    std::optional<LightLiSample> SampleLi(const LightSampleContext &ctx, const Point2f &, float) const override;
    float PDF_Li(const LightSampleContext &, const Vector3f &, const Point3f &, const Normal3f &) const override { return 0; }
    float Power() const override { return 4 * Pi * I_.rgb.Average(); }
    std::optional<LightBounds> Bounds() const override;
    std::string ToString() const override;

  private:
    Point3f p_;
    SpectralValue I_;
};

class SpotLight final : public Light {
  public:
    SpotLight(const Point3f &p, const Vector3f &dir, const SpectralValue &I, float coneAngleDeg, float coneDeltaDeg);
    std::optional<LightLiSample> SampleLi(const LightSampleContext &ctx, const Point2f &, float) const override;
    float PDF_Li(const LightSampleContext &, const Vector3f &, const Point3f &, const Normal3f &) const override { return 0; }
    float Power() const override;
    std::optional<LightBounds> Bounds() const override;
    std::string ToString() const override;
    float Falloff(float cosTheta) const;

  private:
    Point3f p_;
    Vector3f dir_;
    SpectralValue I_;
    float cosFalloffStart_, cosFalloffEnd_;
};

class DistantLight final : public Light {
  public:
    DistantLight(const Vector3f &wLight, const SpectralValue &L) : Light(LightType::DeltaDirection), w_(Normalize(wLight)), L_(L) {}
    void Preprocess(const Bounds3f &b) override { b.BoundingSphere(&center_, &radius_); }
    std::optional<LightLiSample> SampleLi(const LightSampleContext &ctx, const Point2f &, float) const override;
    float PDF_Li(const LightSampleContext &, const Vector3f &, const Point3f &, const Normal3f &) const override { return 0; }
    float Power() const override { return Pi * Sqr(radius_) * L_.rgb.Average(); }
    std::string ToString() const override;

  private:
    Vector3f w_;  // towards the light
    SpectralValue L_;
    Point3f center_;
    float radius_ = 0;
};

}  // namespace bendrt
