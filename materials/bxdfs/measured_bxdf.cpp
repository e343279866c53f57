#include "materials/bxdfs/measured_bxdf.h"

namespace bendrt {

RGB MeasuredBxDF::Reflectance(Point2f s, std::span<const float> params) const {
    RGB r;
    for (int c = 0; c < 3; ++c) r[c] = std::max(0.f, brdf_->rgb[c].Evaluate(s, params));
    return r;
}

Point2f MeasuredBxDF::NormalToUnit(const Vector3f &wm, float phiO) const {
    // theta by atan2, not acos: near the pole acos(z) loses the digits that the Jacobian
    // u_theta sin(theta) ~ theta^1.5, and with it the pdf, depends on.
    float phiM = std::atan2(wm.y, wm.x), thetaM = std::atan2(std::sqrt(wm.x * wm.x + wm.y * wm.y), wm.z);
    float v = PhiToU(brdf_->isotropic ? phiM - phiO : phiM);
    return Point2f(ThetaToU(thetaM), v - std::floor(v));
}

std::optional<MeasuredBxDF::HalfVector> MeasuredBxDF::Locate(const Vector3f &woIn, const Vector3f &wiIn) const {
    if (!SameHemisphere(woIn, wiIn)) return std::nullopt;
    HalfVector h;
    h.wo = woIn.z < 0 ? -woIn : woIn;
    h.wi = woIn.z < 0 ? -wiIn : wiIn;
    h.wm = h.wo + h.wi;
    if (LengthSquared(h.wm) == 0) return std::nullopt;
    h.wm = Normalize(h.wm);
    h.params[0] = std::atan2(h.wo.y, h.wo.x);
    h.params[1] = SphericalTheta(h.wo);
    h.um = NormalToUnit(h.wm, h.params[0]);
    h.sample = brdf_->vndf.Invert(h.um, h.params);
    return h;
}

SampledSpectrum MeasuredBxDF::Eval(const Vector3f &woIn, const Vector3f &wiIn, TransportMode) const {
    auto h = Locate(woIn, wiIn);
    if (!h) return SampledSpectrum(0.f);
    float denom = 4 * brdf_->sigma.Evaluate(Point2f(ThetaToU(h->params[1]), PhiToU(h->params[0]))) * AbsCosTheta(h->wi);
    if (!(denom > 0)) return SampledSpectrum(0.f);
    return LiftRGB(Reflectance(h->sample.p, h->params) * (brdf_->ndf.Evaluate(h->um) / denom), SpectrumKind::Unbounded,
                   lambda_);
}

std::optional<BSDFSample> MeasuredBxDF::Sample(const Vector3f &woIn, float, const Point2f &u, TransportMode,
                                               ReflTrans lobes) const {
    if (!Has(lobes, ReflTrans::Reflection) || woIn.z == 0) return std::nullopt;
    bool flip = woIn.z < 0;
    Vector3f wo = flip ? -woIn : woIn;
    float thetaO = SphericalTheta(wo), phiO = std::atan2(wo.y, wo.x);
    const float params[2] = {phiO, thetaO};
    auto lum = brdf_->luminance.Sample(Point2f(u.y, u.x), params);
    auto vn = brdf_->vndf.Sample(lum.p, params);
    Point2f um = vn.p;
    float thetaM = UToTheta(um.x), phiM = UToPhi(um.y) + (brdf_->isotropic ? phiO : 0.f);
    float sinM = std::sin(thetaM);
    Vector3f wm = SphericalDirection(sinM, std::cos(thetaM), phiM);
    Vector3f wi = Reflect(wo, wm);
    if (wi.z <= 0) return std::nullopt;
    float denom = 4 * brdf_->sigma.Evaluate(Point2f(ThetaToU(thetaO), PhiToU(phiO))) * wi.z;
    float jacobian = 4 * Dot(wo, wm) * DirectionJacobian(um.x, sinM);
    float pdf = vn.pdf * lum.pdf / jacobian;
    if (!(denom > 0) || !(pdf > 0)) return std::nullopt;
    RGB f = Reflectance(lum.p, params) * (brdf_->ndf.Evaluate(um) / denom);
    return BSDFSample{LiftRGB(f, SpectrumKind::Unbounded, lambda_), flip ? -wi : wi, pdf};
}

float MeasuredBxDF::Pdf(const Vector3f &woIn, const Vector3f &wiIn, TransportMode, ReflTrans lobes) const {
    if (!Has(lobes, ReflTrans::Reflection)) return 0;
    auto h = Locate(woIn, wiIn);
    if (!h) return 0;
    float sinM = std::sqrt(h->wm.x * h->wm.x + h->wm.y * h->wm.y);
    float jacobian = 4 * Dot(h->wo, h->wm) * DirectionJacobian(h->um.x, sinM);
    return h->sample.pdf * brdf_->luminance.Evaluate(h->sample.p, h->params) / jacobian;
}

}  // namespace bendrt
