// Metal reflection: Trowbridge-Reitz microfacets with complex Fresnel (per RGB channel);
// a perfect mirror when the distribution is effectively smooth.
#pragma once
#include "materials/bxdf.h"
#include "materials/microfacet.h"

namespace bendrt {

class ConductorBxDF final : public BxDF {
  public:
    ConductorBxDF(const TrowbridgeReitzDistribution &d, const RGB &eta, const RGB &k)
        : distrib_(d), eta_(eta), k_(k) {}
    RGB f(const Vector3f &wo, const Vector3f &wi) const override;
    std::optional<BSDFSample> Sample_f(const Vector3f &wo, float uc, const Point2f &u) const override;
    float PDF(const Vector3f &wo, const Vector3f &wi) const override;
    bool IsSpecular() const override { return distrib_.EffectivelySmooth(); }
    std::string ToString() const override;

  private:
    TrowbridgeReitzDistribution distrib_;
    RGB eta_, k_;
};

}  // namespace bendrt
