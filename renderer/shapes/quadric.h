// Shapes intersected exactly in their own object space (pbrt-v4's quadrics) and handed to
// Embree as user geometry. Subclasses give the ray-shape test and the surface frame at a
// point; this class owns the Embree glue and the render <-> object transforms.
#pragma once
#include <cmath>
#include <memory>
#include <vector>

#include "renderer/shapes/shape.h"

namespace bendrt {

// The azimuth of (x, y) in [0, 2 pi): pbrt-v4's phi for phimax clipping and u.
inline double PhiOf(double x, double y) {
    double phi = std::atan2(y, x);
    return phi < 0 ? phi + 2 * M_PI : phi;
}

class Quadric : public Shape {
  public:
    Quadric(const Transform &renderFromObject, bool reverseOrientation)
        : renderFromObject_(renderFromObject), objectFromRender_(Inverse(renderFromObject)),
          flipNormal_(reverseOrientation ^ renderFromObject.SwapsHandedness()) {}

    unsigned AddToEmbree(RTCDevice device, RTCScene scene) const override;
    SurfaceInteraction Interaction(const Ray &ray, float t, unsigned primID, float u, float v) const override;
    Bounds3f Bounds() const override { return renderFromObject_.ApplyBounds(ObjectBounds()); }

    // Nearest hit with t in (tMin, tMax) of an object-space ray (double precision).
    virtual bool IntersectObject(const double o[3], const double d[3], double tMin, double tMax,
                                 double *tHit) const = 0;

  protected:
    virtual Bounds3f ObjectBounds() const = 0;
    // Fills p, n, ns, dpdu, uv (render space) for an object-space point on the surface;
    // `nObject` is the outward object-space normal before orientation flips.
    virtual void SurfaceAt(Point3f pObj, SurfaceInteraction *si) const = 0;
    // Transforms a filled object-space frame to render space, applying orientation flips.
    void ToRender(const Point3f &pObj, const Normal3f &nObj, const Vector3f &dpduObj, const Vector3f &dpdvObj,
                  const Normal3f &dnduObj, const Normal3f &dndvObj, const Point2f &uv, SurfaceInteraction *si) const;
    // The area scale of renderFromObject (exact for rigid maps and uniform scales).
    float AreaScale() const;

    Transform renderFromObject_, objectFromRender_;
    bool flipNormal_;
    // What Embree's callbacks receive as user data (one per AddToEmbree), owned by the shape.
    mutable std::vector<std::shared_ptr<void>> embreeData_;
};

}  // namespace bendrt
