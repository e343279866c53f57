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
    // Cone sampling needs the render-space shape to be a sphere: rotation, uniform scale and
    // translation only.
    Vector3f ax = renderFromObject.ApplyVector(Vector3f(1, 0, 0)), ay = renderFromObject.ApplyVector(Vector3f(0, 1, 0)),
             az = renderFromObject.ApplyVector(Vector3f(0, 0, 1));
    float s = Length(ax);
    auto near = [&](float a, float b) { return std::abs(a - b) <= 1e-4f * s; };
    bool similarity = s > 0 && near(Length(ay), s) && near(Length(az), s) && near(Dot(ax, ay) / s, 0) &&
                      near(Dot(ax, az) / s, 0) && near(Dot(ay, az) / s, 0);
    coneSampling_ = similarity && zMin_ <= -radius_ && zMax_ >= radius_ && phiMax_ >= 2 * Pi;
    centerRender_ = renderFromObject.ApplyPoint(Point3f(0, 0, 0));
    radiusRender_ = radius_ * s;
    if (coneSampling_) {
        // The cone samples' normals, without the surface frame: the general path's orientation
        // (reverse orientation, handedness) taken once, at a point where it is well defined.
        SurfaceInteraction si;
        SurfaceAt(Point3f(radius_, 0, 0), &si);
        normalSign_ = Dot(Vector3f(si.n), renderFromObject.ApplyPoint(Point3f(radius_, 0, 0)) - centerRender_) < 0 ? -1.f : 1.f;
    }
}

bool Sphere::SubtendedCone(const Point3f &ref, float *cosThetaMax, float *sin2ThetaMax) const {
    if (!coneSampling_) return false;
    float d2 = DistanceSquared(ref, centerRender_);
    if (d2 <= Sqr(radiusRender_) * 1.0001f) return false;  // inside (or on): sample by area
    *sin2ThetaMax = Sqr(radiusRender_) / d2;
    *cosThetaMax = SafeSqrt(1 - *sin2ThetaMax);
    return true;
}

// 1 - cos(thetaMax), accurate for small cones (where 1 - sqrt(1 - x) cancels).
static float OneMinusCos(float cosThetaMax, float sin2ThetaMax) {
    return sin2ThetaMax < 0.00068523f ? sin2ThetaMax / 2 : 1 - cosThetaMax;
}

std::optional<ShapeSample> Sphere::SampleSeenFrom(const Point3f &ref, float u0, const Point2f &u) const {
    float cosThetaMax, sin2ThetaMax;
    if (!SubtendedCone(ref, &cosThetaMax, &sin2ThetaMax)) return Shape::SampleSeenFrom(ref, u0, u);
    // Uniform in the cone: theta from ref, then the point of the sphere that direction meets
    // first, found as the angle alpha at the centre (pbrt-v4's construction, no ray test).
    float sinThetaMax = std::sqrt(sin2ThetaMax);
    float cosTheta = (cosThetaMax - 1) * u.x + 1, sin2Theta = 1 - cosTheta * cosTheta;
    if (sin2ThetaMax < 0.00068523f) {
        sin2Theta = sin2ThetaMax * u.x;
        cosTheta = std::sqrt(1 - sin2Theta);
    }
    float cosAlpha = sin2Theta / sinThetaMax + cosTheta * SafeSqrt(1 - sin2Theta / sin2ThetaMax);
    float sinAlpha = SafeSqrt(1 - cosAlpha * cosAlpha);
    Frame frame = Frame::FromZ(Normalize(centerRender_ - ref));
    Vector3f w = frame.FromLocal(SphericalDirection(sinAlpha, cosAlpha, 2 * Pi * u.y));
    Point3f p = centerRender_ - w * radiusRender_;
    // Only the point and its normal: SurfaceAt's whole frame (dp/du, dp/dv, dn/du, dn/dv,
    // transformed) was a quarter of the sampling's cost.
    float pdf = 1 / (2 * Pi * OneMinusCos(cosThetaMax, sin2ThetaMax));
    return ShapeSample{p, Normal3f(-w * normalSign_), pdf};
}

float Sphere::PdfSeenFrom(const Point3f &ref, const Vector3f &wi, const Point3f &pHit, const Normal3f &nHit) const {
    float cosThetaMax, sin2ThetaMax;
    if (!SubtendedCone(ref, &cosThetaMax, &sin2ThetaMax)) return Shape::PdfSeenFrom(ref, wi, pHit, nHit);
    return 1 / (2 * Pi * OneMinusCos(cosThetaMax, sin2ThetaMax));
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
    if (pHit.x == 0 && pHit.y == 0) pHit.x = 1e-5f * radius_;  // off the pole, so phi and dp/du are defined
    float cosTheta = std::clamp(pHit.z / radius_, -1.f, 1.f);
    const Point2f uv(PhiOf(pHit.x, pHit.y) / phiMax_, (SafeACos(cosTheta) - thetaZMin_) / (thetaZMax_ - thetaZMin_));
    float zRadius = std::sqrt(Sqr(pHit.x) + Sqr(pHit.y));
    float cosPhi = pHit.x / zRadius, sinPhi = pHit.y / zRadius;
    float sinTheta = SafeSqrt(1 - Sqr(cosTheta));
    Vector3f dpdu(-phiMax_ * pHit.y, phiMax_ * pHit.x, 0);
    Vector3f dpdv = Vector3f(pHit.z * cosPhi, pHit.z * sinPhi, -radius_ * sinTheta) * (thetaZMax_ - thetaZMin_);
    // n = p / r, so the normal changes along the surface as p does (Weingarten, for a sphere).
    ToRender(pHit, Normalize(Cross(dpdu, dpdv)), dpdu, dpdv, Normal3f(dpdu / radius_), Normal3f(dpdv / radius_),
             uv, si);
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
