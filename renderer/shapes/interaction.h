// Rays and the local description of a ray-surface hit.
#pragma once
#include "materials/material.h"
#include "core/vecmath.h"

namespace bendrt {

class Material;
class Light;
class Medium;

// Media on either side of a surface (pbrt-v4's MediumInterface): "outside" is the side the
// geometric normal points to.
struct MediumInterface {
    const Medium *inside = nullptr, *outside = nullptr;
    bool IsTransition() const { return inside != outside; }
};

struct Ray {
    Point3f o;
    Vector3f d;
    const Medium *medium = nullptr;  // the medium the ray travels in (volpath; nullptr: vacuum)
    float time = 0;                  // within the camera's shutter interval (motion blur)
    Ray() = default;
    Ray(const Point3f &o, const Vector3f &d, const Medium *medium = nullptr) : o(o), d(d), medium(medium) {}
    Point3f operator()(float t) const { return o + d * t; }
};

// Moves a ray origin off the surface along the geometric normal, to the side of w, by an
// amount proportional to the coordinates' magnitude (floating-point error grows with it).
inline Point3f OffsetRayOrigin(const Point3f &p, const Normal3f &n, const Vector3f &w) {
    float m = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z), 1.f});
    float eps = m * 0x1p-17f;
    return Dot(n, w) < 0 ? p - n * eps : p + n * eps;
}

struct SurfaceInteraction {
    Point3f p;
    Normal3f n;      // geometric normal, oriented as pbrt-v4 orients it (emission side)
    Normal3f ns;     // shading normal (interpolated), on the same side as n
    Vector3f dpdu;   // shading tangent: interpolated S, or dP/du
    Vector3f dpdv;   // dP/dv (unnormalised, like dpdu): bump mapping differentiates along both
    Normal3f dndu, dndv;  // change of the shading normal along u and v (zero on flat shapes)
    Point2f uv;
    Vector3f wo;     // towards the ray origin, unit length
    const Material *material = nullptr;
    const Light *areaLight = nullptr;
    // pbrt-v4's media at a hit: the shape's interface where it separates two media, else the
    // medium the ray arrived in (`medium`).
    const MediumInterface *mediumInterface = nullptr;
    const Medium *medium = nullptr;
    float time = 0;  // the arriving ray's: rays spawned here keep it

    // The medium a ray leaving in direction w travels in.
    const Medium *GetMedium(const Vector3f &w) const {
        if (!mediumInterface) return medium;
        return Dot(w, n) > 0 ? mediumInterface->outside : mediumInterface->inside;
    }
    Ray SpawnRay(const Vector3f &d) const { return Timed(Ray(OffsetRayOrigin(p, n, d), d, GetMedium(d))); }
    // A ray towards p2 with the segment's far end just short of it: returns the ray whose
    // d spans the whole segment (t in [0, 1 - shadowEpsilon]).
    Ray SpawnRayTo(const Point3f &p2, const Normal3f &n2) const {
        Point3f o = OffsetRayOrigin(p, n, p2 - p);
        Point3f target = OffsetRayOrigin(p2, n2, o - p2);
        return Timed(Ray(o, target - o, GetMedium(target - o)));
    }
    Ray Timed(Ray r) const {
        r.time = time;
        return r;
    }
};

// The material's view of a hit, with shading normal ns (the G-buffer may pass another).
inline MaterialEvalContext MaterialContextAt(const SurfaceInteraction &si, const Normal3f &ns) {
    return MaterialEvalContext{TextureEvalContext{si.p, si.uv, si.n}, si.wo, Frame::FromNormalTangent(ns, si.dpdu),
                               SurfaceDifferentials{si.n, si.dpdu, si.dpdv, si.dndu, si.dndv}};
}

// pbrt-v4's SurfaceInteraction::ComputeDifferentials from a footprint dp/dx, dp/dy: the uv
// changes by least squares on dp/du, dp/dv (zero where they are degenerate).
inline void SetPixelFootprint(MaterialEvalContext &ctx, const Vector3f &dpdx, const Vector3f &dpdy) {
    const Vector3f &dpdu = ctx.geometry.dpdu, &dpdv = ctx.geometry.dpdv;
    const float a00 = Dot(dpdu, dpdu), a01 = Dot(dpdu, dpdv), a11 = Dot(dpdv, dpdv);
    float invDet = 1 / (a00 * a11 - a01 * a01);
    if (!std::isfinite(invDet)) invDet = 0;
    const float bx0 = Dot(dpdu, dpdx), bx1 = Dot(dpdv, dpdx), by0 = Dot(dpdu, dpdy), by1 = Dot(dpdv, dpdy);
    auto clamp = [](float v) { return std::isfinite(v) ? std::clamp(v, -1e8f, 1e8f) : 0.f; };
    TextureEvalContext &t = ctx.tex;
    t.dpdx = dpdx;
    t.dpdy = dpdy;
    t.dudx = clamp((a11 * bx0 - a01 * bx1) * invDet);
    t.dvdx = clamp((a00 * bx1 - a01 * bx0) * invDet);
    t.dudy = clamp((a11 * by0 - a01 * by1) * invDet);
    t.dvdy = clamp((a00 * by1 - a01 * by0) * invDet);
}

}  // namespace bendrt
