// The hair scattering model of Chiang et al. 2016 as pbrt-v4's HairBxDF: a dielectric cylinder
// with absorbing interior, longitudinal lobes M_p (tilted by the cuticle scales' angle alpha),
// azimuthal lobes N_p (trimmed logistic) and attenuations A_p for reflection (p = 0),
// transmission (1), one internal reflection (2) and the rest (3). Sampled exactly: PDF() is the
// density of Sample_f. The frame: +x along the hair, +z facing the viewer, h in [-1, 1] the
// offset across the width where the ray hit.
#pragma once
#include <array>

#include "materials/bxdf.h"

namespace bendrt {

class HairBxDF final : public BxDF {
  public:
    static constexpr int pMax = 3;
    HairBxDF(float h, float eta, const SampledSpectrum &sigma_a, float beta_m, float beta_n, float alphaDeg);
    std::string ToString() const override;

    // sigma_a of a hair with eumelanin / pheomelanin concentrations (Donner & Jensen's
    // per-channel absorption of the two pigments) and of a target diffuse colour (Chiang's fit).
    static RGB SigmaAFromConcentration(float eumelanin, float pheomelanin);
    static RGB SigmaAFromReflectance(const RGB &c, float beta_n);

  private:
    SampledSpectrum Eval(const Vector3f &wo, const Vector3f &wi, TransportMode mode) const override;
    std::optional<BSDFSample> Sample(const Vector3f &wo, float uc, const Point2f &u, TransportMode mode,
                                     ReflTrans lobes) const override;
    float Pdf(const Vector3f &wo, const Vector3f &wi, TransportMode mode, ReflTrans lobes) const override;

    std::array<SampledSpectrum, pMax + 1> Ap(float cosTheta_o, const SampledSpectrum &T) const;
    std::array<float, pMax + 1> ApPdf(float cosTheta_o) const;
    // sin/cos of theta_o for lobe p, tilted by the scales.
    void TiltedThetaO(int p, float sinTheta_o, float cosTheta_o, float *sinThetap, float *cosThetap) const;
    // The density of Sample_f, given the lobe probabilities ApPdf(cosTheta_o).
    float PdfAt(float sinTheta_o, float cosTheta_o, float sinTheta_i, float cosTheta_i, float dphi,
                const std::array<float, pMax + 1> &apPdf) const;

    float h_, gamma_o_, eta_;
    SampledSpectrum sigma_a_;
    float beta_m_, beta_n_;
    std::array<float, pMax + 1> v_;
    float s_;
    std::array<float, pMax> sin2kAlpha_, cos2kAlpha_;
};

}  // namespace bendrt
