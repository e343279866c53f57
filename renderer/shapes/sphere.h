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

  protected:
    Point3f AreaSamplePoint(const Point2f &u) const override;
    std::pair<const char *, std::vector<std::pair<const char *, float>>> Description() const override;
    void SurfaceAt(Point3f pObj, SurfaceInteraction *si) const override;

  private:
    float radius_, zMin_, zMax_, thetaZMin_, thetaZMax_, phiMax_;
};

}  // namespace bendrt
