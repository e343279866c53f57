// The Embree wrapper, in the order of Embree's minimal tutorial: one device with an error
// callback routed into our error channel, scenes, geometry, commit, intersect.
#pragma once
#include <embree3/rtcore.h>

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
    std::vector<RTCScene> children_;
    std::string error_;
    bool robust_;
};

}  // namespace bendrt
