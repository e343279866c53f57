// pbrt-v4's sphere (radius, zmin, zmax, phimax), intersected exactly (double precision) as
// Embree user geometry, not a tessellation.
#pragma once
#include "renderer/shapes/quadric.h"

namespace bendrt {

class Sphere final : public Quadric {
  public:
    Sphere(const Transform &renderFromObject, bool reverseOrientation, float radius, float zMin, float zMax,
           float phiMaxDeg);
    bool IntersectObject(const double o[3], const double d[3], double tMin, double tMax, double *tHit) const override;
    float Area() const override;
    ShapeSample SampleArea(float u0, const Point2f &u) const override;
    std::string ToString() const override;

  protected:
    Bounds3f ObjectBounds() const override;
    void SurfaceAt(Point3f pObj, SurfaceInteraction *si) const override;

  private:
    float radius_, zMin_, zMax_, thetaZMin_, thetaZMax_, phiMax_;
};

// pbrt-v4's disk: at z = height, between innerradius and radius, up to phimax; exact.
class Disk final : public Quadric {
  public:
    Disk(const Transform &renderFromObject, bool reverseOrientation, float height, float radius, float innerRadius,
         float phiMaxDeg);
    bool IntersectObject(const double o[3], const double d[3], double tMin, double tMax, double *tHit) const override;
    float Area() const override;
    ShapeSample SampleArea(float u0, const Point2f &u) const override;
    std::string ToString() const override;

  protected:
    Bounds3f ObjectBounds() const override;
    void SurfaceAt(Point3f pObj, SurfaceInteraction *si) const override;

  private:
    float height_, radius_, innerRadius_, phiMax_;
};

}  // namespace bendrt
