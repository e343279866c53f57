// Shapes intersected exactly in their own object space (pbrt-v4's quadrics) and handed to
// Embree as user geometry. Subclasses give the ray-shape test and the surface frame at a
// point; this class owns the Embree glue and the render <-> object transforms.
#pragma once
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "renderer/shapes/shape.h"

namespace bendrt {

// The azimuth of (x, y) in [0, 2 pi): pbrt-v4's phi for phimax clipping (in double, with the
// hit test) and for u (in float: a light sample's uv needs no more, and atan2 in double was 2%
// of a sphere-lit scene's time).
inline double PhiOf(double x, double y) {
    double phi = std::atan2(y, x);
    return phi < 0 ? phi + 2 * M_PI : phi;
}
inline float PhiOf(float x, float y) {
    float phi = std::atan2(y, x);
    return phi < 0 ? phi + 2 * Pi : phi;
}

// The roots t0 <= t1 of a t^2 + b t + c = 0 in the numerically stable form (no cancellation
// between b and the root of the discriminant); false when there are none.
inline bool SolveQuadratic(double a, double b, double c, double *t0, double *t1) {
    const double disc = b * b - 4 * a * c;
    if (disc < 0 || a == 0) return false;
    const double root = std::sqrt(disc);
    const double q = b < 0 ? -0.5 * (b - root) : -0.5 * (b + root);
    *t0 = q / a;
    *t1 = q != 0 ? c / q : *t0;
    if (*t0 > *t1) std::swap(*t0, *t1);
    return true;
}

class Quadric : public Shape {
  public:
    Quadric(const Transform &renderFromObject, bool reverseOrientation)
        : renderFromObject_(renderFromObject), objectFromRender_(Inverse(renderFromObject)),
          flipNormal_(reverseOrientation ^ renderFromObject.SwapsHandedness()) {}

    unsigned AddToEmbree(RTCDevice device, RTCScene scene) const override;
    SurfaceInteraction Interaction(const Ray &ray, float t, unsigned primID, float u, float v) const override;
    Bounds3f Bounds() const override { return renderFromObject_.ApplyBounds(objectBounds_); }
    // Uniform in area: the surface at AreaSamplePoint(u), with pdf 1 / Area().
    ShapeSample SampleArea(float u0, const Point2f &u) const final;
    DirectionCone NormalBounds() const final;
    // "type key=value ...": the shape as created, for --print-scene.
    std::string ToString() const final;

    // Nearest hit with t in (tMin, tMax) of an object-space ray (double precision).
    virtual bool IntersectObject(const double o[3], const double d[3], double tMin, double tMax,
                                 double *tHit) const = 0;

  protected:
    // The object-space point that uniform area sample u maps to.
    virtual Point3f AreaSamplePoint(const Point2f &u) const = 0;
    // The outward object-space normal when the surface has only one (a disk); else nullopt.
    virtual std::optional<Normal3f> ObjectNormal() const { return std::nullopt; }
    // The type name and the parameters as resolved (zmin/zmax clamped, phimax in degrees).
    virtual std::pair<const char *, std::vector<std::pair<const char *, float>>> Description() const = 0;
    // Fills p, n, ns, dpdu, uv (render space) for an object-space point on the surface;
    // `nObject` is the outward object-space normal before orientation flips.
    virtual void SurfaceAt(Point3f pObj, SurfaceInteraction *si) const = 0;
    // Transforms a filled object-space frame to render space, applying orientation flips.
    void ToRender(const Point3f &pObj, const Normal3f &nObj, const Vector3f &dpduObj, const Vector3f &dpdvObj,
                  const Normal3f &dnduObj, const Normal3f &dndvObj, const Point2f &uv, SurfaceInteraction *si) const;
    // The area scale of renderFromObject (exact for rigid maps and uniform scales).
    float AreaScale() const;

    // The box |x|, |y| <= radius, z in [z0, z1]: the object bounds of all three quadrics.
    static Bounds3f AxisBox(float radius, float z0, float z1);

    Transform renderFromObject_, objectFromRender_;
    Bounds3f objectBounds_;  // set by each subclass's constructor
    bool flipNormal_;
    // What Embree's callbacks receive as user data (one per AddToEmbree), owned by the shape.
    mutable std::vector<std::shared_ptr<void>> embreeData_;
};

}  // namespace bendrt
