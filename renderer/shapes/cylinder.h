// pbrt-v4's cylinder: radius, zmin..zmax along the object's z axis, up to phimax; exact (double
// precision) as Embree user geometry. Open at both ends, normals pointing away from the axis.
#pragma once
#include "renderer/shapes/quadric.h"

namespace bendrt {

class Cylinder final : public Quadric {
  public:
    Cylinder(const Transform &renderFromObject, bool reverseOrientation, float radius, float zMin, float zMax,
             float phiMaxDeg);
    bool IntersectObject(const double o[3], const double d[3], double tMin, double tMax, double *tHit) const override;
    float Area() const override;

  protected:
    Point3f AreaSamplePoint(const Point2f &u) const override;
    std::pair<const char *, std::vector<std::pair<const char *, float>>> Description() const override;
    void SurfaceAt(Point3f pObj, SurfaceInteraction *si) const override;

  private:
    float radius_, zMin_, zMax_, phiMax_;
};

}  // namespace bendrt
