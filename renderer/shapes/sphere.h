// pbrt-v4's sphere (radius, zmin, zmax, phimax) as exact Embree user geometry: the ray is
// intersected with the quadric in object space in double precision, not a tessellation.
#pragma once
#include "renderer/shapes/shape.h"

namespace bendrt {

class Sphere final : public Shape {
  public:
    Sphere(const Transform &renderFromObject, bool reverseOrientation, float radius, float zMin, float zMax,
           float phiMaxDeg);

    unsigned AddToEmbree(RTCDevice device, RTCScene scene) const override;
    SurfaceInteraction Interaction(const Ray &ray, float t, unsigned primID, float u, float v) const override;
    float Area() const override;
    ShapeSample SampleArea(float u0, const Point2f &u) const override;
    Bounds3f Bounds() const override;
    std::string ToString() const override;

    // Nearest hit with t in (tMin, tMax) of an object-space ray; used by the Embree callbacks.
    bool IntersectObject(const double o[3], const double d[3], double tMin, double tMax, double *tHit) const;

  private:
    void FillFromObjectPoint(Point3f pObj, SurfaceInteraction *si) const;
    Transform renderFromObject_, objectFromRender_;
    bool flipNormal_;
    float radius_, zMin_, zMax_, thetaZMin_, thetaZMax_, phiMax_;
};

}  // namespace bendrt
