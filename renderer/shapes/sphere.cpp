#include "renderer/shapes/sphere.h"

#include <sstream>

#include "renderer/core/sampling.h"

namespace bendrt {

Sphere::Sphere(const Transform &renderFromObject, bool reverseOrientation, float radius, float zMin, float zMax,
               float phiMaxDeg)
    : renderFromObject_(renderFromObject), objectFromRender_(Inverse(renderFromObject)),
      flipNormal_(reverseOrientation ^ renderFromObject.SwapsHandedness()), radius_(radius),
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
    double t0 = q / a, t1 = c / q;
    if (q == 0) t0 = t1 = 0;
    if (t0 > t1) std::swap(t0, t1);
    bool partial = zMin_ > -radius_ || zMax_ < radius_ || phiMax_ < 2 * Pi;
    for (double t : {t0, t1}) {
        if (!(t > tMin && t < tMax)) continue;
        if (partial) {
            double x = o[0] + t * d[0], y = o[1] + t * d[1], z = o[2] + t * d[2];
            double phi = std::atan2(y, x);
            if (phi < 0) phi += 2 * M_PI;
            if ((zMin_ > -radius_ && z < zMin_) || (zMax_ < radius_ && z > zMax_) || phi > phiMax_) continue;
        }
        *tHit = t;
        return true;
    }
    return false;
}

namespace {
void ObjectRay(const RTCRay &ray, double o[3], double d[3]) {
    o[0] = ray.org_x; o[1] = ray.org_y; o[2] = ray.org_z;
    d[0] = ray.dir_x; d[1] = ray.dir_y; d[2] = ray.dir_z;
}

// Embree hands rays in the space of the scene the geometry lives in (render space, or the
// instance's space); the sphere works in its own object space. Affine maps keep t.
void ToObject(const Transform &objectFromScene, double o[3], double d[3]) {
    Point3f po = objectFromScene.ApplyPoint(Point3f(float(o[0]), float(o[1]), float(o[2])));
    const auto &m = objectFromScene.Matrix().m;
    double dd[3];
    for (int i = 0; i < 3; ++i) dd[i] = m[i][0] * d[0] + m[i][1] * d[1] + m[i][2] * d[2];
    for (int i = 0; i < 3; ++i) {
        o[i] = po[i];
        d[i] = dd[i];
    }
}

struct SphereGeometry {
    const Sphere *sphere;
    Transform objectFromScene;
};

void SphereBounds(const RTCBoundsFunctionArguments *args) {
    auto *g = static_cast<const SphereGeometry *>(args->geometryUserPtr);
    Bounds3f b = g->sphere->Bounds();
    args->bounds_o->lower_x = b.pMin.x; args->bounds_o->lower_y = b.pMin.y; args->bounds_o->lower_z = b.pMin.z;
    args->bounds_o->upper_x = b.pMax.x; args->bounds_o->upper_y = b.pMax.y; args->bounds_o->upper_z = b.pMax.z;
}

void SphereIntersect(const RTCIntersectFunctionNArguments *args) {
    if (!args->valid[0]) return;
    auto *g = static_cast<const SphereGeometry *>(args->geometryUserPtr);
    RTCRayHit *rh = reinterpret_cast<RTCRayHit *>(args->rayhit);  // N == 1: we only call rtcIntersect1
    double o[3], d[3], t;
    ObjectRay(rh->ray, o, d);
    ToObject(g->objectFromScene, o, d);
    if (!g->sphere->IntersectObject(o, d, rh->ray.tnear, rh->ray.tfar, &t)) return;
    rh->ray.tfar = float(t);
    rh->hit.u = rh->hit.v = 0;
    rh->hit.Ng_x = rh->hit.Ng_y = 0;
    rh->hit.Ng_z = 1;
    rh->hit.primID = args->primID;
    rh->hit.geomID = args->geomID;
    for (unsigned l = 0; l < RTC_MAX_INSTANCE_LEVEL_COUNT; ++l) rh->hit.instID[l] = args->context->instID[l];
}

void SphereOccluded(const RTCOccludedFunctionNArguments *args) {
    if (!args->valid[0]) return;
    auto *g = static_cast<const SphereGeometry *>(args->geometryUserPtr);
    RTCRay *ray = reinterpret_cast<RTCRay *>(args->ray);
    double o[3], d[3], t;
    ObjectRay(*ray, o, d);
    ToObject(g->objectFromScene, o, d);
    if (g->sphere->IntersectObject(o, d, ray->tnear, ray->tfar, &t)) ray->tfar = -Infinity;
}
}  // namespace

unsigned Sphere::AddToEmbree(RTCDevice device, RTCScene scene) const {
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    // The user data lives as long as the process; shapes are never rebuilt mid-render.
    auto *g = new SphereGeometry{this, objectFromRender_};
    rtcSetGeometryUserPrimitiveCount(geom, 1);
    rtcSetGeometryUserData(geom, g);
    rtcSetGeometryBoundsFunction(geom, SphereBounds, nullptr);
    rtcSetGeometryIntersectFunction(geom, SphereIntersect);
    rtcSetGeometryOccludedFunction(geom, SphereOccluded);
    rtcCommitGeometry(geom);
    unsigned id = rtcAttachGeometry(scene, geom);
    rtcReleaseGeometry(geom);
    return id;
}

void Sphere::FillFromObjectPoint(Point3f pHit, SurfaceInteraction *si) const {
    pHit *= radius_ / Length(pHit);
    if (pHit.x == 0 && pHit.y == 0) pHit.x = 1e-5f * radius_;
    float phi = std::atan2(pHit.y, pHit.x);
    if (phi < 0) phi += 2 * Pi;
    float cosTheta = pHit.z / radius_;
    float theta = SafeACos(cosTheta);
    float u = phi / phiMax_, v = (theta - thetaZMin_) / (thetaZMax_ - thetaZMin_);
    float zRadius = std::sqrt(Sqr(pHit.x) + Sqr(pHit.y));
    float cosPhi = pHit.x / zRadius, sinPhi = pHit.y / zRadius;
    float sinTheta = SafeSqrt(1 - Sqr(cosTheta));
    Vector3f dpdu(-phiMax_ * pHit.y, phiMax_ * pHit.x, 0);
    Vector3f dpdv = Vector3f(pHit.z * cosPhi, pHit.z * sinPhi, -radius_ * sinTheta) * (thetaZMax_ - thetaZMin_);
    Normal3f n = Normalize(renderFromObject_.ApplyNormal(Normalize(Cross(dpdu, dpdv))));
    if (flipNormal_) n = -n;
    si->p = renderFromObject_.ApplyPoint(pHit);
    si->n = si->ns = n;
    si->dpdu = renderFromObject_.ApplyVector(dpdu);
    si->uv = Point2f(u, v);
}

SurfaceInteraction Sphere::Interaction(const Ray &ray, float t, unsigned, float, float) const {
    double o[3] = {ray.o.x, ray.o.y, ray.o.z}, d[3] = {ray.d.x, ray.d.y, ray.d.z};
    ToObject(objectFromRender_, o, d);
    Point3f pObj(float(o[0] + t * d[0]), float(o[1] + t * d[1]), float(o[2] + t * d[2]));
    SurfaceInteraction si;
    FillFromObjectPoint(pObj, &si);
    si.wo = -Normalize(ray.d);
    si.material = material;
    si.areaLight = areaLight;
    return si;
}

float Sphere::Area() const {
    // Object-space area; exact for rigid transforms and uniform scales (applied below).
    const auto &m = renderFromObject_.Matrix().m;
    float s = float(std::cbrt(std::abs(m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                                       m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))));
    return phiMax_ * radius_ * (zMax_ - zMin_) * s * s;
}

ShapeSample Sphere::SampleArea(float, const Point2f &u) const {
    // Uniform on the zone zMin..zMax, phi in [0, phiMax): Archimedes' hat-box theorem.
    float z = Lerp(u.x, zMin_, zMax_);
    float phi = u.y * phiMax_;
    float r = SafeSqrt(Sqr(radius_) - z * z);
    SurfaceInteraction si;
    FillFromObjectPoint(Point3f(r * std::cos(phi), r * std::sin(phi), z), &si);
    return ShapeSample{si.p, si.n, si.uv, 1 / Area()};
}

Bounds3f Sphere::Bounds() const {
    Bounds3f b;
    b.Extend(Point3f(-radius_, -radius_, zMin_));
    b.Extend(Point3f(radius_, radius_, zMax_));
    return renderFromObject_.ApplyBounds(b);
}

std::string Sphere::ToString() const {
    std::ostringstream s;
    s << "sphere radius=" << radius_ << " zmin=" << zMin_ << " zmax=" << zMax_ << " phimax=" << Degrees(phiMax_);
    return s.str();
}

}  // namespace bendrt
