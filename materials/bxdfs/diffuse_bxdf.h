// Lambertian reflection R/pi with cosine-weighted sampling.
#pragma once
#include "materials/bxdf.h"
#include "core/sampling.h"

namespace bendrt {

class DiffuseBxDF final : public BxDF {
  public:
    explicit DiffuseBxDF(const SampledSpectrum &R) : R_(R) {}
    std::string ToString() const override;

  private:
    SampledSpectrum Eval(const Vector3f &wo, const Vector3f &wi, TransportMode) const override {
        return SameHemisphere(wo, wi) ? R_ * InvPi : SampledSpectrum(0.f);
    }
    std::optional<BSDFSample> Sample(const Vector3f &wo, float, const Point2f &u, TransportMode,
                                     ReflTrans lobes) const override {
        if (!Has(lobes, ReflTrans::Reflection)) return std::nullopt;
        Vector3f wi = SampleCosineHemisphere(u);
        if (wo.z < 0) wi.z = -wi.z;
        float pdf = CosineHemispherePDF(std::abs(wi.z));
        if (pdf == 0) return std::nullopt;
        return BSDFSample{R_ * InvPi, wi, pdf};
    }
    float Pdf(const Vector3f &wo, const Vector3f &wi, TransportMode, ReflTrans lobes) const override {
        if (!Has(lobes, ReflTrans::Reflection)) return 0;
        return SameHemisphere(wo, wi) ? CosineHemispherePDF(std::abs(wi.z)) : 0.f;
    }

    SampledSpectrum R_;
};

}  // namespace bendrt
