// pbrt-v4's disk: at z = height, between innerradius and radius, up to phimax; exact.
#pragma once
#include "renderer/shapes/quadric.h"

namespace bendrt {

class Disk final : public Quadric {
  public:
    Disk(const Transform &renderFromObject, bool reverseOrientation, float height, float radius, float innerRadius,
         float phiMaxDeg);
    bool IntersectObject(const double o[3], const double d[3], double tMin, double tMax, double *tHit) const override;
    float Area() const override;

  protected:
    Point3f AreaSamplePoint(const Point2f &u) const override;
    std::optional<Normal3f> ObjectNormal() const override { return Normal3f(0, 0, 1); }
    std::pair<const char *, std::vector<std::pair<const char *, float>>> Description() const override;
    void SurfaceAt(Point3f pObj, SurfaceInteraction *si) const override;

  private:
    float height_, radius_, innerRadius_, phiMax_;
};

}  // namespace bendrt
