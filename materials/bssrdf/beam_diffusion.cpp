#include "materials/bssrdf/beam_diffusion.h"

#include <tbb/parallel_for.h>

#include <cmath>

#include "core/catmull_rom.h"
#include "materials/bxdfs/hg_phase_function.h"
#include "materials/fresnel.h"

namespace bendrt {

float FresnelMoment1(float eta) {
    const float eta2 = eta * eta, eta3 = eta2 * eta, eta4 = eta3 * eta, eta5 = eta4 * eta;
    if (eta < 1) return 0.45966f - 1.73965f * eta + 3.37668f * eta2 - 3.904945f * eta3 + 2.49277f * eta4 - 0.68441f * eta5;
    return -4.61686f + 11.1136f * eta - 10.4646f * eta2 + 5.11455f * eta3 - 1.27198f * eta4 + 0.12746f * eta5;
}

float FresnelMoment2(float eta) {
    const float eta2 = eta * eta, eta3 = eta2 * eta, eta4 = eta3 * eta, eta5 = eta4 * eta;
    if (eta < 1) return 0.27614f - 0.87350f * eta + 1.12077f * eta2 - 0.65095f * eta3 + 0.07883f * eta4 + 0.04860f * eta5;
    const float r = 1 / eta, r2 = r * r, r3 = r2 * r;
    return -547.033f + 45.3087f * r3 - 218.725f * r2 + 458.843f * r + 404.557f * eta - 189.519f * eta2 + 54.9327f * eta3 -
           9.00603f * eta4 + 0.63942f * eta5;
}

float BeamDiffusionMS(float sigma_s, float sigma_a, float g, float eta, float r) {
    constexpr int kSamples = 100;
    // Reduced coefficients, Grosjean's diffusion coefficient and the effective transport
    // coefficient; the dipole's extrapolation distance from the boundary's Fresnel moments.
    const float sigmap_s = sigma_s * (1 - g), sigmap_t = sigma_a + sigmap_s, rhop = sigmap_s / sigmap_t;
    const float D_g = (2 * sigma_a + sigmap_s) / (3 * sigmap_t * sigmap_t);
    const float sigma_tr = SafeSqrt(sigma_a / D_g);
    const float fm1 = FresnelMoment1(eta), fm2 = FresnelMoment2(eta);
    const float ze = -2 * D_g * (1 + 3 * fm2) / (1 - 2 * fm1);
    const float cPhi = 0.25f * (1 - 2 * fm1), cE = 0.5f * (1 - 3 * fm2);
    float Ed = 0;
    for (int i = 0; i < kSamples; ++i) {
        // A real source at depth zr along the beam (exponentially distributed) and its virtual
        // image above the extrapolated boundary.
        const float zr = -std::log(1 - (i + 0.5f) / kSamples) / sigmap_t, zv = -zr + 2 * ze;
        const float dr = std::sqrt(r * r + zr * zr), dv = std::sqrt(r * r + zv * zv);
        const float phiD = Inv4Pi / D_g * (std::exp(-sigma_tr * dr) / dr - std::exp(-sigma_tr * dv) / dv);
        const float EDn = Inv4Pi * (zr * (1 + sigma_tr * dr) * std::exp(-sigma_tr * dr) / (dr * dr * dr) -
                                    zv * (1 + sigma_tr * dv) * std::exp(-sigma_tr * dv) / (dv * dv * dv));
        const float E = phiD * cPhi + EDn * cE;
        const float kappa = 1 - std::exp(-2 * sigmap_t * (dr + zr));
        Ed += kappa * rhop * rhop * E;
    }
    return Ed / kSamples;
}

float BeamDiffusionSS(float sigma_s, float sigma_a, float g, float eta, float r) {
    const float sigma_t = sigma_a + sigma_s, rho = sigma_s / sigma_t;
    // Below the critical angle's depth no single-scattered light leaves at distance r.
    const float tCrit = r * SafeSqrt(eta * eta - 1);
    constexpr int kSamples = 100;
    float Ess = 0;
    for (int i = 0; i < kSamples; ++i) {
        const float ti = tCrit - std::log(1 - (i + 0.5f) / kSamples) / sigma_t;
        const float d = std::sqrt(r * r + ti * ti), cosTheta_o = ti / d;
        Ess += rho * std::exp(-sigma_t * (d + tCrit)) / (d * d) * HenyeyGreenstein(cosTheta_o, g) *
               (1 - FrDielectric(-cosTheta_o, eta)) * std::abs(cosTheta_o);
    }
    return Ess / kSamples;
}

BSSRDFTable ComputeBeamDiffusionBSSRDF(float g, float eta, int nRho, int nRadius) {
    BSSRDFTable t;
    t.radiusSamples.resize(size_t(nRadius));
    t.rhoSamples.resize(size_t(nRho));
    t.radiusSamples[0] = 0;
    t.radiusSamples[1] = 2.5e-3f;
    for (int i = 2; i < nRadius; ++i) t.radiusSamples[size_t(i)] = t.radiusSamples[size_t(i) - 1] * 1.2f;
    for (int i = 0; i < nRho; ++i)
        t.rhoSamples[size_t(i)] = (1 - std::exp(-8.f * float(i) / float(nRho - 1))) / (1 - std::exp(-8.f));
    t.profile.resize(size_t(nRho) * size_t(nRadius));
    t.profileCDF.resize(t.profile.size());
    t.rhoEff.resize(size_t(nRho));
    tbb::parallel_for(0, nRho, [&](int i) {
        const size_t row = size_t(i) * size_t(nRadius);
        for (int j = 0; j < nRadius; ++j) {
            const float rho = t.rhoSamples[size_t(i)], r = t.radiusSamples[size_t(j)];
            t.profile[row + size_t(j)] =
                2 * Pi * r * (BeamDiffusionSS(rho, 1 - rho, g, eta, r) + BeamDiffusionMS(rho, 1 - rho, g, eta, r));
        }
        t.rhoEff[size_t(i)] = IntegrateCatmullRom(t.radiusSamples, std::span<const float>(&t.profile[row], size_t(nRadius)),
                                                  std::span<float>(&t.profileCDF[row], size_t(nRadius)));
    });
    return t;
}

void SubsurfaceFromDiffuse(const BSSRDFTable &t, const SampledSpectrum &rhoEff, const SampledSpectrum &mfp,
                           SampledSpectrum *sigma_a, SampledSpectrum *sigma_s) {
    for (int c = 0; c < kSpectrumSamples; ++c) {
        const float rho = InvertCatmullRom(t.rhoSamples, t.rhoEff, rhoEff[c]);
        (*sigma_s)[c] = rho / mfp[c];
        (*sigma_a)[c] = (1 - rho) / mfp[c];
    }
}

}  // namespace bendrt
