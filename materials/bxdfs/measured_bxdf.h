// MeasuredBxDF: a tabulated RGL BRDF (materials/measured/measured_brdf.h), two-sided, reflection
// only. Everything is conditioned on wo, the direction the path arrives from (the measurement's
// incident direction; the BRDF is reciprocal up to the measurement's own error).
//
// Sampling follows the data's construction: a luminance-weighted point s in the warp's sample
// space, then the VNDF warp takes s to a microfacet normal wm, and wi = reflect(wo, wm). The
// density is the product of both warps' densities over the Jacobian from wm's unit square to
// wi's solid angle, 4 (wo.wm) * 2 pi^2 u_theta sin(theta_m).
#pragma once
#include "materials/bxdf.h"
#include "materials/measured/measured_brdf.h"

namespace bendrt {

class MeasuredBxDF final : public BxDF {
  public:
    // The RGB data are lifted to `lambda` per evaluation.
    MeasuredBxDF(const MeasuredBrdf *brdf, const SampledWavelengths &lambda) : brdf_(brdf), lambda_(lambda) {}
    std::string ToString() const override { return "MeasuredBxDF"; }

  private:
    SampledSpectrum Eval(const Vector3f &wo, const Vector3f &wi, TransportMode mode) const override;
    std::optional<BSDFSample> Sample(const Vector3f &wo, float uc, const Point2f &u, TransportMode mode,
                                     ReflTrans lobes) const override;
    float Pdf(const Vector3f &wo, const Vector3f &wi, TransportMode mode, ReflTrans lobes) const override;

    // R in RGB at sample-space point s, negative interpolants clamped.
    RGB Reflectance(Point2f s, std::span<const float> params) const;
    // wm's unit-square coordinates seen from wo (azimuth relative to wo's for isotropic data).
    Point2f NormalToUnit(const Vector3f &wm, float phiO) const;
    // What f and the pdf share for a pair (both flipped above the surface when wo is below):
    // the half vector, the conditioning (phi_o, theta_o), wm's unit coordinates and their
    // sample-space point with the VNDF density; nullopt for opposite hemispheres or wi = -wo.
    struct HalfVector {
        Vector3f wo, wi, wm;
        float params[2];
        Point2f um;
        PiecewiseLinear2D::Result sample;
    };
    std::optional<HalfVector> Locate(const Vector3f &wo, const Vector3f &wi) const;

    const MeasuredBrdf *brdf_;
    SampledWavelengths lambda_;
};

}  // namespace bendrt
