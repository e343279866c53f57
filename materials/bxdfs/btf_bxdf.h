// The BSDF of a BTF texel: the interpolated BTF value for (wi, wo), divided by cos(theta_i)
// when the file says the light's foreshortening is multiplied in (cosine_flag). Sampled
// cosine-weighted (the measurement has no analytic lobe to importance-sample); MIS with light
// sampling does the rest. Two-sided: directions below the surface are mirrored.
#pragma once
#include "materials/btf/dfmf_btf.h"
#include "materials/bxdf.h"

namespace bendrt {

class BtfBxDF final : public BxDF {
  public:
    // The BTF's RGB is lifted to `lambda` per evaluation (one table lookup).
    BtfBxDF(const DfmfBtf *btf, Point2f st, const SampledWavelengths &lambda) : btf_(btf), st_(st), lambda_(lambda) {}
    std::string ToString() const override { return "BtfBxDF"; }

  private:
    SampledSpectrum Eval(const Vector3f &wo, const Vector3f &wi, TransportMode mode) const override;
    std::optional<BSDFSample> Sample(const Vector3f &wo, float uc, const Point2f &u, TransportMode mode,
                                     ReflTrans lobes) const override;
    float Pdf(const Vector3f &wo, const Vector3f &wi, TransportMode mode, ReflTrans lobes) const override;
    const DfmfBtf *btf_;
    Point2f st_;
    SampledWavelengths lambda_;
};

}  // namespace bendrt
