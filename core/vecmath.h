// Small fixed-size vector types. One Vector3f type serves points, vectors and normals;
// the name at the use site (Point3f, Normal3f) says which one is meant.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace bendrt {

constexpr float Pi = 3.14159265358979323846f;
constexpr float InvPi = 0.31830988618379067154f;
constexpr float Inv2Pi = 0.15915494309189533577f;
constexpr float Inv4Pi = 0.07957747154594766788f;
constexpr float PiOver2 = 1.57079632679489661923f;
constexpr float PiOver4 = 0.78539816339744830961f;
constexpr float Infinity = std::numeric_limits<float>::infinity();
constexpr float OneMinusEpsilon = 0x1.fffffep-1f;

inline float Radians(float deg) { return deg * (Pi / 180.f); }
inline float Degrees(float rad) { return rad * (180.f / Pi); }
template <typename T> inline T Sqr(T v) { return v * v; }
inline float Lerp(float t, float a, float b) { return (1 - t) * a + t * b; }
inline float SafeSqrt(float x) { return std::sqrt(std::max(0.f, x)); }
inline float SafeASin(float x) { return std::asin(std::clamp(x, -1.f, 1.f)); }
inline float SafeACos(float x) { return std::acos(std::clamp(x, -1.f, 1.f)); }

struct Vector2f {
    float x = 0, y = 0;
    Vector2f() = default;
    constexpr Vector2f(float x, float y) : x(x), y(y) {}
    float operator[](int i) const { return i == 0 ? x : y; }
    float &operator[](int i) { return i == 0 ? x : y; }
    Vector2f operator+(Vector2f o) const { return {x + o.x, y + o.y}; }
    Vector2f operator-(Vector2f o) const { return {x - o.x, y - o.y}; }
    Vector2f operator*(float s) const { return {x * s, y * s}; }
};
using Point2f = Vector2f;

struct Point2i {
    int x = 0, y = 0;
    bool operator==(const Point2i &) const = default;
};

struct Vector3f {
    float x = 0, y = 0, z = 0;
    Vector3f() = default;
    constexpr Vector3f(float x, float y, float z) : x(x), y(y), z(z) {}
    float operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
    float &operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
    Vector3f operator+(const Vector3f &o) const { return {x + o.x, y + o.y, z + o.z}; }
    Vector3f operator-(const Vector3f &o) const { return {x - o.x, y - o.y, z - o.z}; }
    Vector3f operator-() const { return {-x, -y, -z}; }
    Vector3f operator*(float s) const { return {x * s, y * s, z * s}; }
    Vector3f operator/(float s) const { float r = 1 / s; return {x * r, y * r, z * r}; }
    Vector3f &operator+=(const Vector3f &o) { x += o.x; y += o.y; z += o.z; return *this; }
    Vector3f &operator-=(const Vector3f &o) { x -= o.x; y -= o.y; z -= o.z; return *this; }
    Vector3f &operator*=(float s) { x *= s; y *= s; z *= s; return *this; }
    bool operator==(const Vector3f &) const = default;
};
using Point3f = Vector3f;
using Normal3f = Vector3f;

inline Vector3f operator*(float s, const Vector3f &v) { return v * s; }
inline float Dot(const Vector3f &a, const Vector3f &b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline float AbsDot(const Vector3f &a, const Vector3f &b) { return std::abs(Dot(a, b)); }
inline Vector3f Cross(const Vector3f &a, const Vector3f &b) {
    // Computed in double: the difference of products loses precision in float.
    double ax = a.x, ay = a.y, az = a.z, bx = b.x, by = b.y, bz = b.z;
    return {float(ay * bz - az * by), float(az * bx - ax * bz), float(ax * by - ay * bx)};
}
inline float LengthSquared(const Vector3f &v) { return Dot(v, v); }
inline float Length(const Vector3f &v) { return std::sqrt(Dot(v, v)); }
inline Vector3f Normalize(const Vector3f &v) { return v / Length(v); }
inline float Distance(const Point3f &a, const Point3f &b) { return Length(a - b); }
inline float DistanceSquared(const Point3f &a, const Point3f &b) { return LengthSquared(a - b); }
inline Vector3f Min(const Vector3f &a, const Vector3f &b) {
    return {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
}
inline Vector3f Max(const Vector3f &a, const Vector3f &b) {
    return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
}
inline Vector3f Abs(const Vector3f &v) { return {std::abs(v.x), std::abs(v.y), std::abs(v.z)}; }
inline Normal3f FaceForward(const Normal3f &n, const Vector3f &v) { return Dot(n, v) < 0 ? -n : n; }
inline bool IsFinite(const Vector3f &v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Builds an orthonormal basis (v2, v3) around unit v1 (Duff et al. 2017).
inline void CoordinateSystem(const Vector3f &v1, Vector3f *v2, Vector3f *v3) {
    float sign = std::copysign(1.f, v1.z);
    float a = -1 / (sign + v1.z);
    float b = v1.x * v1.y * a;
    *v2 = Vector3f(1 + sign * v1.x * v1.x * a, sign * b, -sign * v1.x);
    *v3 = Vector3f(b, sign + v1.y * v1.y * a, -v1.y);
}

// Gram-Schmidt: the component of v orthogonal to unit w.
inline Vector3f GramSchmidt(const Vector3f &v, const Vector3f &w) { return v - Dot(v, w) * w; }

struct Bounds3f {
    Point3f pMin{Infinity, Infinity, Infinity};
    Point3f pMax{-Infinity, -Infinity, -Infinity};
    void Extend(const Point3f &p) { pMin = Min(pMin, p); pMax = Max(pMax, p); }
    void Extend(const Bounds3f &b) { pMin = Min(pMin, b.pMin); pMax = Max(pMax, b.pMax); }
    bool Empty() const { return pMin.x > pMax.x; }
    void BoundingSphere(Point3f *c, float *r) const {
        *c = (pMin + pMax) * 0.5f;
        *r = Empty() ? 0.f : Distance(*c, pMax);
    }
};

// Spherical helpers in the local frame: +z is the normal.
inline float CosTheta(const Vector3f &w) { return w.z; }
inline float Cos2Theta(const Vector3f &w) { return w.z * w.z; }
inline float AbsCosTheta(const Vector3f &w) { return std::abs(w.z); }
inline float Sin2Theta(const Vector3f &w) { return std::max(0.f, 1 - Cos2Theta(w)); }
inline float SinTheta(const Vector3f &w) { return std::sqrt(Sin2Theta(w)); }
inline float TanTheta(const Vector3f &w) { return SinTheta(w) / CosTheta(w); }
inline float Tan2Theta(const Vector3f &w) { return Sin2Theta(w) / Cos2Theta(w); }
inline float CosPhi(const Vector3f &w) {
    float s = SinTheta(w);
    return s == 0 ? 1 : std::clamp(w.x / s, -1.f, 1.f);
}
inline float SinPhi(const Vector3f &w) {
    float s = SinTheta(w);
    return s == 0 ? 0 : std::clamp(w.y / s, -1.f, 1.f);
}
inline bool SameHemisphere(const Vector3f &a, const Vector3f &b) { return a.z * b.z > 0; }
inline Vector3f SphericalDirection(float sinTheta, float cosTheta, float phi) {
    return {std::clamp(sinTheta, -1.f, 1.f) * std::cos(phi),
            std::clamp(sinTheta, -1.f, 1.f) * std::sin(phi), std::clamp(cosTheta, -1.f, 1.f)};
}
inline float SphericalTheta(const Vector3f &v) { return SafeACos(v.z); }
inline float SphericalPhi(const Vector3f &v) {
    float p = std::atan2(v.y, v.x);
    return p < 0 ? p + 2 * Pi : p;
}
inline Vector3f Reflect(const Vector3f &wo, const Vector3f &n) { return -wo + 2 * Dot(wo, n) * n; }

// An orthonormal frame; ToLocal/FromLocal map between world and local (+z = n).
struct Frame {
    Vector3f x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
    Frame() = default;
    Frame(const Vector3f &x, const Vector3f &y, const Vector3f &z) : x(x), y(y), z(z) {}
    static Frame FromZ(const Vector3f &z) {
        Vector3f x, y;
        CoordinateSystem(z, &x, &y);
        return Frame(x, y, z);
    }
    // A frame with normal n and its x axis along the projection of tangent t (dP/du).
    static Frame FromNormalTangent(const Vector3f &n, const Vector3f &t) {
        Vector3f x = GramSchmidt(t, n);
        float l2 = LengthSquared(x);
        if (!(l2 > 1e-12f)) return FromZ(n);
        x = x / std::sqrt(l2);
        return Frame(x, Cross(n, x), n);
    }
    Vector3f ToLocal(const Vector3f &v) const { return {Dot(v, x), Dot(v, y), Dot(v, z)}; }
    Vector3f FromLocal(const Vector3f &v) const { return x * v.x + y * v.y + z * v.z; }
};

}  // namespace bendrt
