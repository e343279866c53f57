// Fresnel reflectance for dielectrics and conductors, and refraction (pbrt-v4 conventions:
// eta is the IOR of the inside over the outside; cosTheta_i < 0 means arriving from inside).
#pragma once
#include <complex>

#include "core/color.h"
#include "core/sampled_spectrum.h"
#include "core/vecmath.h"

namespace bendrt {

inline float FrDielectric(float cosTheta_i, float eta) {
    cosTheta_i = std::clamp(cosTheta_i, -1.f, 1.f);
    if (cosTheta_i < 0) {
        eta = 1 / eta;
        cosTheta_i = -cosTheta_i;
    }
    float sin2Theta_i = 1 - Sqr(cosTheta_i);
    float sin2Theta_t = sin2Theta_i / Sqr(eta);
    if (sin2Theta_t >= 1) return 1.f;
    float cosTheta_t = SafeSqrt(1 - sin2Theta_t);
    float r_parl = (eta * cosTheta_i - cosTheta_t) / (eta * cosTheta_i + cosTheta_t);
    float r_perp = (cosTheta_i - eta * cosTheta_t) / (cosTheta_i + eta * cosTheta_t);
    return (Sqr(r_parl) + Sqr(r_perp)) / 2;
}

inline float FrComplex(float cosTheta_i, std::complex<float> eta) {
    using C = std::complex<float>;
    cosTheta_i = std::clamp(cosTheta_i, 0.f, 1.f);
    float sin2Theta_i = 1 - Sqr(cosTheta_i);
    C sin2Theta_t = sin2Theta_i / (eta * eta);
    C cosTheta_t = std::sqrt(C(1) - sin2Theta_t);
    C r_parl = (eta * cosTheta_i - cosTheta_t) / (eta * cosTheta_i + cosTheta_t);
    C r_perp = (cosTheta_i - eta * cosTheta_t) / (cosTheta_i + eta * cosTheta_t);
    return (std::norm(r_parl) + std::norm(r_perp)) / 2;
}

inline SampledSpectrum FrComplex(float cosTheta_i, const SampledSpectrum &eta, const SampledSpectrum &k) {
    SampledSpectrum r;
    for (int c = 0; c < kSpectrumSamples; ++c) r[c] = FrComplex(cosTheta_i, std::complex<float>(eta[c], k[c]));
    return r;
}

// Refracts wi about n; returns false on total internal reflection. *etap is the relative IOR.
inline bool Refract(const Vector3f &wi, Normal3f n, float eta, float *etap, Vector3f *wt) {
    float cosTheta_i = Dot(n, wi);
    if (cosTheta_i < 0) {
        eta = 1 / eta;
        cosTheta_i = -cosTheta_i;
        n = -n;
    }
    float sin2Theta_i = std::max(0.f, 1 - Sqr(cosTheta_i));
    float sin2Theta_t = sin2Theta_i / Sqr(eta);
    if (sin2Theta_t >= 1) return false;
    float cosTheta_t = SafeSqrt(1 - sin2Theta_t);
    *wt = -wi / eta + (cosTheta_i / eta - cosTheta_t) * n;
    if (etap) *etap = eta;
    return true;
}

}  // namespace bendrt
