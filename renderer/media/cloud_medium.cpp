// pbrt-v4's "cloud" medium: a procedural density (five octaves of Perlin noise, perturbed by
// its gradient for wisps, thinning with height) inside a box, under one majorant (the density
// is at most 1).
#include <sstream>

#include "core/perlin_noise.h"
#include "renderer/media/medium_registry.h"

namespace bendrt {

const char kCloudMediumDoc[] = R"(### medium `cloud`

A procedural cloud in the box `p0`–`p1` (medium space), as pbrt-v4's: density in [0, 1] from
five octaves of Perlin noise at `frequency` × p, its lookup point displaced by the noise's
gradient (`wispiness`), falling off with height (y) and solid below y = 0.5 − density; σ =
density × `sigma_a`/`sigma_s`.

| parameter | type | default | meaning |
|---|---|---|---|
| `density` | float | 1 | scales the noise before clamping |
| `wispiness` | float | 1 | strength of the gradient displacement (0: none) |
| `frequency` | float | 5 | of the noise, per unit of medium space |
| `sigma_a`, `sigma_s` | spectrum | 1, 1 | coefficients at density 1 |
| `g` | float | 0 | Henyey–Greenstein asymmetry |
| `p0`, `p1` | point3 | 0 0 0, 1 1 1 | the box |
)";

namespace {

class CloudMedium final : public Medium {
  public:
    CloudMedium(const MediumBox &box, SpectralValue sigma_a, SpectralValue sigma_s, float g, float density, float wispiness,
                float frequency)
        : box_(box), sigma_a_(std::move(sigma_a)),
          sigma_s_(std::move(sigma_s)), phase_(g), density_(density), wispiness_(wispiness), frequency_(frequency) {}
    bool IsEmissive() const override { return false; }
    MediumProperties SamplePoint(const Point3f &p, const SampledWavelengths &lambda) const override {
        const float d = Density(box_.ToMedium(p));
        return MediumProperties{sigma_a_.At(lambda) * d, sigma_s_.At(lambda) * d, &phase_, SampledSpectrum(0.f)};
    }
    MajorantIterator SampleRay(const Ray &ray, float tMax, const SampledWavelengths &lambda) const override {
        return box_.Majorants(ray, tMax, nullptr, sigma_a_.At(lambda) + sigma_s_.At(lambda));
    }
    std::string ToString() const override {
        std::ostringstream s;
        s << "cloud medium density=" << density_ << " wispiness=" << wispiness_ << " frequency=" << frequency_;
        return s.str();
    }

  private:
    float Density(const Point3f &p) const {
        Point3f pp = p * frequency_;
        if (wispiness_ > 0) {
            float vomega = 0.05f * wispiness_, vlambda = 10.f;
            for (int i = 0; i < 2; ++i) {
                pp += PerlinNoiseGradient(pp * vlambda) * vomega;
                vomega *= 0.5f;
                vlambda *= 1.99f;
            }
        }
        float d = 0, omega = 0.5f, lambda = 1.f;
        for (int i = 0; i < 5; ++i) {
            d += omega * PerlinNoise(pp * lambda);
            omega *= 0.5f;
            lambda *= 1.99f;
        }
        d = std::clamp((1 - p.y) * 4.5f * density_ * d, 0.f, 1.f);
        d += 2 * std::max(0.f, 0.5f - p.y);
        return std::clamp(d, 0.f, 1.f);
    }
    MediumBox box_;
    SpectralValue sigma_a_, sigma_s_;
    HGPhaseFunction phase_;
    float density_, wispiness_, frequency_;
};

}  // namespace

std::unique_ptr<Medium> CreateCloudMedium(const MediumCreateContext &ctx) {
    const ParameterDictionary &p = ctx.params;
    const float density = p.GetOneFloat("density", 1), wispiness = p.GetOneFloat("wispiness", 1),
                frequency = p.GetOneFloat("frequency", 5);
    const float g = ReadAsymmetry(p);
    return std::make_unique<CloudMedium>(ReadMediumBox(ctx, "cloud"), MediumCoefficient(p, "sigma_a", 1),
                                         MediumCoefficient(p, "sigma_s", 1), g, density, wispiness, frequency);
}

}  // namespace bendrt
