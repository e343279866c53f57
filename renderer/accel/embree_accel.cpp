#include "renderer/accel/embree_accel.h"

#include "core/error.h"

namespace bendrt {

void EmbreeAccel::ErrorCallback(void *self, RTCError code, const char *str) {
    auto *a = static_cast<EmbreeAccel *>(self);
    if (code == RTC_ERROR_NONE) return;
    std::string msg = std::string("Embree error ") + std::to_string(int(code)) + ": " + (str ? str : "");
    if (a->error_.empty()) a->error_ = msg;
}

EmbreeAccel::EmbreeAccel(bool robust) : robust_(robust) {
    device_ = rtcNewDevice(nullptr);
    if (!device_) throw UserError("cannot create Embree device: error " + std::to_string(int(rtcGetDeviceError(nullptr))));
    rtcSetDeviceErrorFunction(device_, ErrorCallback, this);
    top_ = rtcNewScene(device_);
    rtcSetSceneBuildQuality(top_, RTC_BUILD_QUALITY_HIGH);
    if (robust_) rtcSetSceneFlags(top_, RTC_SCENE_FLAG_ROBUST);
}

EmbreeAccel::~EmbreeAccel() {
    for (RTCGeometry g : motionById_)
        if (g) rtcReleaseGeometry(g);
    for (RTCScene s : children_) rtcReleaseScene(s);
    rtcReleaseScene(top_);
    rtcReleaseDevice(device_);
}

RTCScene EmbreeAccel::NewChildScene() {
    RTCScene s = rtcNewScene(device_);
    rtcSetSceneBuildQuality(s, RTC_BUILD_QUALITY_HIGH);
    if (robust_) rtcSetSceneFlags(s, RTC_SCENE_FLAG_ROBUST);
    children_.push_back(s);
    return s;
}

unsigned EmbreeAccel::AddInstance(RTCScene child, const Transform &renderFromInstance) {
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(g, child);
    float xfm[12];  // 3x4 column-major
    const auto &m = renderFromInstance.Matrix().m;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r) xfm[c * 3 + r] = float(m[r][c]);
    rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
    rtcCommitGeometry(g);
    unsigned id = rtcAttachGeometry(top_, g);
    rtcReleaseGeometry(g);
    return id;
}

unsigned EmbreeAccel::AddMotionInstance(RTCScene child, const std::vector<Transform> &steps) {
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(g, child);
    rtcSetGeometryTimeStepCount(g, unsigned(steps.size()));
    for (size_t i = 0; i < steps.size(); ++i) {
        float xfm[12];  // 3x4 column-major
        const auto &m = steps[i].Matrix().m;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 3; ++r) xfm[c * 3 + r] = float(m[r][c]);
        rtcSetGeometryTransform(g, unsigned(i), RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
    }
    rtcCommitGeometry(g);
    unsigned id = rtcAttachGeometry(top_, g);
    if (motionById_.size() <= id) motionById_.resize(id + 1, nullptr);
    motionById_[id] = g;
    return id;
}

Transform EmbreeAccel::MotionInstanceTransform(unsigned geomID, float time) const {
    if (geomID < motionById_.size() && motionById_[geomID]) {
        float xfm[12];
        RTCGeometry g = motionById_[geomID];
        rtcGetGeometryTransform(g, EmbreeTime(time), RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
        Matrix4 m = Matrix4::Identity();
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 3; ++r) m.m[r][c] = xfm[c * 3 + r];
        return Transform(m);
    }
    return Transform();
}

void EmbreeAccel::CommitScene(RTCScene scene) {
    rtcCommitScene(scene);
    CheckErrors();
}

void EmbreeAccel::Commit() { CommitScene(top_); }

void EmbreeAccel::CheckErrors() const {
    if (!error_.empty()) throw UserError(error_);
}

bool EmbreeAccel::Intersect(const Ray &ray, float tMax, RayHit *hit) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRayHit rh;
    rh.ray.org_x = ray.o.x; rh.ray.org_y = ray.o.y; rh.ray.org_z = ray.o.z;
    rh.ray.dir_x = ray.d.x; rh.ray.dir_y = ray.d.y; rh.ray.dir_z = ray.d.z;
    rh.ray.tnear = 0;
    rh.ray.tfar = tMax;
    rh.ray.time = EmbreeTime(ray.time);
    rh.ray.mask = ~0u;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(top_, &ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
    *hit = RayHit{rh.ray.tfar, rh.hit.geomID, rh.hit.primID, rh.hit.instID[0], rh.hit.u, rh.hit.v};
    return true;
}

bool EmbreeAccel::Occluded(const Ray &ray, float tMax) const {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    RTCRay r;
    r.org_x = ray.o.x; r.org_y = ray.o.y; r.org_z = ray.o.z;
    r.dir_x = ray.d.x; r.dir_y = ray.d.y; r.dir_z = ray.d.z;
    r.tnear = 0;
    r.tfar = tMax;
    r.time = EmbreeTime(ray.time);
    r.mask = ~0u;
    r.id = 0;
    r.flags = 0;
    rtcOccluded1(top_, &ctx, &r);
    return r.tfar < 0;
}

}  // namespace bendrt
