// Choosing one light for next-event estimation: pbrt-v4's "lightsampler" (uniform, power, bvh;
// bvh is the default). The choice may depend on the shading point, so the probability of a
// light is asked with the same context it was sampled with.
#pragma once
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "renderer/lights/light.h"

namespace bendrt {

struct SampledLight {
    const Light *light;
    float p;  // probability of choosing it
};

class LightSampler {
  public:
    virtual ~LightSampler() = default;
    virtual std::optional<SampledLight> Sample(const LightSampleContext &ctx, float u) const = 0;
    virtual float PMF(const LightSampleContext &ctx, const Light *light) const = 0;
};

// The light samplers by their scene-file name; nullptr for an unknown name.
std::unique_ptr<LightSampler> MakeLightSampler(const std::string &name, std::span<const Light *const> lights);
// The names MakeLightSampler knows, for error messages.
const std::vector<std::string> &LightSamplerNames();

}  // namespace bendrt
