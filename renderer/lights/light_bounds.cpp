#include "renderer/lights/light_bounds.h"

#include <algorithm>
#include <cmath>

namespace bendrt {

namespace {

// The unit vector a rotated by angle theta towards b in the plane they span (axis a x b).
Vector3f RotateTowards(const Vector3f &a, const Vector3f &axis, float theta) {
    Vector3f k = Normalize(axis);
    // Rodrigues' formula.
    return a * std::cos(theta) + Cross(k, a) * std::sin(theta) + k * (Dot(k, a) * (1 - std::cos(theta)));
}

float AngleBetween(const Vector3f &a, const Vector3f &b) {
    // The numerically stable form (pbrt-v4, after Hatch): no acos near 0 or pi.
    if (Dot(a, b) < 0) return Pi - 2 * SafeASin(Length(a + b) / 2);
    return 2 * SafeASin(Length(b - a) / 2);
}

// cos(max(0, a - b)) and sin(max(0, a - b)) from the sines and cosines of a and b.
float CosSubClamped(float sinA, float cosA, float sinB, float cosB) {
    return cosA > cosB ? 1 : cosA * cosB + sinA * sinB;
}
float SinSubClamped(float sinA, float cosA, float sinB, float cosB) {
    return cosA > cosB ? 0 : sinA * cosB - cosA * sinB;
}

}  // namespace

DirectionCone Union(const DirectionCone &a, const DirectionCone &b) {
    if (a.IsEmpty()) return b;
    if (b.IsEmpty()) return a;
    float thetaA = SafeACos(a.cosTheta), thetaB = SafeACos(b.cosTheta);
    float thetaD = AngleBetween(a.w, b.w);
    if (std::min(thetaD + thetaB, Pi) <= thetaA) return a;
    if (std::min(thetaD + thetaA, Pi) <= thetaB) return b;
    float thetaO = (thetaA + thetaD + thetaB) / 2;
    if (thetaO >= Pi) return DirectionCone::EntireSphere();
    Vector3f axis = Cross(a.w, b.w);
    if (LengthSquared(axis) == 0) return DirectionCone::EntireSphere();
    return DirectionCone(RotateTowards(a.w, axis, thetaO - thetaA), std::cos(thetaO));
}

DirectionCone BoundSubtendedDirections(const Bounds3f &b, const Point3f &p) {
    Point3f c;
    float r;
    b.BoundingSphere(&c, &r);
    float d2 = DistanceSquared(p, c);
    if (d2 < r * r) return DirectionCone::EntireSphere();
    float sin2ThetaMax = r * r / d2;
    return DirectionCone(c - p, SafeSqrt(1 - sin2ThetaMax));
}

LightBounds Union(const LightBounds &a, const LightBounds &b) {
    if (a.phi == 0) return b;
    if (b.phi == 0) return a;
    DirectionCone cone = Union(DirectionCone(a.w, a.cosTheta_o), DirectionCone(b.w, b.cosTheta_o));
    LightBounds u;
    u.bounds = a.bounds;
    u.bounds.Extend(b.bounds);
    u.w = cone.w;
    u.phi = a.phi + b.phi;
    u.cosTheta_o = cone.cosTheta;
    u.cosTheta_e = std::min(a.cosTheta_e, b.cosTheta_e);
    u.twoSided = a.twoSided || b.twoSided;
    return u;
}

float LightBounds::Importance(const Point3f &p, const Normal3f &n) const {
    Point3f pc = Centroid();
    // The distance is clamped so that points inside the bounds do not get unbounded importance
    // (pbrt-v4 compares the squared distance with half the diagonal's length, as here).
    float d2 = std::max(DistanceSquared(p, pc), Length(bounds.pMax - bounds.pMin) / 2);
    Vector3f wi = Normalize(p - pc);
    float cosThetaW = Dot(w, wi);
    if (twoSided) cosThetaW = std::abs(cosThetaW);
    float sinThetaW = SafeSqrt(1 - cosThetaW * cosThetaW);
    // The bounds as seen from p, and the smallest angle between an emission normal and p.
    float cosThetaB = BoundSubtendedDirections(bounds, p).cosTheta;
    float sinThetaB = SafeSqrt(1 - cosThetaB * cosThetaB);
    float sinThetaO = SafeSqrt(1 - cosTheta_o * cosTheta_o);
    float cosThetaX = CosSubClamped(sinThetaW, cosThetaW, sinThetaO, cosTheta_o);
    float sinThetaX = SinSubClamped(sinThetaW, cosThetaW, sinThetaO, cosTheta_o);
    float cosThetaP = CosSubClamped(sinThetaX, cosThetaX, sinThetaB, cosThetaB);
    if (cosThetaP <= cosTheta_e) return 0;
    float importance = phi * cosThetaP / d2;
    if (n != Normal3f()) {
        float cosThetaI = AbsDot(wi, n);
        float sinThetaI = SafeSqrt(1 - cosThetaI * cosThetaI);
        importance *= CosSubClamped(sinThetaI, cosThetaI, sinThetaB, cosThetaB);
    }
    return std::max(importance, 0.f);
}

}  // namespace bendrt
