// AreaLightSource "diffuse": uniform emission L from one side of a shape (along its
// oriented normal), or both with twosided. Samples the shape uniformly by area.
#pragma once
#include "renderer/lights/light.h"
#include "renderer/shapes/shape.h"

namespace bendrt {

class DiffuseAreaLight final : public Light {
  public:
    DiffuseAreaLight(const Shape *shape, const SpectralValue &L, bool twoSided)
        : Light(LightType::Area), shape_(shape), L_(L), twoSided_(twoSided) {}
    std::optional<LightLiSample> SampleLi(const LightSampleContext &ctx, const Point2f &u, float u0) const override;
    float PDF_Li(const LightSampleContext &ctx, const Vector3f &wi, const Point3f &pOnLight,
                 const Normal3f &nOnLight) const override;
    SampledSpectrum L(const Point3f &p, const Normal3f &n, const Vector3f &w,
                      const SampledWavelengths &lambda) const override {
        if (!twoSided_ && Dot(n, w) < 0) return SampledSpectrum(0.f);
        return L_.At(lambda);
    }
    float Power() const override { return Pi * (twoSided_ ? 2 : 1) * shape_->Area() * L_.rgb.Average(); }
    std::optional<LightBounds> Bounds() const override;
    std::string ToString() const override;

  private:
    const Shape *shape_;
    SpectralValue L_;
    bool twoSided_;
};

}  // namespace bendrt
