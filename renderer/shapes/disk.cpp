#include "renderer/shapes/disk.h"

#include "core/sampling.h"

namespace bendrt {

Disk::Disk(const Transform &renderFromObject, bool reverseOrientation, float height, float radius, float innerRadius,
           float phiMaxDeg)
    : Quadric(renderFromObject, reverseOrientation), height_(height), radius_(radius),
      innerRadius_(std::clamp(innerRadius, 0.f, radius)), phiMax_(Radians(std::clamp(phiMaxDeg, 0.f, 360.f))) {
    objectBounds_ = AxisBox(radius_, height_, height_);
}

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
    float phi = PhiOf(p.x, p.y);
    Point2f uv(phi / phiMax_, (radius_ - rHit) / (radius_ - innerRadius_));
    Vector3f dpdu(-phiMax_ * p.y, phiMax_ * p.x, 0);
    Vector3f dpdv = rHit > 0 ? Vector3f(p.x, p.y, 0) * ((innerRadius_ - radius_) / rHit) : Vector3f(innerRadius_ - radius_, 0, 0);
    if (rHit == 0) dpdu = Vector3f(0, phiMax_ * 1e-6f, 0);
    ToRender(p, Normal3f(0, 0, 1), dpdu, dpdv, Normal3f(), Normal3f(), uv, si);
}

float Disk::Area() const { return phiMax_ * 0.5f * (Sqr(radius_) - Sqr(innerRadius_)) * AreaScale(); }

Point3f Disk::AreaSamplePoint(const Point2f &u) const {
    // A whole disk by Shirley's concentric map, as pbrt-v4: it keeps the sampler's strata
    // compact, where the polar map below makes thin wedges (1.6x the RMS error at 32 Halton spp
    // of a diffuse sphere under a disk light).
    if (innerRadius_ == 0 && phiMax_ >= 2 * Pi) {
        const Point2f d = SampleUniformDiskConcentric(u);
        return Point3f(d.x * radius_, d.y * radius_, height_);
    }
    // Uniform over the annulus sector: r^2 uniform between the radii, phi uniform.
    const float r = std::sqrt(Lerp(u.x, Sqr(innerRadius_), Sqr(radius_))), phi = u.y * phiMax_;
    return Point3f(r * std::cos(phi), r * std::sin(phi), height_);
}

std::pair<const char *, std::vector<std::pair<const char *, float>>> Disk::Description() const {
    return {"disk", {{"height", height_}, {"radius", radius_}, {"innerradius", innerRadius_}, {"phimax", Degrees(phiMax_)}}};
}

}  // namespace bendrt
