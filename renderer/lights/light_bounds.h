// What the light BVH knows of a light (pbrt-v4's LightBounds): where it is, which way it emits
// and how much, so that a shading point can estimate its importance without sampling it.
#pragma once
#include "core/vecmath.h"

namespace bendrt {

// The directions within angle acos(cosTheta) of w; cosTheta = -1 is every direction.
struct DirectionCone {
    Vector3f w{0, 0, 1};
    float cosTheta = Infinity;  // Infinity: the empty cone
    DirectionCone() = default;
    DirectionCone(const Vector3f &w, float cosTheta) : w(Normalize(w)), cosTheta(cosTheta) {}
    explicit DirectionCone(const Vector3f &w) : DirectionCone(w, 1) {}
    static DirectionCone EntireSphere() { return DirectionCone(Vector3f(0, 0, 1), -1); }
    bool IsEmpty() const { return cosTheta == Infinity; }
};

// The smallest cone holding both.
DirectionCone Union(const DirectionCone &a, const DirectionCone &b);
// The cone of directions from p that reach the box's bounding sphere (every direction from inside).
DirectionCone BoundSubtendedDirections(const Bounds3f &b, const Point3f &p);

struct LightBounds {
    Bounds3f bounds;
    Vector3f w{0, 0, 1};  // principal emission direction
    float phi = 0;        // emitted power (an upper bound, as pbrt-v4: the maximum channel)
    float cosTheta_o = 1; // spread of the surface normals around w
    float cosTheta_e = 0; // emission beyond each normal (pi/2 for a diffuse surface)
    bool twoSided = false;

    Point3f Centroid() const { return (bounds.pMin + bounds.pMax) * 0.5f; }
    // An estimate of the light's contribution at p on a surface with normal n (zero n: in a
    // medium); zero only where the light cannot reach p.
    float Importance(const Point3f &p, const Normal3f &n) const;
};

LightBounds Union(const LightBounds &a, const LightBounds &b);

}  // namespace bendrt
