#include "renderer/shapes/sphere.h"

#include <sstream>

namespace bendrt {

Sphere::Sphere(const Transform &renderFromObject, bool reverseOrientation, float radius, float zMin, float zMax,
               float phiMaxDeg)
    : Quadric(renderFromObject, reverseOrientation), radius_(radius),
      zMin_(std::clamp(std::min(zMin, zMax), -radius, radius)),
      zMax_(std::clamp(std::max(zMin, zMax), -radius, radius)),
      thetaZMin_(std::acos(std::clamp(std::min(zMin, zMax) / radius, -1.f, 1.f))),
      thetaZMax_(std::acos(std::clamp(std::max(zMin, zMax) / radius, -1.f, 1.f))),
      phiMax_(Radians(std::clamp(phiMaxDeg, 0.f, 360.f))) {}

bool Sphere::IntersectObject(const double o[3], const double d[3], double tMin, double tMax, double *tHit) const {
    double a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    double b = 2 * (d[0] * o[0] + d[1] * o[1] + d[2] * o[2]);
    double c = o[0] * o[0] + o[1] * o[1] + o[2] * o[2] - double(radius_) * radius_;
    double disc = b * b - 4 * a * c;
    if (disc < 0 || a == 0) return false;
    double root = std::sqrt(disc);
    double q = b < 0 ? -0.5 * (b - root) : -0.5 * (b + root);
    double t0 = q / a, t1 = q != 0 ? c / q : t0;
    if (t0 > t1) std::swap(t0, t1);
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

ShapeSample Sphere::SampleArea(float, const Point2f &u) const {
    // Uniform on the zone zMin..zMax, phi in [0, phiMax): Archimedes' hat-box theorem.
    float z = Lerp(u.x, zMin_, zMax_);
    float phi = u.y * phiMax_;
    float r = SafeSqrt(Sqr(radius_) - z * z);
    SurfaceInteraction si;
    SurfaceAt(Point3f(r * std::cos(phi), r * std::sin(phi), z), &si);
    return ShapeSample{si.p, si.n, si.uv, 1 / Area()};
}

Bounds3f Sphere::ObjectBounds() const {
    Bounds3f b;
    b.Extend(Point3f(-radius_, -radius_, zMin_));
    b.Extend(Point3f(radius_, radius_, zMax_));
    return b;
}

std::string Sphere::ToString() const {
    std::ostringstream s;
    s << "sphere radius=" << radius_ << " zmin=" << zMin_ << " zmax=" << zMax_ << " phimax=" << Degrees(phiMax_);
    return s.str();
}

// --- disk ---------------------------------------------------------------------------------
Disk::Disk(const Transform &renderFromObject, bool reverseOrientation, float height, float radius, float innerRadius,
           float phiMaxDeg)
    : Quadric(renderFromObject, reverseOrientation), height_(height), radius_(radius),
      innerRadius_(std::clamp(innerRadius, 0.f, radius)), phiMax_(Radians(std::clamp(phiMaxDeg, 0.f, 360.f))) {}

bool Disk::IntersectObject(const double o[3], const double d[3], double tMin, double tMax, double *tHit) const {
    if (d[2] == 0) return false;
    double t = (height_ - o[2]) / d[2];
    if (!(t > tMin && t < tMax)) return false;
    double x = o[0] + t * d[0], y = o[1] + t * d[1];
    double r2 = x * x + y * y;
    if (r2 > double(radius_) * radius_ || r2 < double(innerRadius_) * innerRadius_) return false;
    if (phiMax_ < 2 * Pi && PhiOf(x, y) > phiMax_) return false;
    *tHit = t;
    return true;
}

void Disk::SurfaceAt(Point3f p, SurfaceInteraction *si) const {
    p.z = height_;
    float rHit = std::sqrt(Sqr(p.x) + Sqr(p.y));
    float phi = float(PhiOf(p.x, p.y));
    Point2f uv(phi / phiMax_, (radius_ - rHit) / (radius_ - innerRadius_));
    Vector3f dpdu(-phiMax_ * p.y, phiMax_ * p.x, 0);
    Vector3f dpdv = rHit > 0 ? Vector3f(p.x, p.y, 0) * ((innerRadius_ - radius_) / rHit) : Vector3f(innerRadius_ - radius_, 0, 0);
    if (rHit == 0) dpdu = Vector3f(0, phiMax_ * 1e-6f, 0);
    ToRender(p, Normal3f(0, 0, 1), dpdu, dpdv, Normal3f(), Normal3f(), uv, si);
}

float Disk::Area() const { return phiMax_ * 0.5f * (Sqr(radius_) - Sqr(innerRadius_)) * AreaScale(); }

ShapeSample Disk::SampleArea(float, const Point2f &u) const {
    // Uniform over the annulus sector: r^2 uniform between the radii, phi uniform.
    float r = std::sqrt(Lerp(u.x, Sqr(innerRadius_), Sqr(radius_)));
    float phi = u.y * phiMax_;
    SurfaceInteraction si;
    SurfaceAt(Point3f(r * std::cos(phi), r * std::sin(phi), height_), &si);
    return ShapeSample{si.p, si.n, si.uv, 1 / Area()};
}

Bounds3f Disk::ObjectBounds() const {
    Bounds3f b;
    b.Extend(Point3f(-radius_, -radius_, height_));
    b.Extend(Point3f(radius_, radius_, height_));
    return b;
}

std::string Disk::ToString() const {
    std::ostringstream s;
    s << "disk height=" << height_ << " radius=" << radius_ << " innerradius=" << innerRadius_
      << " phimax=" << Degrees(phiMax_);
    return s.str();
}

}  // namespace bendrt
