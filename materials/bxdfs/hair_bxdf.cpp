#include "materials/bxdfs/hair_bxdf.h"

#include <sstream>

#include "materials/fresnel.h"

namespace bendrt {

namespace {
constexpr float kSqrtPiOver8 = 0.626657069f;

// Modified Bessel function of the first kind, order 0 (series; ample for the arguments here).
float I0(float x) {
    float val = 0, x2i = 1, i4 = 1;
    double ifact = 1;
    for (int i = 0; i < 10; ++i) {
        if (i > 1) ifact *= i;
        val += float(x2i / (i4 * ifact * ifact));
        x2i *= x * x;
        i4 *= 4;
    }
    return val;
}
float LogI0(float x) {
    if (x > 12) return x + 0.5f * (-std::log(2 * Pi) + std::log(1 / x) + 1 / (8 * x));
    return std::log(I0(x));
}
// Longitudinal scattering (d'Eon et al. 2011), in log space for small variances.
float Mp(float cosTheta_i, float cosTheta_o, float sinTheta_i, float sinTheta_o, float v) {
    float a = cosTheta_i * cosTheta_o / v, b = sinTheta_i * sinTheta_o / v;
    if (v <= 0.1f) return std::exp(LogI0(a) - b - 1 / v + 0.6931f + std::log(1 / (2 * v)));
    return std::exp(-b) * I0(a) / (std::sinh(1 / v) * 2 * v);
}
float Logistic(float x, float s) {
    x = std::abs(x);
    return std::exp(-x / s) / (s * Sqr(1 + std::exp(-x / s)));
}
float LogisticCDF(float x, float s) { return 1 / (1 + std::exp(-x / s)); }
float TrimmedLogistic(float x, float s, float a, float b) {
    return Logistic(x, s) / (LogisticCDF(b, s) - LogisticCDF(a, s));
}
float SampleTrimmedLogistic(float u, float s, float a, float b) {
    float k = LogisticCDF(b, s) - LogisticCDF(a, s);
    float x = -s * std::log(1 / (u * k + LogisticCDF(a, s)) - 1);
    return std::clamp(x, a, b);
}
float Phi(int p, float gamma_o, float gamma_t) { return 2 * p * gamma_t - 2 * gamma_o + p * Pi; }
float Np(float phi, int p, float s, float gamma_o, float gamma_t) {
    float dphi = phi - Phi(p, gamma_o, gamma_t);
    while (dphi > Pi) dphi -= 2 * Pi;
    while (dphi < -Pi) dphi += 2 * Pi;
    return TrimmedLogistic(dphi, s, -Pi, Pi);
}
template <int n> float Pow(float x) {
    float r = 1;
    for (int i = 0; i < n; ++i) r *= x;
    return r;
}
}  // namespace

HairBxDF::HairBxDF(float h, float eta, const SampledSpectrum &sigma_a, float beta_m, float beta_n, float alphaDeg)
    : h_(std::clamp(h, -1.f, 1.f)), gamma_o_(SafeASin(h_)), eta_(eta), sigma_a_(sigma_a), beta_m_(beta_m),
      beta_n_(beta_n) {
    // Longitudinal variances and the azimuthal logistic scale from the roughnesses (Chiang's fits).
    v_[0] = Sqr(0.726f * beta_m + 0.812f * Sqr(beta_m) + 3.7f * Pow<20>(beta_m));
    v_[1] = 0.25f * v_[0];
    v_[2] = 4 * v_[0];
    for (int p = 3; p <= pMax; ++p) v_[size_t(p)] = v_[2];
    s_ = kSqrtPiOver8 * (0.265f * beta_n + 1.194f * Sqr(beta_n) + 5.372f * Pow<22>(beta_n));
    sin2kAlpha_[0] = std::sin(Radians(alphaDeg));
    cos2kAlpha_[0] = SafeSqrt(1 - Sqr(sin2kAlpha_[0]));
    for (size_t i = 1; i < pMax; ++i) {
        sin2kAlpha_[i] = 2 * cos2kAlpha_[i - 1] * sin2kAlpha_[i - 1];
        cos2kAlpha_[i] = Sqr(cos2kAlpha_[i - 1]) - Sqr(sin2kAlpha_[i - 1]);
    }
}

std::array<SampledSpectrum, HairBxDF::pMax + 1> HairBxDF::Ap(float cosTheta_o, const SampledSpectrum &T) const {
    std::array<SampledSpectrum, pMax + 1> ap;
    float cosGamma_o = SafeSqrt(1 - Sqr(h_));
    float f = FrDielectric(cosTheta_o * cosGamma_o, eta_);
    ap[0] = SampledSpectrum(f);
    ap[1] = T * Sqr(1 - f);
    for (size_t p = 2; p < pMax; ++p) ap[p] = ap[p - 1] * T * f;
    SampledSpectrum tf = T * f;
    for (int c = 0; c < kSpectrumSamples; ++c) ap[pMax][c] = tf[c] < 1 ? ap[pMax - 1][c] * tf[c] / (1 - tf[c]) : 0.f;
    return ap;
}

void HairBxDF::TiltedThetaO(int p, float sinTheta_o, float cosTheta_o, float *s, float *c) const {
    // R is tilted by -2 alpha, TT by alpha, TRT by 4 alpha (Chiang et al. 2016, Sec. 4.1).
    if (p == 0) {
        *s = sinTheta_o * cos2kAlpha_[1] - cosTheta_o * sin2kAlpha_[1];
        *c = cosTheta_o * cos2kAlpha_[1] + sinTheta_o * sin2kAlpha_[1];
    } else if (p == 1) {
        *s = sinTheta_o * cos2kAlpha_[0] + cosTheta_o * sin2kAlpha_[0];
        *c = cosTheta_o * cos2kAlpha_[0] - sinTheta_o * sin2kAlpha_[0];
    } else if (p == 2) {
        *s = sinTheta_o * cos2kAlpha_[2] + cosTheta_o * sin2kAlpha_[2];
        *c = cosTheta_o * cos2kAlpha_[2] - sinTheta_o * sin2kAlpha_[2];
    } else {
        *s = sinTheta_o;
        *c = cosTheta_o;
    }
    *c = std::abs(*c);
}

SampledSpectrum HairBxDF::Eval(const Vector3f &wo, const Vector3f &wi, TransportMode) const {
    float sinTheta_o = wo.x, cosTheta_o = SafeSqrt(1 - Sqr(sinTheta_o)), phi_o = std::atan2(wo.z, wo.y);
    float sinTheta_i = wi.x, cosTheta_i = SafeSqrt(1 - Sqr(sinTheta_i)), phi_i = std::atan2(wi.z, wi.y);
    float sinTheta_t = sinTheta_o / eta_, cosTheta_t = SafeSqrt(1 - Sqr(sinTheta_t));
    float etap = SafeSqrt(Sqr(eta_) - Sqr(sinTheta_o)) / cosTheta_o;
    float sinGamma_t = h_ / etap, cosGamma_t = SafeSqrt(1 - Sqr(sinGamma_t)), gamma_t = SafeASin(sinGamma_t);
    SampledSpectrum T = Exp(sigma_a_ * (-2 * cosGamma_t / cosTheta_t));
    float phi = phi_i - phi_o;
    auto ap = Ap(cosTheta_o, T);
    SampledSpectrum fsum(0.f);
    for (int p = 0; p < pMax; ++p) {
        float sp, cp;
        TiltedThetaO(p, sinTheta_o, cosTheta_o, &sp, &cp);
        fsum += ap[size_t(p)] * (Mp(cosTheta_i, cp, sinTheta_i, sp, v_[size_t(p)]) * Np(phi, p, s_, gamma_o_, gamma_t));
    }
    fsum += ap[pMax] * (Mp(cosTheta_i, cosTheta_o, sinTheta_i, sinTheta_o, v_[pMax]) / (2 * Pi));
    if (AbsCosTheta(wi) > 0) fsum /= AbsCosTheta(wi);
    return fsum;
}

std::array<float, HairBxDF::pMax + 1> HairBxDF::ApPdf(float cosTheta_o) const {
    float sinTheta_o = SafeSqrt(1 - Sqr(cosTheta_o));
    float sinTheta_t = sinTheta_o / eta_, cosTheta_t = SafeSqrt(1 - Sqr(sinTheta_t));
    float etap = SafeSqrt(Sqr(eta_) - Sqr(sinTheta_o)) / cosTheta_o;
    float sinGamma_t = h_ / etap, cosGamma_t = SafeSqrt(1 - Sqr(sinGamma_t));
    SampledSpectrum T = Exp(sigma_a_ * (-2 * cosGamma_t / cosTheta_t));
    auto ap = Ap(cosTheta_o, T);
    std::array<float, pMax + 1> pdf;
    float sum = 0;
    for (const SampledSpectrum &a : ap) sum += a.Average();
    for (size_t i = 0; i <= pMax; ++i) pdf[i] = sum > 0 ? ap[i].Average() / sum : 1.f / (pMax + 1);
    return pdf;
}

float HairBxDF::PdfAt(float sinTheta_o, float cosTheta_o, float sinTheta_i, float cosTheta_i, float dphi,
                      const std::array<float, pMax + 1> &apPdf) const {
    float etap = SafeSqrt(Sqr(eta_) - Sqr(sinTheta_o)) / cosTheta_o;
    float gamma_t = SafeASin(h_ / etap);
    float pdf = 0;
    for (int p = 0; p < pMax; ++p) {
        float sp, cp;
        TiltedThetaO(p, sinTheta_o, cosTheta_o, &sp, &cp);
        pdf += Mp(cosTheta_i, cp, sinTheta_i, sp, v_[size_t(p)]) * apPdf[size_t(p)] * Np(dphi, p, s_, gamma_o_, gamma_t);
    }
    pdf += Mp(cosTheta_i, cosTheta_o, sinTheta_i, sinTheta_o, v_[pMax]) * apPdf[pMax] / (2 * Pi);
    return pdf;
}

std::optional<BSDFSample> HairBxDF::Sample(const Vector3f &wo, float uc, const Point2f &u2, TransportMode mode,
                                           ReflTrans lobes) const {
    if (lobes != ReflTrans::All) return std::nullopt;  // its lobes are not split by hemisphere
    float sinTheta_o = wo.x, cosTheta_o = SafeSqrt(1 - Sqr(sinTheta_o)), phi_o = std::atan2(wo.z, wo.y);
    // Choose a lobe by its attenuation, reusing uc for the azimuth.
    auto apPdf = ApPdf(cosTheta_o);
    int p = 0;
    for (; p < pMax; ++p) {
        if (uc < apPdf[size_t(p)]) break;
        uc -= apPdf[size_t(p)];
    }
    uc = std::min(uc / apPdf[size_t(p)], OneMinusEpsilon);
    float sp, cp;
    TiltedThetaO(p, sinTheta_o, cosTheta_o, &sp, &cp);
    // Sample M_p for theta_i (d'Eon et al.'s inversion, with pbrt-v4's guard against u = 0).
    const float v = v_[size_t(p)];
    float cosTheta = 1 + v * std::log(std::max(u2.x, 1e-5f) + (1 - u2.x) * std::exp(-2 / v));
    float sinTheta = SafeSqrt(1 - Sqr(cosTheta)), cosPhi = std::cos(2 * Pi * u2.y);
    float sinTheta_i = -cosTheta * sp + sinTheta * cosPhi * cp, cosTheta_i = SafeSqrt(1 - Sqr(sinTheta_i));
    // Sample N_p for the azimuth.
    float etap = SafeSqrt(Sqr(eta_) - Sqr(sinTheta_o)) / cosTheta_o;
    float gamma_t = SafeASin(h_ / etap);
    float dphi = p < pMax ? Phi(p, gamma_o_, gamma_t) + SampleTrimmedLogistic(uc, s_, -Pi, Pi) : 2 * Pi * uc;
    float phi_i = phi_o + dphi;
    Vector3f wi(sinTheta_i, cosTheta_i * std::cos(phi_i), cosTheta_i * std::sin(phi_i));
    float pdf = PdfAt(sinTheta_o, cosTheta_o, sinTheta_i, cosTheta_i, dphi, apPdf);
    if (!(pdf > 0)) return std::nullopt;
    BSDFSample s{Eval(wo, wi, mode), wi, pdf};
    s.transmission = wi.z * wo.z < 0;
    return s;
}

float HairBxDF::Pdf(const Vector3f &wo, const Vector3f &wi, TransportMode, ReflTrans lobes) const {
    if (lobes != ReflTrans::All) return 0;
    float sinTheta_o = wo.x, cosTheta_o = SafeSqrt(1 - Sqr(sinTheta_o)), phi_o = std::atan2(wo.z, wo.y);
    float sinTheta_i = wi.x, cosTheta_i = SafeSqrt(1 - Sqr(sinTheta_i)), phi_i = std::atan2(wi.z, wi.y);
    return PdfAt(sinTheta_o, cosTheta_o, sinTheta_i, cosTheta_i, phi_i - phi_o, ApPdf(cosTheta_o));
}

RGB HairBxDF::SigmaAFromConcentration(float ce, float cp) {
    return RGB(0.419f, 0.697f, 1.37f) * ce + RGB(0.187f, 0.4f, 1.05f) * cp;
}

RGB HairBxDF::SigmaAFromReflectance(const RGB &c, float beta_n) {
    float d = 5.969f - 0.215f * beta_n + 2.532f * Sqr(beta_n) - 10.73f * Pow<3>(beta_n) + 5.574f * Pow<4>(beta_n) +
              0.245f * Pow<5>(beta_n);
    RGB s;
    for (int i = 0; i < 3; ++i) s[i] = Sqr(std::log(std::max(c[i], 1e-4f)) / d);
    return s;
}

std::string HairBxDF::ToString() const {
    std::ostringstream s;
    s << "HairBxDF h=" << h_ << " eta=" << eta_ << " sigma_a=[" << sigma_a_[0] << " " << sigma_a_[1] << " "
      << sigma_a_[2] << " " << sigma_a_[3] << "] beta_m=" << beta_m_ << " beta_n=" << beta_n_;
    return s.str();
}

}  // namespace bendrt
