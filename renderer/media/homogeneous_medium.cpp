// pbrt-v4's "homogeneous" medium: the same absorption, scattering and emission everywhere, so
// its one majorant segment is exact and delta tracking never meets a null collision.
#include <sstream>

#include "renderer/media/medium_registry.h"

namespace bendrt {

const char kHomogeneousMediumDoc[] = R"(### medium `homogeneous`

Constant coefficients everywhere the medium is (its extent is given by the shapes whose
`MediumInterface` names it, and by the camera's). Parameters as pbrt-v4.

| parameter | type | default | meaning |
|---|---|---|---|
| `sigma_a` | spectrum | 1 | absorption coefficient (per unit of scene distance) |
| `sigma_s` | spectrum | 1 | scattering coefficient |
| `scale` | float | 1 | multiplies both |
| `preset` | string | — | a named measured medium (mm⁻¹, e.g. "Wholemilk", "Skin1", "Espresso"; `bendrt help media` lists them), instead of `sigma_a`/`sigma_s` |
| `g` | float | 0 | Henyey–Greenstein asymmetry in (−1, 1) |
| `Le` | spectrum | 0 | emitted radiance (an illuminant, normalised as lights are) |
| `Lescale` | float | 1 | multiplies `Le` |
)";

namespace {

class HomogeneousMedium final : public Medium {
  public:
    HomogeneousMedium(SpectralValue sigma_a, SpectralValue sigma_s, float scale, std::optional<SpectralValue> Le, float g)
        : sigma_a_(std::move(sigma_a)), sigma_s_(std::move(sigma_s)), Le_(std::move(Le)), scale_(scale), phase_(g) {}
    bool IsEmissive() const override { return Le_.has_value(); }
    MediumProperties SamplePoint(const Point3f &, const SampledWavelengths &lambda) const override {
        return MediumProperties{sigma_a_.At(lambda) * scale_, sigma_s_.At(lambda) * scale_, &phase_,
                                Le_ ? Le_->At(lambda) : SampledSpectrum(0.f)};
    }
    MajorantIterator SampleRay(const Ray &, float tMax, const SampledWavelengths &lambda) const override {
        return MajorantIterator::Single(0, tMax, (sigma_a_.At(lambda) + sigma_s_.At(lambda)) * scale_);
    }
    std::string ToString() const override {
        std::ostringstream s;
        s << "homogeneous medium sigma_a=[" << sigma_a_.rgb.r * scale_ << " " << sigma_a_.rgb.g * scale_ << " "
          << sigma_a_.rgb.b * scale_ << "] sigma_s=[" << sigma_s_.rgb.r * scale_ << " " << sigma_s_.rgb.g * scale_ << " "
          << sigma_s_.rgb.b * scale_ << "]" << (Le_ ? " emissive" : "");
        return s.str();
    }

  private:
    SpectralValue sigma_a_, sigma_s_;
    std::optional<SpectralValue> Le_;
    float scale_;
    HGPhaseFunction phase_;
};

}  // namespace

std::unique_ptr<Medium> CreateHomogeneousMedium(const MediumCreateContext &ctx) {
    const ParameterDictionary &p = ctx.params;
    std::optional<SpectralValue> sigma_a, sigma_s;
    if (std::string preset = p.GetOneString("preset", ""); !preset.empty()) {
        auto m = MeasuredMedium(preset);
        if (!m)
            throw UserError(p.Find("preset")->loc, "\"" + preset + "\": unknown measured medium (" + MeasuredMediumNames() + ")");
        sigma_a = SpectralValue{std::make_shared<RGBUnboundedSpectrum>(RGBColorSpace::SRGB(), m->sigma_a), m->sigma_a};
        sigma_s = SpectralValue{std::make_shared<RGBUnboundedSpectrum>(RGBColorSpace::SRGB(), m->sigma_s), m->sigma_s};
        p.Ignore("sigma_a", "\"preset\" gives it");
        p.Ignore("sigma_s", "\"preset\" gives it");
    } else {
        sigma_a = MediumCoefficient(p, "sigma_a", 1);
        sigma_s = MediumCoefficient(p, "sigma_s", 1);
    }
    const float scale = p.GetOneFloat("scale", 1);
    if (!(scale >= 0)) throw UserError(p.Find("scale")->loc, "\"scale\" must be non-negative");
    const float g = ReadAsymmetry(p);
    return std::make_unique<HomogeneousMedium>(*sigma_a, *sigma_s, scale, MediumEmission(p, p.GetOneFloat("Lescale", 1)), g);
}

}  // namespace bendrt
