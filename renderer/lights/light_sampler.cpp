#include "renderer/lights/light_sampler.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <unordered_map>

#include "core/distribution.h"
#include "renderer/lights/bvh_light_sampler.h"

namespace bendrt {

namespace {

class UniformLightSampler final : public LightSampler {
  public:
    explicit UniformLightSampler(std::span<const Light *const> lights) : lights_(lights.begin(), lights.end()) {}
    std::optional<SampledLight> Sample(const LightSampleContext &, float u) const override {
        if (lights_.empty()) return std::nullopt;
        size_t i = std::min(size_t(u * lights_.size()), lights_.size() - 1);
        return SampledLight{lights_[i], 1.f / float(lights_.size())};
    }
    // Every light the integrator asks about is one of the scene's (pbrt-v4 does not look either).
    float PMF(const LightSampleContext &, const Light *) const override {
        return lights_.empty() ? 0.f : 1.f / float(lights_.size());
    }

  private:
    std::vector<const Light *> lights_;
};

// In proportion to each light's total power (uniform when all are zero or one is not finite,
// as degenerate scenes give).
class PowerLightSampler final : public LightSampler {
  public:
    explicit PowerLightSampler(std::span<const Light *const> lights) : lights_(lights.begin(), lights.end()) {
        if (lights_.empty()) return;
        std::vector<float> power;
        for (size_t i = 0; i < lights_.size(); ++i) {
            power.push_back(std::max(0.f, lights_[i]->Power()));
            index_[lights_[i]] = int(i);
        }
        float sum = std::accumulate(power.begin(), power.end(), 0.f);
        if (!(sum > 0) || !std::isfinite(sum)) std::fill(power.begin(), power.end(), 1.f);
        distribution_ = PiecewiseConstant1D(power);
    }
    std::optional<SampledLight> Sample(const LightSampleContext &, float u) const override {
        if (lights_.empty()) return std::nullopt;
        float pmf;
        int i = distribution_.SampleDiscrete(u, &pmf);
        return SampledLight{lights_[i], pmf};
    }
    float PMF(const LightSampleContext &, const Light *light) const override {
        auto it = index_.find(light);
        return it == index_.end() ? 0.f : distribution_.DiscretePMF(it->second);
    }

  private:
    std::vector<const Light *> lights_;
    std::unordered_map<const Light *, int> index_;
    PiecewiseConstant1D distribution_;
};

using Factory = std::function<std::unique_ptr<LightSampler>(std::span<const Light *const>)>;
template <typename T> Factory Make() {
    return [](std::span<const Light *const> l) { return std::make_unique<T>(l); };
}

// The registry: one row per light sampler.
const std::vector<std::pair<std::string, Factory>> &Table() {
    static const std::vector<std::pair<std::string, Factory>> table = {
        {"bvh", Make<BvhLightSampler>()},
        {"power", Make<PowerLightSampler>()},
        {"uniform", Make<UniformLightSampler>()},
    };
    return table;
}

}  // namespace

std::unique_ptr<LightSampler> MakeLightSampler(const std::string &name, std::span<const Light *const> lights) {
    for (const auto &[n, make] : Table())
        if (n == name) return make(lights);
    return nullptr;
}

const std::vector<std::string> &LightSamplerNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> v;
        for (const auto &row : Table()) v.push_back(row.first);
        return v;
    }();
    return names;
}

}  // namespace bendrt
