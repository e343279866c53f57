#include "renderer/shapes/cylinder.h"

namespace bendrt {

Cylinder::Cylinder(const Transform &renderFromObject, bool reverseOrientation, float radius, float zMin, float zMax,
                   float phiMaxDeg)
    : Quadric(renderFromObject, reverseOrientation), radius_(radius), zMin_(std::min(zMin, zMax)),
      zMax_(std::max(zMin, zMax)), phiMax_(Radians(std::clamp(phiMaxDeg, 0.f, 360.f))) {
    objectBounds_ = AxisBox(radius_, zMin_, zMax_);
}

bool Cylinder::IntersectObject(const double o[3], const double d[3], double tMin, double tMax, double *tHit) const {
    // x^2 + y^2 = r^2 along the ray: a quadratic in t (the numerically stable form).
    const double a = d[0] * d[0] + d[1] * d[1];
    if (a == 0) return false;  // parallel to the axis
    const double b = 2 * (d[0] * o[0] + d[1] * o[1]);
    const double c = o[0] * o[0] + o[1] * o[1] - double(radius_) * radius_;
    double t0, t1;
    if (!SolveQuadratic(a, b, c, &t0, &t1)) return false;
    for (double t : {t0, t1}) {
        if (!(t > tMin && t < tMax)) continue;
        const double x = o[0] + t * d[0], y = o[1] + t * d[1], z = o[2] + t * d[2];
        if (z < zMin_ || z > zMax_) continue;
        if (phiMax_ < 2 * Pi && PhiOf(x, y) > phiMax_) continue;
        *tHit = t;
        return true;
    }
    return false;
}

void Cylinder::SurfaceAt(Point3f p, SurfaceInteraction *si) const {
    const float r = std::sqrt(Sqr(p.x) + Sqr(p.y));
    if (r > 0) {
        p.x *= radius_ / r;
        p.y *= radius_ / r;
    }
    const float phi = PhiOf(p.x, p.y);
    const Point2f uv(phi / phiMax_, (p.z - zMin_) / (zMax_ - zMin_));
    const Vector3f dpdu(-phiMax_ * p.y, phiMax_ * p.x, 0), dpdv(0, 0, zMax_ - zMin_);
    ToRender(p, Normalize(Cross(dpdu, dpdv)), dpdu, dpdv, Normal3f(dpdu / radius_), Normal3f(), uv, si);
}

float Cylinder::Area() const { return (zMax_ - zMin_) * radius_ * phiMax_ * AreaScale(); }

Point3f Cylinder::AreaSamplePoint(const Point2f &u) const {
    const float z = Lerp(u.x, zMin_, zMax_), phi = u.y * phiMax_;
    return Point3f(radius_ * std::cos(phi), radius_ * std::sin(phi), z);
}

std::pair<const char *, std::vector<std::pair<const char *, float>>> Cylinder::Description() const {
    return {"cylinder", {{"radius", radius_}, {"zmin", zMin_}, {"zmax", zMax_}, {"phimax", Degrees(phiMax_)}}};
}

}  // namespace bendrt
