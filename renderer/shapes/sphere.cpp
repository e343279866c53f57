#include "renderer/shapes/sphere.h"

namespace bendrt {

Sphere::Sphere(const Transform &renderFromObject, bool reverseOrientation, float radius, float zMin, float zMax,
               float phiMaxDeg)
    : Quadric(renderFromObject, reverseOrientation), radius_(radius),
      zMin_(std::clamp(std::min(zMin, zMax), -radius, radius)),
      zMax_(std::clamp(std::max(zMin, zMax), -radius, radius)),
      thetaZMin_(std::acos(std::clamp(std::min(zMin, zMax) / radius, -1.f, 1.f))),
      thetaZMax_(std::acos(std::clamp(std::max(zMin, zMax) / radius, -1.f, 1.f))),
      phiMax_(Radians(std::clamp(phiMaxDeg, 0.f, 360.f))) {
    objectBounds_ = AxisBox(radius_, zMin_, zMax_);
}

bool Sphere::IntersectObject(const double o[3], const double d[3], double tMin, double tMax, double *tHit) const {
    double a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    double b = 2 * (d[0] * o[0] + d[1] * o[1] + d[2] * o[2]);
    double c = o[0] * o[0] + o[1] * o[1] + o[2] * o[2] - double(radius_) * radius_;
    double t0, t1;
    if (!SolveQuadratic(a, b, c, &t0, &t1)) return false;
    bool partial = zMin_ > -radius_ || zMax_ < radius_ || phiMax_ < 2 * Pi;
    for (double t : {t0, t1}) {
        if (!(t > tMin && t < tMax)) continue;
        if (partial) {
            double x = o[0] + t * d[0], y = o[1] + t * d[1], z = o[2] + t * d[2];
            if ((zMin_ > -radius_ && z < zMin_) || (zMax_ < radius_ && z > zMax_) || PhiOf(x, y) > phiMax_) continue;
        }
        *tHit = t;
        return true;
    }
    return false;
}

void Sphere::SurfaceAt(Point3f pHit, SurfaceInteraction *si) const {
    pHit *= radius_ / Length(pHit);
    if (pHit.x == 0 && pHit.y == 0) pHit.x = 1e-5f * radius_;
    float phi = float(PhiOf(pHit.x, pHit.y));
    float cosTheta = std::clamp(pHit.z / radius_, -1.f, 1.f);
    float theta = SafeACos(cosTheta);
    float u = phi / phiMax_, v = (theta - thetaZMin_) / (thetaZMax_ - thetaZMin_);
    float zRadius = std::sqrt(Sqr(pHit.x) + Sqr(pHit.y));
    float cosPhi = pHit.x / zRadius, sinPhi = pHit.y / zRadius;
    float sinTheta = SafeSqrt(1 - Sqr(cosTheta));
    Vector3f dpdu(-phiMax_ * pHit.y, phiMax_ * pHit.x, 0);
    Vector3f dpdv = Vector3f(pHit.z * cosPhi, pHit.z * sinPhi, -radius_ * sinTheta) * (thetaZMax_ - thetaZMin_);
    // n = p / r, so the normal changes along the surface as p does (Weingarten, for a sphere).
    ToRender(pHit, Normalize(Cross(dpdu, dpdv)), dpdu, dpdv, Normal3f(dpdu / radius_), Normal3f(dpdv / radius_),
             Point2f(u, v), si);
}

float Sphere::Area() const { return phiMax_ * radius_ * (zMax_ - zMin_) * AreaScale(); }

Point3f Sphere::AreaSamplePoint(const Point2f &u) const {
    // Uniform on the zone zMin..zMax, phi in [0, phiMax): Archimedes' hat-box theorem.
    const float z = Lerp(u.x, zMin_, zMax_), phi = u.y * phiMax_, r = SafeSqrt(Sqr(radius_) - z * z);
    return Point3f(r * std::cos(phi), r * std::sin(phi), z);
}

std::pair<const char *, std::vector<std::pair<const char *, float>>> Sphere::Description() const {
    return {"sphere", {{"radius", radius_}, {"zmin", zMin_}, {"zmax", zMax_}, {"phimax", Degrees(phiMax_)}}};
}

}  // namespace bendrt
