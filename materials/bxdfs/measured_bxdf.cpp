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

RGB MeasuredBxDF::Eval(const Vector3f &woIn, const Vector3f &wiIn, TransportMode) const {
    if (!SameHemisphere(woIn, wiIn)) return RGB(0.f);
    Vector3f wo = woIn.z < 0 ? -woIn : woIn, wi = woIn.z < 0 ? -wiIn : wiIn;
    Vector3f wm = wo + wi;
    if (LengthSquared(wm) == 0) return RGB(0.f);
    wm = Normalize(wm);
    float thetaO = SphericalTheta(wo), phiO = std::atan2(wo.y, wo.x);
    const float params[2] = {phiO, thetaO};
    Point2f um = NormalToUnit(wm, phiO);
    Point2f s = brdf_->vndf.Invert(um, params).p;
    float denom = 4 * brdf_->sigma.Evaluate(Point2f(ThetaToU(thetaO), PhiToU(phiO))) * AbsCosTheta(wi);
    if (!(denom > 0)) return RGB(0.f);
    return Reflectance(s, params) * (brdf_->ndf.Evaluate(um) / denom);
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
    return BSDFSample{f, flip ? -wi : wi, pdf};
}

float MeasuredBxDF::Pdf(const Vector3f &woIn, const Vector3f &wiIn, TransportMode, ReflTrans lobes) const {
    if (!Has(lobes, ReflTrans::Reflection) || !SameHemisphere(woIn, wiIn)) return 0;
    Vector3f wo = woIn.z < 0 ? -woIn : woIn, wi = woIn.z < 0 ? -wiIn : wiIn;
    Vector3f wm = wo + wi;
    if (LengthSquared(wm) == 0) return 0;
    wm = Normalize(wm);
    float thetaO = SphericalTheta(wo), phiO = std::atan2(wo.y, wo.x);
    const float params[2] = {phiO, thetaO};
    Point2f um = NormalToUnit(wm, phiO);
    auto inv = brdf_->vndf.Invert(um, params);
    float sinM = std::sqrt(wm.x * wm.x + wm.y * wm.y);
    float jacobian = 4 * Dot(wo, wm) * DirectionJacobian(um.x, sinM);
    return inv.pdf * brdf_->luminance.Evaluate(inv.p, params) / jacobian;
}

}  // namespace bendrt
