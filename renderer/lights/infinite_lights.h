// Infinite lights: uniform radiance, and an environment image importance-sampled by a
// 2D piecewise-constant distribution. Image layout: a 2:1 (or any non-square) image is an
// equirectangular map (u = phi / 2pi, v = theta / pi, +z up in light space, row 0 at +z);
// a square image is pbrt-v4's equal-area octahedral map.
//
// A portal (pbrt-v4's "point3 portal": four corners of a rectangle, say a window) restricts the
// light to the directions that pass through the portal's plane from its front side, as pbrt-v4's
// PortalImageInfiniteLight: with x = p3 - p0, y = p1 - p0 and n = x × y, a ray direction d sees
// radiance only when d·n > 0. bendrt keeps its own sampling (uniform hemisphere about n, or the
// image distribution with the back side's samples discarded), so images match pbrt-v4's in
// expectation; pbrt-v4 samples the portal's solid angle and converges faster for small windows.
#pragma once
#include <memory>
#include <optional>
#include <span>

#include "materials/textures/image.h"
#include "core/distribution.h"
#include "renderer/lights/light.h"

namespace bendrt {

// The portal's front-side normal (render space) from its four corners; throws
// std::invalid_argument unless they form a rectangle (pbrt-v4 requires perpendicular edges).
Vector3f PortalNormal(std::span<const Point3f> corners);

class UniformInfiniteLight final : public Light {
  public:
    explicit UniformInfiniteLight(const SpectralValue &L, std::optional<Vector3f> portalNormal = std::nullopt)
        : Light(LightType::Infinite), L_(L), portal_(portalNormal) {}
    void Preprocess(const Bounds3f &b) override { b.BoundingSphere(&center_, &radius_); }
    std::optional<LightLiSample> SampleLi(const LightSampleContext &ctx, const Point2f &u, float u0) const override;
    float PDF_Li(const LightSampleContext &, const Vector3f &, const Point3f &, const Normal3f &) const override;
    SampledSpectrum Le(const Ray &ray, const SampledWavelengths &lambda) const override {
        return portal_ && Dot(ray.d, *portal_) <= 0 ? SampledSpectrum(0.f) : L_.At(lambda);
    }
    float Power() const override { return (portal_ ? 0.5f : 1.f) * 4 * Pi * Pi * Sqr(radius_) * L_.rgb.Average(); }
    std::string ToString() const override;

  private:
    SpectralValue L_;
    std::optional<Vector3f> portal_;
    Point3f center_;
    float radius_ = 0;
};

class ImageInfiniteLight final : public Light {
  public:
    ImageInfiniteLight(const Transform &renderFromLight, std::shared_ptr<const Image> image, float scale,
                       std::string filename, std::optional<Vector3f> portalNormal = std::nullopt);
    void Preprocess(const Bounds3f &b) override { b.BoundingSphere(&center_, &radius_); }
    std::optional<LightLiSample> SampleLi(const LightSampleContext &ctx, const Point2f &u, float u0) const override;
    float PDF_Li(const LightSampleContext &, const Vector3f &wi, const Point3f &, const Normal3f &) const override;
    SampledSpectrum Le(const Ray &ray, const SampledWavelengths &lambda) const override;
    float Power() const override;
    std::string ToString() const override { return "infinite \"" + filename_ + "\""; }

    // Mapping between light-space directions and image coordinates in [0,1)^2.
    Point2f DirectionToUV(const Vector3f &wLight) const;
    Vector3f UVToDirection(const Point2f &uv) const;
    // Jacobian |d omega / d(u,v)| at uv.
    float UVToSolidAngle(const Point2f &uv) const;

  private:
    RGB Lookup(const Point2f &uv) const;
    Transform renderFromLight_, lightFromRender_;
    std::shared_ptr<const Image> image_;
    float scale_;
    bool equalArea_;
    PiecewiseConstant2D distribution_, compensatedDistribution_;
    std::string filename_;
    std::optional<Vector3f> portal_;  // render space
    Point3f center_;
    float radius_ = 0;
};

Vector3f EqualAreaSquareToSphere(const Point2f &p);
Point2f EqualAreaSphereToSquare(const Vector3f &d);

}  // namespace bendrt
