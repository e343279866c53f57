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

// The complex arithmetic is written out: std::complex's division and square root follow C99
// Annex G (infinities, NaNs, rescaling) at several times the cost, and a conductor evaluates
// this per wavelength at every vertex. |a / b|^2 = |a|^2 / |b|^2 needs no division at all.
inline float FrComplex(float cosTheta_i, std::complex<float> eta) {
    const float c = std::clamp(cosTheta_i, 0.f, 1.f), sin2Theta_i = 1 - Sqr(c);
    const float er = eta.real(), ei = eta.imag();
    // sin^2(theta_t) = sin^2(theta_i) / eta^2
    const float e2r = er * er - ei * ei, e2i = 2 * er * ei, e2n = e2r * e2r + e2i * e2i;
    const float sr = sin2Theta_i * e2r / e2n, si = -sin2Theta_i * e2i / e2n;
    // cos(theta_t) = sqrt(1 - sin^2(theta_t)), the principal root
    const float ur = 1 - sr, ui = -si, mod = std::sqrt(ur * ur + ui * ui);
    const float tr = std::sqrt(std::max(0.f, (mod + ur) / 2)), ti = std::copysign(std::sqrt(std::max(0.f, (mod - ur) / 2)), ui);
    // r_parl = (eta c - t) / (eta c + t), r_perp = (c - eta t) / (c + eta t)
    const float ecr = er * c, eci = ei * c;
    const float etr = er * tr - ei * ti, eti = er * ti + ei * tr;
    auto norm = [](float a, float b) { return a * a + b * b; };
    const float parl = norm(ecr - tr, eci - ti) / norm(ecr + tr, eci + ti);
    const float perp = norm(c - etr, -eti) / norm(c + etr, eti);
    return (parl + perp) / 2;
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
