// The Embree wrapper, in the order of Embree's minimal tutorial: one device with an error
// callback routed into our error channel, scenes, geometry, commit, intersect.
#pragma once
#include <embree3/rtcore.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/transform.h"
#include "renderer/shapes/interaction.h"

namespace bendrt {

struct RayHit {
    float t;
    unsigned geomID, primID, instID;  // instID == RTC_INVALID_GEOMETRY_ID outside instances
    float u, v;
};

class EmbreeAccel {
  public:
    // `robust`: Embree's watertight mode (RTC_SCENE_FLAG_ROBUST), for rays that hit edges and
    // vertices exactly (the BTF baker's texel-centre rays on a grid mesh).
    explicit EmbreeAccel(bool robust = false);
    ~EmbreeAccel();
    EmbreeAccel(const EmbreeAccel &) = delete;
    EmbreeAccel &operator=(const EmbreeAccel &) = delete;

    RTCDevice Device() const { return device_; }
    RTCScene TopScene() const { return top_; }
    // A scene for an object-instance definition; owned by this accelerator.
    RTCScene NewChildScene();
    // Adds an instance of `child` to the top scene; returns its geometry ID.
    unsigned AddInstance(RTCScene child, const Transform &renderFromInstance);
    // A moving instance: its transform at evenly spaced times over the scene's time range
    // (SetTimeRange; two or more steps), which Embree interpolates linearly between steps.
    unsigned AddMotionInstance(RTCScene child, const std::vector<Transform> &renderFromInstanceSteps);
    // The transform of motion instance `geomID` at ray time `time`, as Embree interpolated it
    // for the hit (so that hits map back to the instance exactly).
    Transform MotionInstanceTransform(unsigned geomID, float time) const;
    // The times the first and last motion steps stand for (pbrt-v4's TransformTimes); ray times
    // outside are clamped to them.
    void SetTimeRange(float start, float end) {
        timeStart_ = start;
        timeEnd_ = end;
    }
    void CommitScene(RTCScene scene);
    // Commits the top-level scene. Throws UserError if Embree reported an error.
    void Commit();

    bool Intersect(const Ray &ray, float tMax, RayHit *hit) const;
    bool Occluded(const Ray &ray, float tMax) const;
    // Throws UserError when the error callback has recorded anything.
    void CheckErrors() const;

  private:
    static void ErrorCallback(void *self, RTCError code, const char *str);
    RTCDevice device_;
    RTCScene top_;
    float EmbreeTime(float time) const {
        if (!(timeEnd_ > timeStart_)) return 0;
        return std::clamp((time - timeStart_) / (timeEnd_ - timeStart_), 0.f, 1.f);
    }
    std::vector<RTCScene> children_;
    std::vector<RTCGeometry> motionById_;  // motion instances by geometry ID (retained; else nullptr)
    float timeStart_ = 0, timeEnd_ = 1;
    std::string error_;
    bool robust_;
};

}  // namespace bendrt
