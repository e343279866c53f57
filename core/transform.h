// 4x4 affine/projective transforms with cached inverse, pbrt conventions:
// points are column vectors, T(p) = M p; composition A * B applies B first.
#pragma once
#include <array>
#include <optional>
#include <string>

#include "core/vecmath.h"

namespace bendrt {

struct Matrix4 {
    std::array<std::array<double, 4>, 4> m{};
    static Matrix4 Identity();
    Matrix4 operator*(const Matrix4 &o) const;
    bool operator==(const Matrix4 &) const = default;
    Matrix4 Transposed() const;
    std::optional<Matrix4> Inverse() const;
    bool IsIdentity() const { return *this == Identity(); }
};

class Transform {
  public:
    Transform() : m_(Matrix4::Identity()), inv_(Matrix4::Identity()) {}
    // A singular matrix is accepted, as pbrt-v4 accepts it (e.g. "Scale 1 1 0" flattens a
    // mesh): its inverse is NaN, normals transform by the cofactor matrix, and whoever needs the
    // inverse itself (cameras, instances, environment lights) checks IsSingular().
    explicit Transform(const Matrix4 &m);
    Transform(const Matrix4 &m, const Matrix4 &inv, bool singular = false) : m_(m), inv_(inv), singular_(singular) {}

    const Matrix4 &Matrix() const { return m_; }
    const Matrix4 &InverseMatrix() const { return inv_; }
    bool IsSingular() const { return singular_; }
    Transform operator*(const Transform &o) const { return {m_ * o.m_, o.inv_ * inv_, singular_ || o.singular_}; }
    bool operator==(const Transform &o) const { return m_ == o.m_; }
    bool IsIdentity() const { return m_.IsIdentity(); }
    bool SwapsHandedness() const;

    Point3f ApplyPoint(const Point3f &p) const;
    Vector3f ApplyVector(const Vector3f &v) const;
    // Normals transform by the inverse transpose.
    Normal3f ApplyNormal(const Normal3f &n) const;
    Bounds3f ApplyBounds(const Bounds3f &b) const;

    std::string ToString() const;

  private:
    Matrix4 m_, inv_;
    bool singular_ = false;
};

Transform Inverse(const Transform &t);
Transform Translate(const Vector3f &d);
Transform Scale(float x, float y, float z);
Transform Rotate(float angleDeg, const Vector3f &axis);
// pbrt's LookAt: returns camera-from-world for a left-handed camera frame.
// Throws std::runtime_error when up is parallel to the view direction.
Transform LookAt(const Point3f &pos, const Point3f &look, const Vector3f &up);

}  // namespace bendrt
