// Infinite lights: uniform radiance, and an environment image importance-sampled by a
// 2D piecewise-constant distribution. Image layout: a 2:1 (or any non-square) image is an
// equirectangular map (u = phi / 2pi, v = theta / pi, +z up in light space, row 0 at +z);
// a square image is pbrt-v4's equal-area octahedral map.
#pragma once
#include <memory>

#include "materials/textures/image.h"
#include "renderer/core/distribution.h"
#include "renderer/lights/light.h"

namespace bendrt {

class UniformInfiniteLight final : public Light {
  public:
    explicit UniformInfiniteLight(const RGB &L) : Light(LightType::Infinite), L_(L) {}
    void Preprocess(const Bounds3f &b) override { b.BoundingSphere(&center_, &radius_); }
    std::optional<LightLiSample> SampleLi(const LightSampleContext &ctx, const Point2f &u, float u0) const override;
    float PDF_Li(const LightSampleContext &, const Vector3f &, const Point3f &, const Normal3f &) const override;
    RGB Le(const Ray &) const override { return L_; }
    float Power() const override { return 4 * Pi * Pi * Sqr(radius_) * L_.Average(); }
    std::string ToString() const override;

  private:
    RGB L_;
    Point3f center_;
    float radius_ = 0;
};

class ImageInfiniteLight final : public Light {
  public:
    ImageInfiniteLight(const Transform &renderFromLight, std::shared_ptr<const Image> image, float scale,
                       std::string filename);
    void Preprocess(const Bounds3f &b) override { b.BoundingSphere(&center_, &radius_); }
    std::optional<LightLiSample> SampleLi(const LightSampleContext &ctx, const Point2f &u, float u0) const override;
    float PDF_Li(const LightSampleContext &, const Vector3f &wi, const Point3f &, const Normal3f &) const override;
    RGB Le(const Ray &ray) const override;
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
    PiecewiseConstant2D distribution_;
    std::string filename_;
    Point3f center_;
    float radius_ = 0;
};

Vector3f EqualAreaSquareToSphere(const Point2f &p);
Point2f EqualAreaSphereToSquare(const Vector3f &d);

}  // namespace bendrt
