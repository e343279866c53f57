// pbrt-v4's ThinDielectricBxDF: a thin slab of dielectric (a window pane, a soap film): specular
// reflection and a straight-through transmission, each with the slab's inter-reflections summed
// (R' = R + T^2 R / (1 - R^2)), chosen in proportion to them. No refraction, so no 1/eta^2.
#pragma once
#include "materials/bxdf.h"
#include "materials/fresnel.h"

namespace bendrt {

class ThinDielectricBxDF final : public BxDF {
  public:
    explicit ThinDielectricBxDF(float eta) : eta_(eta) {}
    bool IsSpecular() const override { return true; }
    std::string ToString() const override { return "thin dielectric eta=" + std::to_string(eta_); }

  private:
    SampledSpectrum Eval(const Vector3f &, const Vector3f &, TransportMode) const override { return SampledSpectrum(0.f); }
    float Pdf(const Vector3f &, const Vector3f &, TransportMode, ReflTrans) const override { return 0; }
    std::optional<BSDFSample> Sample(const Vector3f &wo, float uc, const Point2f &, TransportMode,
                                     ReflTrans lobes) const override {
        float R = FrDielectric(AbsCosTheta(wo), eta_), T = 1 - R;
        if (R < 1) {
            R += T * T * R / (1 - R * R);
            T = 1 - R;
        }
        const float pr = Has(lobes, ReflTrans::Reflection) ? R : 0, pt = Has(lobes, ReflTrans::Transmission) ? T : 0;
        if (pr == 0 && pt == 0) return std::nullopt;
        if (uc < pr / (pr + pt)) {
            const Vector3f wi(-wo.x, -wo.y, wo.z);
            return BSDFSample{SampledSpectrum(R / AbsCosTheta(wi)), wi, pr / (pr + pt), true, false, 1};
        }
        const Vector3f wi = -wo;
        return BSDFSample{SampledSpectrum(T / AbsCosTheta(wi)), wi, pt / (pr + pt), true, true, 1};
    }
    float eta_;
};

}  // namespace bendrt
