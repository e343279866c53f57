// Lambertian reflection R/pi on the side of wo and Lambertian transmission T/pi through to the
// other side (pbrt-v4's DiffuseTransmissionBxDF): leaves, paper, lamp shades. Each side is
// sampled cosine-weighted, chosen in proportion to max(R) and max(T).
#pragma once
#include "materials/bxdf.h"
#include "core/sampling.h"

namespace bendrt {

class DiffuseTransmissionBxDF final : public BxDF {
  public:
    DiffuseTransmissionBxDF(const SampledSpectrum &R, const SampledSpectrum &T) : R_(R), T_(T) {}
    std::string ToString() const override;

  private:
    SampledSpectrum Eval(const Vector3f &wo, const Vector3f &wi, TransportMode) const override {
        return (SameHemisphere(wo, wi) ? R_ : T_) * InvPi;
    }
    // The probabilities of sampling each side, restricted to `lobes`; false if neither.
    bool SideProbabilities(ReflTrans lobes, float *pr, float *pt) const {
        *pr = Has(lobes, ReflTrans::Reflection) ? R_.MaxComponent() : 0.f;
        *pt = Has(lobes, ReflTrans::Transmission) ? T_.MaxComponent() : 0.f;
        return *pr > 0 || *pt > 0;
    }
    std::optional<BSDFSample> Sample(const Vector3f &wo, float uc, const Point2f &u, TransportMode mode,
                                     ReflTrans lobes) const override {
        float pr, pt;
        if (!SideProbabilities(lobes, &pr, &pt)) return std::nullopt;
        bool reflect = uc < pr / (pr + pt);
        Vector3f wi = SampleCosineHemisphere(u);
        if ((wo.z < 0) == reflect) wi.z = -wi.z;
        float pdf = CosineHemispherePDF(std::abs(wi.z)) * (reflect ? pr : pt) / (pr + pt);
        if (pdf == 0) return std::nullopt;
        BSDFSample s{Eval(wo, wi, mode), wi, pdf};
        s.transmission = !reflect;
        return s;
    }
    float Pdf(const Vector3f &wo, const Vector3f &wi, TransportMode, ReflTrans lobes) const override {
        float pr, pt;
        if (!SideProbabilities(lobes, &pr, &pt)) return 0;
        return CosineHemispherePDF(std::abs(wi.z)) * (SameHemisphere(wo, wi) ? pr : pt) / (pr + pt);
    }

    SampledSpectrum R_, T_;
};

}  // namespace bendrt
