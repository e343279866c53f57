#include <sstream>

#include "materials/bxdfs/conductor_bxdf.h"
#include "materials/bxdfs/dielectric_bxdf.h"
#include "materials/bxdfs/diffuse_bxdf.h"
#include "materials/bxdfs/diffuse_transmission_bxdf.h"
#include "materials/fresnel.h"

namespace bendrt {

static std::string Str(const SampledSpectrum &c) {
    std::ostringstream s;
    s << "[" << c[0] << " " << c[1] << " " << c[2] << " " << c[3] << "]";
    return s.str();
}

std::string DiffuseBxDF::ToString() const { return "DiffuseBxDF R=" + Str(R_); }
std::string DiffuseTransmissionBxDF::ToString() const {
    return "DiffuseTransmissionBxDF R=" + Str(R_) + " T=" + Str(T_);
}

// --- conductor ---------------------------------------------------------------------------
SampledSpectrum ConductorBxDF::Eval(const Vector3f &wo, const Vector3f &wi, TransportMode) const {
    if (!SameHemisphere(wo, wi) || distrib_.EffectivelySmooth()) return SampledSpectrum(0.f);
    float cosO = AbsCosTheta(wo), cosI = AbsCosTheta(wi);
    if (cosI == 0 || cosO == 0) return SampledSpectrum(0.f);
    Vector3f wm = wi + wo;
    if (LengthSquared(wm) == 0) return SampledSpectrum(0.f);
    wm = Normalize(wm);
    SampledSpectrum F = FrComplex(AbsDot(wo, wm), eta_, k_);
    return F * (distrib_.D(wm) * distrib_.G(wo, wi) / (4 * cosI * cosO));
}

std::optional<BSDFSample> ConductorBxDF::Sample(const Vector3f &wo, float, const Point2f &u, TransportMode,
                                                ReflTrans lobes) const {
    if (!Has(lobes, ReflTrans::Reflection)) return std::nullopt;
    if (distrib_.EffectivelySmooth()) {
        Vector3f wi(-wo.x, -wo.y, wo.z);
        SampledSpectrum f = FrComplex(AbsCosTheta(wi), eta_, k_) / AbsCosTheta(wi);
        return BSDFSample{f, wi, 1, true};
    }
    if (wo.z == 0) return std::nullopt;
    Vector3f wm = distrib_.Sample_wm(wo, u);
    Vector3f wi = Reflect(wo, wm);
    if (!SameHemisphere(wo, wi)) return std::nullopt;
    float pdf = distrib_.PDF(wo, wm) / (4 * AbsDot(wo, wm));
    float cosO = AbsCosTheta(wo), cosI = AbsCosTheta(wi);
    if (cosI == 0 || cosO == 0) return std::nullopt;
    SampledSpectrum F = FrComplex(AbsDot(wo, wm), eta_, k_);
    SampledSpectrum f = F * (distrib_.D(wm) * distrib_.G(wo, wi) / (4 * cosI * cosO));
    return BSDFSample{f, wi, pdf};
}

float ConductorBxDF::Pdf(const Vector3f &wo, const Vector3f &wi, TransportMode, ReflTrans lobes) const {
    if (!Has(lobes, ReflTrans::Reflection)) return 0;
    if (!SameHemisphere(wo, wi) || distrib_.EffectivelySmooth()) return 0;
    Vector3f wm = wo + wi;
    if (LengthSquared(wm) == 0) return 0;
    wm = FaceForward(Normalize(wm), Vector3f(0, 0, 1));
    return distrib_.PDF(wo, wm) / (4 * AbsDot(wo, wm));
}

std::string ConductorBxDF::ToString() const {
    std::ostringstream s;
    s << "ConductorBxDF alpha=(" << distrib_.alphaX() << "," << distrib_.alphaY() << ") eta=" << Str(eta_)
      << " k=" << Str(k_);
    return s.str();
}

// --- dielectric --------------------------------------------------------------------------
// The probabilities of choosing reflection (R) and transmission (T), restricted to `lobes`.
static bool LobeProbabilities(float R, ReflTrans lobes, float *pr, float *pt) {
    *pr = Has(lobes, ReflTrans::Reflection) ? R : 0.f;
    *pt = Has(lobes, ReflTrans::Transmission) ? 1 - R : 0.f;
    return *pr > 0 || *pt > 0;
}

std::optional<BSDFSample> DielectricBxDF::Sample(const Vector3f &wo, float uc, const Point2f &u, TransportMode mode,
                                                 ReflTrans lobes) const {
    float pr, pt;
    if (eta_ == 1 || distrib_.EffectivelySmooth()) {
        float R = FrDielectric(CosTheta(wo), eta_), T = 1 - R;
        if (!LobeProbabilities(R, lobes, &pr, &pt)) return std::nullopt;
        if (uc < pr / (pr + pt)) {
            Vector3f wi(-wo.x, -wo.y, wo.z);
            return BSDFSample{SampledSpectrum(R / AbsCosTheta(wi)), wi, pr / (pr + pt), true, false};
        }
        Vector3f wi;
        float etap;
        if (!Refract(wo, Normal3f(0, 0, 1), eta_, &etap, &wi)) return std::nullopt;
        float ft = T / AbsCosTheta(wi);
        if (mode == TransportMode::Radiance) ft /= Sqr(etap);
        return BSDFSample{SampledSpectrum(ft), wi, pt / (pr + pt), true, true, etap};
    }
    Vector3f wm = distrib_.Sample_wm(wo, u);
    float R = FrDielectric(Dot(wo, wm), eta_), T = 1 - R;
    if (!LobeProbabilities(R, lobes, &pr, &pt)) return std::nullopt;
    if (uc < pr / (pr + pt)) {
        Vector3f wi = Reflect(wo, wm);
        if (!SameHemisphere(wo, wi)) return std::nullopt;
        float pdf = distrib_.PDF(wo, wm) / (4 * AbsDot(wo, wm)) * pr / (pr + pt);
        float f = distrib_.D(wm) * distrib_.G(wo, wi) * R / std::abs(4 * CosTheta(wi) * CosTheta(wo));
        return BSDFSample{SampledSpectrum(f), wi, pdf};
    }
    float etap;
    Vector3f wi;
    if (!Refract(wo, wm, eta_, &etap, &wi) || SameHemisphere(wo, wi) || wi.z == 0) return std::nullopt;
    float denom = Sqr(Dot(wi, wm) + Dot(wo, wm) / etap);
    float dwm_dwi = AbsDot(wi, wm) / denom;
    float pdf = distrib_.PDF(wo, wm) * dwm_dwi * pt / (pr + pt);
    float ft = T * distrib_.D(wm) * distrib_.G(wo, wi) *
               std::abs(Dot(wi, wm) * Dot(wo, wm) / (CosTheta(wi) * CosTheta(wo) * denom));
    if (mode == TransportMode::Radiance) ft /= Sqr(etap);
    return BSDFSample{SampledSpectrum(ft), wi, pdf, false, true, etap};
}

// The generalized half vector for wo, wi, or nullopt when the pair cannot come from a
// front-facing microfacet. *reflect and *etap describe the configuration.
static std::optional<Vector3f> HalfVector(const Vector3f &wo, const Vector3f &wi, float eta,
                                          bool *reflect, float *etap) {
    float cosO = CosTheta(wo), cosI = CosTheta(wi);
    *reflect = cosI * cosO > 0;
    *etap = 1;
    if (!*reflect) *etap = cosO > 0 ? eta : 1 / eta;
    Vector3f wm = wi * *etap + wo;
    if (cosI == 0 || cosO == 0 || LengthSquared(wm) == 0) return std::nullopt;
    wm = FaceForward(Normalize(wm), Vector3f(0, 0, 1));
    if (Dot(wm, wi) * cosI < 0 || Dot(wm, wo) * cosO < 0) return std::nullopt;
    return wm;
}

SampledSpectrum DielectricBxDF::Eval(const Vector3f &wo, const Vector3f &wi, TransportMode mode) const {
    if (eta_ == 1 || distrib_.EffectivelySmooth()) return SampledSpectrum(0.f);
    bool reflect;
    float etap;
    auto wmo = HalfVector(wo, wi, eta_, &reflect, &etap);
    if (!wmo) return SampledSpectrum(0.f);
    Vector3f wm = *wmo;
    float F = FrDielectric(Dot(wo, wm), eta_);
    if (reflect)
        return SampledSpectrum(distrib_.D(wm) * distrib_.G(wo, wi) * F / std::abs(4 * CosTheta(wi) * CosTheta(wo)));
    float denom = Sqr(Dot(wi, wm) + Dot(wo, wm) / etap) * CosTheta(wi) * CosTheta(wo);
    float ft = distrib_.D(wm) * (1 - F) * distrib_.G(wo, wi) * std::abs(Dot(wi, wm) * Dot(wo, wm) / denom);
    if (mode == TransportMode::Radiance) ft /= Sqr(etap);
    return SampledSpectrum(ft);
}

float DielectricBxDF::Pdf(const Vector3f &wo, const Vector3f &wi, TransportMode, ReflTrans lobes) const {
    if (eta_ == 1 || distrib_.EffectivelySmooth()) return 0;
    bool reflect;
    float etap;
    auto wmo = HalfVector(wo, wi, eta_, &reflect, &etap);
    if (!wmo) return 0;
    Vector3f wm = *wmo;
    float pr, pt;
    if (!LobeProbabilities(FrDielectric(Dot(wo, wm), eta_), lobes, &pr, &pt)) return 0;
    if (reflect) return distrib_.PDF(wo, wm) / (4 * AbsDot(wo, wm)) * pr / (pr + pt);
    float denom = Sqr(Dot(wi, wm) + Dot(wo, wm) / etap);
    float dwm_dwi = AbsDot(wi, wm) / denom;
    return distrib_.PDF(wo, wm) * dwm_dwi * pt / (pr + pt);
}

std::string DielectricBxDF::ToString() const {
    std::ostringstream s;
    s << "DielectricBxDF eta=" << eta_ << " alpha=(" << distrib_.alphaX() << "," << distrib_.alphaY() << ")";
    return s.str();
}

}  // namespace bendrt
