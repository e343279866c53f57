#include "renderer/shapes/quadric.h"

#include <sstream>

namespace bendrt {

namespace {
// Embree passes rays in the space of the scene holding the geometry (render space, or an
// instance's space); an affine map to object space keeps the ray parameter t.
void RayToObject(const Transform &objectFromScene, const RTCRay &ray, double o[3], double d[3]) {
    Point3f po = objectFromScene.ApplyPoint(Point3f(ray.org_x, ray.org_y, ray.org_z));
    const auto &m = objectFromScene.Matrix().m;
    double rd[3] = {ray.dir_x, ray.dir_y, ray.dir_z};
    for (int i = 0; i < 3; ++i) {
        o[i] = po[i];
        d[i] = m[i][0] * rd[0] + m[i][1] * rd[1] + m[i][2] * rd[2];
    }
}

struct QuadricGeometry {
    const Quadric *shape;
    Transform objectFromScene;
};

void QuadricBounds(const RTCBoundsFunctionArguments *args) {
    auto *g = static_cast<const QuadricGeometry *>(args->geometryUserPtr);
    Bounds3f b = g->shape->Bounds();
    args->bounds_o->lower_x = b.pMin.x; args->bounds_o->lower_y = b.pMin.y; args->bounds_o->lower_z = b.pMin.z;
    args->bounds_o->upper_x = b.pMax.x; args->bounds_o->upper_y = b.pMax.y; args->bounds_o->upper_z = b.pMax.z;
}

// The nearest hit in (tMin, tMax) that the shape's alpha cut-out keeps (a quadric has at most
// two roots along a ray).
bool NearestKeptHit(const QuadricGeometry &g, const RTCRay &ray, double *t) {
    double o[3], d[3];
    RayToObject(g.objectFromScene, ray, o, d);
    double tMin = ray.tnear;
    const Ray sceneRay(Point3f(ray.org_x, ray.org_y, ray.org_z), Vector3f(ray.dir_x, ray.dir_y, ray.dir_z));
    for (int root = 0; root < 2; ++root) {
        if (!g.shape->IntersectObject(o, d, tMin, ray.tfar, t)) return false;
        if (!g.shape->AlphaRejects(sceneRay, float(*t), 0, 0, 0)) return true;
        tMin = *t;
    }
    return false;
}

void QuadricIntersect(const RTCIntersectFunctionNArguments *args) {
    if (!args->valid[0]) return;
    auto *g = static_cast<const QuadricGeometry *>(args->geometryUserPtr);
    RTCRayHit *rh = reinterpret_cast<RTCRayHit *>(args->rayhit);  // N == 1: only rtcIntersect1 is used
    double t;
    if (!NearestKeptHit(*g, rh->ray, &t)) return;
    rh->ray.tfar = float(t);
    rh->hit.u = rh->hit.v = 0;
    rh->hit.Ng_x = rh->hit.Ng_y = 0;
    rh->hit.Ng_z = 1;
    rh->hit.primID = args->primID;
    rh->hit.geomID = args->geomID;
    for (unsigned l = 0; l < RTC_MAX_INSTANCE_LEVEL_COUNT; ++l) rh->hit.instID[l] = args->context->instID[l];
}

void QuadricOccluded(const RTCOccludedFunctionNArguments *args) {
    if (!args->valid[0]) return;
    auto *g = static_cast<const QuadricGeometry *>(args->geometryUserPtr);
    RTCRay *ray = reinterpret_cast<RTCRay *>(args->ray);
    double t;
    if (NearestKeptHit(*g, *ray, &t)) ray->tfar = -Infinity;
}
}  // namespace

unsigned Quadric::AddToEmbree(RTCDevice device, RTCScene scene) const {
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    // The user data lives as long as the shape, which outlives the scene's render.
    auto data = std::make_shared<QuadricGeometry>(QuadricGeometry{this, objectFromRender_});
    QuadricGeometry *g = data.get();
    embreeData_.push_back(std::move(data));
    rtcSetGeometryUserPrimitiveCount(geom, 1);
    rtcSetGeometryUserData(geom, g);
    rtcSetGeometryBoundsFunction(geom, QuadricBounds, nullptr);
    rtcSetGeometryIntersectFunction(geom, QuadricIntersect);
    rtcSetGeometryOccludedFunction(geom, QuadricOccluded);
    return CommitAndAttach(geom, scene);  // quadrics test their alpha in QuadricIntersect
}

SurfaceInteraction Quadric::Interaction(const Ray &ray, float t, unsigned, float, float) const {
    Point3f o = objectFromRender_.ApplyPoint(ray.o);
    Vector3f d = objectFromRender_.ApplyVector(ray.d);
    SurfaceInteraction si;
    SurfaceAt(o + d * t, &si);
    si.wo = -Normalize(ray.d);
    si.material = material;
    si.areaLight = areaLight;
    return si;
}

void Quadric::ToRender(const Point3f &pObj, const Normal3f &nObj, const Vector3f &dpduObj, const Vector3f &dpdvObj,
                       const Normal3f &dnduObj, const Normal3f &dndvObj, const Point2f &uv,
                       SurfaceInteraction *si) const {
    Normal3f n = Normalize(renderFromObject_.ApplyNormal(nObj));
    if (flipNormal_) n = -n;
    si->p = renderFromObject_.ApplyPoint(pObj);
    si->n = si->ns = n;
    si->dpdu = renderFromObject_.ApplyVector(dpduObj);
    si->dpdv = renderFromObject_.ApplyVector(dpdvObj);
    si->dndu = renderFromObject_.ApplyNormal(dnduObj);
    si->dndv = renderFromObject_.ApplyNormal(dndvObj);
    si->uv = uv;
}

float Quadric::AreaScale() const {
    const auto &m = renderFromObject_.Matrix().m;
    double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                 m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    float s = float(std::cbrt(std::abs(det)));
    return s * s;
}

ShapeSample Quadric::SampleArea(float, const Point2f &u) const {
    SurfaceInteraction si;
    SurfaceAt(AreaSamplePoint(u), &si);
    return ShapeSample{si.p, si.n, 1 / Area()};
}

DirectionCone Quadric::NormalBounds() const {
    std::optional<Normal3f> n = ObjectNormal();
    if (!n) return DirectionCone::EntireSphere();
    Normal3f w = Normalize(renderFromObject_.ApplyNormal(*n));
    return DirectionCone(flipNormal_ ? -w : w);
}

std::string Quadric::ToString() const {
    auto [type, params] = Description();
    std::ostringstream s;
    s << type;
    for (const auto &[key, value] : params) s << " " << key << "=" << value;
    return s.str();
}

Bounds3f Quadric::AxisBox(float radius, float z0, float z1) {
    Bounds3f b;
    b.Extend(Point3f(-radius, -radius, z0));
    b.Extend(Point3f(radius, radius, z1));
    return b;
}

}  // namespace bendrt
