// Shapes: geometry that Embree intersects and that area lights sample.
#pragma once
#include <embree3/rtcore.h>

#include <memory>
#include <optional>
#include <string>

#include "core/rng.h"
#include "core/transform.h"
#include "renderer/lights/light_bounds.h"
#include "renderer/shapes/interaction.h"

namespace bendrt {

struct ShapeSample {
    Point3f p;
    Normal3f n;  // oriented like SurfaceInteraction::n
    float pdf;   // per unit area (SampleArea) or per unit solid angle at the reference point (SampleSeenFrom)
};

// Commits `geom`, attaches it to `scene` (which then holds the only reference) and returns its ID.
inline unsigned CommitAndAttach(RTCGeometry geom, RTCScene scene) {
    rtcCommitGeometry(geom);
    unsigned id = rtcAttachGeometry(scene, geom);
    rtcReleaseGeometry(geom);
    return id;
}

class Shape {
  public:
    virtual ~Shape() = default;
    // Adds this shape to an Embree scene as one geometry; returns its geometry ID.
    virtual unsigned AddToEmbree(RTCDevice device, RTCScene scene) const = 0;
    // Completes a hit (primitive, Embree barycentrics u/v, ray parameter t) into an interaction.
    virtual SurfaceInteraction Interaction(const Ray &ray, float t, unsigned primID, float u, float v) const = 0;
    virtual float Area() const = 0;
    // Samples a point uniformly by area.
    virtual ShapeSample SampleArea(float u0, const Point2f &u) const = 0;
    // Samples a point as seen from `ref`, with its density per unit solid angle there (pbrt-v4's
    // Shape::Sample(ctx, u)); nullopt when the sample is degenerate. By default uniform in area;
    // a sphere samples the cone it subtends, so no sample lands on its far side.
    virtual std::optional<ShapeSample> SampleSeenFrom(const Point3f &ref, float u0, const Point2f &u) const;
    // The solid-angle density of SampleSeenFrom(ref) for the direction wi, which reaches the
    // shape at pHit with normal nHit.
    virtual float PdfSeenFrom(const Point3f &ref, const Vector3f &wi, const Point3f &pHit, const Normal3f &nHit) const;
    virtual Bounds3f Bounds() const = 0;
    // The directions of the oriented surface normals (pbrt-v4's NormalBounds), for the light BVH.
    virtual DirectionCone NormalBounds() const { return DirectionCone::EntireSphere(); }
    virtual std::string ToString() const = 0;

    const Material *material = nullptr;
    const Light *areaLight = nullptr;
    // The media on either side (MediumInterface); a hit on a shape that is no transition keeps
    // the ray's medium.
    MediumInterface mediumInterface;
    // pbrt-v4's alpha cut-out ("float alpha" < 1 or "texture alpha"); nullptr: opaque.
    std::shared_ptr<const Texture> alpha;
    // Whether the alpha test discards the hit at t of `ray` (in the space Embree traced it):
    // alpha 0 always, alpha a in (0, 1) when a hash of the ray exceeds a (pbrt-v4's stochastic
    // test: the same ray always decides the same way).
    bool AlphaRejects(const Ray &ray, float t, unsigned primID, float u, float v) const {
        if (!alpha) return false;
        SurfaceInteraction si = Interaction(ray, t, primID, u, v);
        float a = alpha->EvaluateFloat(TextureEvalContext{si.p, si.uv, si.n});
        if (a >= 1) return false;
        if (a <= 0) return true;
        return float(Hash(ray.o, ray.d) >> 40) * 0x1p-24f > a;
    }
    // For Embree's built-in primitives: with an alpha cut-out, the filter below tests every
    // candidate hit, closest-hit and shadow rays alike (the shape becomes the user data).
    void InstallAlphaFilter(RTCGeometry geom) const;
};

// Embree's filter callback for shapes with an alpha cut-out (user data: the Shape; N == 1, only
// rtcIntersect1/rtcOccluded1 are used). During it, the ray's tfar is the candidate hit's distance.
inline void AlphaCutoutFilter(const RTCFilterFunctionNArguments *args) {
    if (!args->valid[0]) return;
    const auto *shape = static_cast<const Shape *>(args->geometryUserPtr);
    const RTCRay *ray = reinterpret_cast<const RTCRay *>(args->ray);
    const RTCHit *hit = reinterpret_cast<const RTCHit *>(args->hit);
    Ray r(Point3f(ray->org_x, ray->org_y, ray->org_z), Vector3f(ray->dir_x, ray->dir_y, ray->dir_z));
    if (shape->AlphaRejects(r, ray->tfar, hit->primID, hit->u, hit->v)) args->valid[0] = 0;
}

inline std::optional<ShapeSample> Shape::SampleSeenFrom(const Point3f &ref, float u0, const Point2f &u) const {
    ShapeSample ss = SampleArea(u0, u);
    Vector3f d = ss.p - ref;
    float d2 = LengthSquared(d);
    if (d2 == 0 || ss.pdf == 0) return std::nullopt;
    float cosLight = AbsDot(ss.n, d / std::sqrt(d2));
    if (cosLight == 0) return std::nullopt;
    ss.pdf *= d2 / cosLight;  // area -> solid angle
    if (!std::isfinite(ss.pdf)) return std::nullopt;
    return ss;
}

inline float Shape::PdfSeenFrom(const Point3f &ref, const Vector3f &wi, const Point3f &pHit,
                                const Normal3f &nHit) const {
    float cosLight = AbsDot(nHit, wi);
    float area = Area();
    if (cosLight == 0 || area == 0) return 0;
    return DistanceSquared(ref, pHit) / (cosLight * area);
}

inline void Shape::InstallAlphaFilter(RTCGeometry geom) const {
    if (!alpha) return;
    rtcSetGeometryUserData(geom, const_cast<Shape *>(this));
    rtcSetGeometryIntersectFilterFunction(geom, AlphaCutoutFilter);
    rtcSetGeometryOccludedFilterFunction(geom, AlphaCutoutFilter);
}

}  // namespace bendrt
