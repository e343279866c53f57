// pbrt-v4's BVH light sampler: infinite and distant lights (no bounds) are chosen uniformly,
// together as often as the whole BVH; the bounded lights are found by descending a BVH built
// with pbrt-v4's surface-area-orientation cost, choosing each child in proportion to its
// LightBounds::Importance at the shading point. A light that cannot reach the point gets
// probability 0, and near lights are chosen more often than far bright ones.
#pragma once
#include <unordered_map>
#include <vector>

#include "renderer/lights/light_bounds.h"
#include "renderer/lights/light_sampler.h"

namespace bendrt {

class BvhLightSampler final : public LightSampler {
  public:
    explicit BvhLightSampler(std::span<const Light *const> lights);
    std::optional<SampledLight> Sample(const LightSampleContext &ctx, float u) const override;
    float PMF(const LightSampleContext &ctx, const Light *light) const override;
    size_t NumNodes() const { return nodes_.size(); }

  private:
    struct Node {
        LightBounds bounds;
        int childOrLight = -1;  // interior: the second child's index (the first is the next node)
        int parent = -1;
        bool leaf = false;
    };
    using Entry = std::pair<const Light *, LightBounds>;
    LightBounds Build(std::vector<Entry> &entries, int start, int end, int parent);
    float PInfinite() const;

    std::vector<const Light *> infinite_, bounded_;
    std::vector<Node> nodes_;
    std::unordered_map<const Light *, int> leafOf_;
};

}  // namespace bendrt
