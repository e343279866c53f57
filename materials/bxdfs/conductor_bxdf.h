// Metal reflection: Trowbridge-Reitz microfacets with complex Fresnel (per SampledSpectrum channel);
// a perfect mirror when the distribution is effectively smooth.
#pragma once
#include "materials/bxdf.h"
#include "materials/microfacet.h"

namespace bendrt {

class ConductorBxDF final : public BxDF {
  public:
    ConductorBxDF(const TrowbridgeReitzDistribution &d, const SampledSpectrum &eta, const SampledSpectrum &k)
        : distrib_(d), eta_(eta), k_(k) {}
    bool IsSpecular() const override { return distrib_.EffectivelySmooth(); }
    std::string ToString() const override;

  private:
    SampledSpectrum Eval(const Vector3f &wo, const Vector3f &wi, TransportMode mode) const override;
    std::optional<BSDFSample> Sample(const Vector3f &wo, float uc, const Point2f &u, TransportMode mode,
                                     ReflTrans lobes) const override;
    float Pdf(const Vector3f &wo, const Vector3f &wi, TransportMode mode, ReflTrans lobes) const override;
    TrowbridgeReitzDistribution distrib_;
    SampledSpectrum eta_, k_;
};

}  // namespace bendrt
