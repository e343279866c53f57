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
    std::optional<ShapeSample> SampleSeenFrom(const Point3f &ref, float u0, const Point2f &u) const override;
    float PdfSeenFrom(const Point3f &ref, const Vector3f &wi, const Point3f &pHit, const Normal3f &nHit) const override;

  protected:
    Point3f AreaSamplePoint(const Point2f &u) const override;
    std::pair<const char *, std::vector<std::pair<const char *, float>>> Description() const override;
    void SurfaceAt(Point3f pObj, SurfaceInteraction *si) const override;

  private:
    // The cone from ref that the sphere subtends, when it is a whole sphere under a similarity
    // transform and ref lies outside: cos of its half-angle and sin^2; false otherwise.
    bool SubtendedCone(const Point3f &ref, float *cosThetaMax, float *sin2ThetaMax) const;

    float radius_, zMin_, zMax_, thetaZMin_, thetaZMax_, phiMax_;
    bool coneSampling_ = false;  // whole sphere, similarity transform
    Point3f centerRender_;
    float radiusRender_ = 0;
    float normalSign_ = 1;  // SurfaceAt's normal is normalSign_ (p - centre) / radius in render space
};

}  // namespace bendrt
