#include "core/transform.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace bendrt {

Matrix4 Matrix4::Identity() {
    Matrix4 r;
    for (int i = 0; i < 4; ++i) r.m[i][i] = 1;
    return r;
}

Matrix4 Matrix4::operator*(const Matrix4 &o) const {
    Matrix4 r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            double s = 0;
            for (int k = 0; k < 4; ++k) s += m[i][k] * o.m[k][j];
            r.m[i][j] = s;
        }
    return r;
}

Matrix4 Matrix4::Transposed() const {
    Matrix4 r;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) r.m[i][j] = m[j][i];
    return r;
}

// Gauss-Jordan elimination with full pivoting.
std::optional<Matrix4> Matrix4::Inverse() const {
    int indxc[4], indxr[4], ipiv[4] = {0, 0, 0, 0};
    auto minv = m;
    for (int i = 0; i < 4; i++) {
        int irow = 0, icol = 0;
        double big = 0;
        for (int j = 0; j < 4; j++) {
            if (ipiv[j] != 1) {
                for (int k = 0; k < 4; k++) {
                    if (ipiv[k] == 0) {
                        if (std::abs(minv[j][k]) >= big) {
                            big = std::abs(minv[j][k]);
                            irow = j;
                            icol = k;
                        }
                    } else if (ipiv[k] > 1) {
                        return std::nullopt;
                    }
                }
            }
        }
        ++ipiv[icol];
        if (irow != icol) std::swap(minv[irow], minv[icol]);
        indxr[i] = irow;
        indxc[i] = icol;
        if (minv[icol][icol] == 0) return std::nullopt;
        double pivinv = 1. / minv[icol][icol];
        minv[icol][icol] = 1.;
        for (int j = 0; j < 4; j++) minv[icol][j] *= pivinv;
        for (int j = 0; j < 4; j++) {
            if (j != icol) {
                double save = minv[j][icol];
                minv[j][icol] = 0;
                for (int k = 0; k < 4; k++) minv[j][k] -= minv[icol][k] * save;
            }
        }
    }
    for (int j = 3; j >= 0; j--) {
        if (indxr[j] != indxc[j]) {
            for (int k = 0; k < 4; k++) std::swap(minv[k][indxr[j]], minv[k][indxc[j]]);
        }
    }
    Matrix4 r;
    r.m = minv;
    return r;
}

Transform::Transform(const Matrix4 &m) : m_(m) {
    if (auto inv = m.Inverse()) {
        inv_ = *inv;
        return;
    }
    singular_ = true;
    for (auto &row : inv_.m) row.fill(std::numeric_limits<double>::quiet_NaN());
}

bool Transform::SwapsHandedness() const {
    const auto &a = m_.m;
    double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                 a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                 a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    return det < 0;
}

Point3f Transform::ApplyPoint(const Point3f &p) const {
    const auto &a = m_.m;
    double x = p.x, y = p.y, z = p.z;
    double xp = a[0][0] * x + a[0][1] * y + a[0][2] * z + a[0][3];
    double yp = a[1][0] * x + a[1][1] * y + a[1][2] * z + a[1][3];
    double zp = a[2][0] * x + a[2][1] * y + a[2][2] * z + a[2][3];
    double wp = a[3][0] * x + a[3][1] * y + a[3][2] * z + a[3][3];
    if (wp == 1) return {float(xp), float(yp), float(zp)};
    return {float(xp / wp), float(yp / wp), float(zp / wp)};
}

Vector3f Transform::ApplyVector(const Vector3f &v) const {
    const auto &a = m_.m;
    return {float(a[0][0] * v.x + a[0][1] * v.y + a[0][2] * v.z),
            float(a[1][0] * v.x + a[1][1] * v.y + a[1][2] * v.z),
            float(a[2][0] * v.x + a[2][1] * v.y + a[2][2] * v.z)};
}

Normal3f Transform::ApplyNormal(const Normal3f &n) const {
    if (singular_) {
        // n' = M^-T n = C n / det M with C the cofactor matrix: without the inverse, C n is the
        // normal of the image (a flattened surface's plane) up to scale.
        const auto &a = m_.m;
        auto cof = [&](int i, int j) {
            int i0 = (i + 1) % 3, i1 = (i + 2) % 3, j0 = (j + 1) % 3, j1 = (j + 2) % 3;
            return a[i0][j0] * a[i1][j1] - a[i0][j1] * a[i1][j0];
        };
        return {float(cof(0, 0) * n.x + cof(0, 1) * n.y + cof(0, 2) * n.z),
                float(cof(1, 0) * n.x + cof(1, 1) * n.y + cof(1, 2) * n.z),
                float(cof(2, 0) * n.x + cof(2, 1) * n.y + cof(2, 2) * n.z)};
    }
    const auto &a = inv_.m;
    return {float(a[0][0] * n.x + a[1][0] * n.y + a[2][0] * n.z),
            float(a[0][1] * n.x + a[1][1] * n.y + a[2][1] * n.z),
            float(a[0][2] * n.x + a[1][2] * n.y + a[2][2] * n.z)};
}

Bounds3f Transform::ApplyBounds(const Bounds3f &b) const {
    Bounds3f r;
    for (int i = 0; i < 8; ++i)
        r.Extend(ApplyPoint({(i & 1) ? b.pMax.x : b.pMin.x, (i & 2) ? b.pMax.y : b.pMin.y,
                             (i & 4) ? b.pMax.z : b.pMin.z}));
    return r;
}

std::string Transform::ToString() const {
    std::ostringstream s;
    s << "[";
    for (int i = 0; i < 4; ++i) {
        s << (i ? " [" : "[");
        for (int j = 0; j < 4; ++j) s << m_.m[i][j] << (j < 3 ? " " : "]");
    }
    s << "]";
    return s.str();
}

Transform Inverse(const Transform &t) { return {t.InverseMatrix(), t.Matrix(), t.IsSingular()}; }

Transform Translate(const Vector3f &d) {
    Matrix4 m = Matrix4::Identity(), inv = Matrix4::Identity();
    for (int i = 0; i < 3; ++i) {
        m.m[i][3] = d[i];
        inv.m[i][3] = -d[i];
    }
    return {m, inv};
}

Transform Scale(float x, float y, float z) {
    Matrix4 m = Matrix4::Identity();
    m.m[0][0] = x;
    m.m[1][1] = y;
    m.m[2][2] = z;
    return Transform(m);
}

Transform Rotate(float angleDeg, const Vector3f &axis) {
    Vector3f a = Normalize(axis);
    double theta = angleDeg * M_PI / 180.0;
    double s = std::sin(theta), c = std::cos(theta);
    Matrix4 m = Matrix4::Identity();
    m.m[0][0] = a.x * a.x + (1 - a.x * a.x) * c;
    m.m[0][1] = a.x * a.y * (1 - c) - a.z * s;
    m.m[0][2] = a.x * a.z * (1 - c) + a.y * s;
    m.m[1][0] = a.x * a.y * (1 - c) + a.z * s;
    m.m[1][1] = a.y * a.y + (1 - a.y * a.y) * c;
    m.m[1][2] = a.y * a.z * (1 - c) - a.x * s;
    m.m[2][0] = a.x * a.z * (1 - c) - a.y * s;
    m.m[2][1] = a.y * a.z * (1 - c) + a.x * s;
    m.m[2][2] = a.z * a.z + (1 - a.z * a.z) * c;
    return {m, m.Transposed()};
}

Transform LookAt(const Point3f &pos, const Point3f &look, const Vector3f &up) {
    Matrix4 worldFromCamera = Matrix4::Identity();
    for (int i = 0; i < 3; ++i) worldFromCamera.m[i][3] = pos[i];
    Vector3f dir = Normalize(look - pos);
    if (!(Length(up) > 0) || Length(Cross(Normalize(up), dir)) == 0)
        throw std::runtime_error("LookAt: \"up\" vector and viewing direction are parallel");
    Vector3f right = Normalize(Cross(Normalize(up), dir));
    Vector3f newUp = Cross(dir, right);
    for (int i = 0; i < 3; ++i) {
        worldFromCamera.m[i][0] = right[i];
        worldFromCamera.m[i][1] = newUp[i];
        worldFromCamera.m[i][2] = dir[i];
    }
    auto camFromWorld = worldFromCamera.Inverse();
    return {*camFromWorld, worldFromCamera};
}

}  // namespace bendrt
