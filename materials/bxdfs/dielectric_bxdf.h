// Glass-like interface with IOR eta (inside over outside): smooth (specular reflection and
// refraction chosen by Fresnel) or rough (Trowbridge-Reitz microfacets, Walter et al. 2007).
// Radiance transport: transmitted radiance is scaled by 1/eta'^2.
#pragma once
#include "materials/bxdf.h"
#include "materials/microfacet.h"

namespace bendrt {

class DielectricBxDF final : public BxDF {
  public:
    DielectricBxDF(float eta, const TrowbridgeReitzDistribution &d) : eta_(eta), distrib_(d) {}
    bool IsSpecular() const override { return eta_ == 1 || distrib_.EffectivelySmooth(); }
    std::string ToString() const override;

  private:
    SampledSpectrum Eval(const Vector3f &wo, const Vector3f &wi, TransportMode mode) const override;
    std::optional<BSDFSample> Sample(const Vector3f &wo, float uc, const Point2f &u, TransportMode mode,
                                     ReflTrans lobes) const override;
    float Pdf(const Vector3f &wo, const Vector3f &wi, TransportMode mode, ReflTrans lobes) const override;
    float eta_;
    TrowbridgeReitzDistribution distrib_;
};

}  // namespace bendrt
