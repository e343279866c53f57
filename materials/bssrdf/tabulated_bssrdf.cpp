#include "materials/bssrdf/tabulated_bssrdf.h"

#include <cmath>

#include "core/catmull_rom.h"
#include "core/sampling.h"
#include "materials/fresnel.h"

namespace bendrt {

SampledSpectrum NormalizedFresnelBxDF::Eval(const Vector3f &wo, const Vector3f &wi, TransportMode mode) const {
    if (!SameHemisphere(wo, wi)) return SampledSpectrum(0.f);
    const float c = 1 - 2 * FresnelMoment1(1 / eta_);
    float f = (1 - FrDielectric(CosTheta(wi), eta_)) / (c * Pi);
    if (mode == TransportMode::Radiance) f *= eta_ * eta_;
    return SampledSpectrum(f);
}

std::optional<BSDFSample> NormalizedFresnelBxDF::Sample(const Vector3f &wo, float, const Point2f &u, TransportMode mode,
                                                        ReflTrans lobes) const {
    if (!Has(lobes, ReflTrans::Reflection)) return std::nullopt;
    Vector3f wi = SampleCosineHemisphere(u);
    if (wo.z < 0) wi.z = -wi.z;
    const float pdf = Pdf(wo, wi, mode, lobes);
    if (pdf == 0) return std::nullopt;
    return BSDFSample{Eval(wo, wi, mode), wi, pdf};
}

float NormalizedFresnelBxDF::Pdf(const Vector3f &wo, const Vector3f &wi, TransportMode, ReflTrans lobes) const {
    if (!Has(lobes, ReflTrans::Reflection)) return 0;
    return SameHemisphere(wo, wi) ? AbsCosTheta(wi) * InvPi : 0;
}

TabulatedBSSRDF::TabulatedBSSRDF(const Point3f &po, const Normal3f &ns, float eta, const SampledSpectrum &sigma_a,
                                 const SampledSpectrum &sigma_s, const BSSRDFTable *table)
    : po_(po), ns_(ns), eta_(eta), sigma_t_(sigma_a + sigma_s), rho_(sigma_s / (sigma_a + sigma_s)), table_(table) {}

std::optional<float> TabulatedBSSRDF::Profile(int i, float r, float *rhoEff) const {
    const float rOptical = r * sigma_t_[i];
    int rhoOffset, radiusOffset;
    float rhoWeights[4], radiusWeights[4];
    if (!CatmullRomWeights(table_->rhoSamples, rho_[i], &rhoOffset, rhoWeights) ||
        !CatmullRomWeights(table_->radiusSamples, rOptical, &radiusOffset, radiusWeights))
        return std::nullopt;
    float sr = 0;
    *rhoEff = 0;
    for (int j = 0; j < 4; ++j) {
        if (rhoWeights[j] == 0) continue;
        *rhoEff += table_->rhoEff[size_t(rhoOffset + j)] * rhoWeights[j];
        for (int k = 0; k < 4; ++k)
            if (radiusWeights[k] != 0) sr += table_->Profile(rhoOffset + j, radiusOffset + k) * rhoWeights[j] * radiusWeights[k];
    }
    // The table holds 2 pi r Sr (the radial density): undo the 2 pi r; then optical units to
    // scene units.
    if (rOptical != 0) sr /= 2 * Pi * rOptical;
    return sr * sigma_t_[i] * sigma_t_[i];
}

SampledSpectrum TabulatedBSSRDF::Sr(float r) const {
    SampledSpectrum out(0.f);
    float rhoEff;
    for (int i = 0; i < kSpectrumSamples; ++i)
        if (auto sr = Profile(i, r, &rhoEff)) out[i] = *sr;
    return ClampZero(out);
}

std::optional<float> TabulatedBSSRDF::SampleSr(float u, int hero) const {
    if (sigma_t_[hero] == 0) return std::nullopt;
    return SampleCatmullRom2D(table_->rhoSamples, table_->radiusSamples, table_->profile, table_->profileCDF, rho_[hero], u) /
           sigma_t_[hero];
}

SampledSpectrum TabulatedBSSRDF::PdfSr(float r) const {
    SampledSpectrum pdf(0.f);
    float rhoEff;
    for (int i = 0; i < kSpectrumSamples; ++i)
        if (auto sr = Profile(i, r, &rhoEff)) pdf[i] = *sr / rhoEff;
    return ClampZero(pdf);
}

std::optional<BSSRDFProbeSegment> TabulatedBSSRDF::SampleSp(float u1, const Point2f &u2, int hero) const {
    // The projection axis: the normal half the time, each tangent a quarter.
    Frame f = Frame::FromZ(ns_);
    if (u1 < 0.25f) f = Frame(f.y, f.z, f.x);       // probe along the tangent x
    else if (u1 < 0.5f) f = Frame(f.z, f.x, f.y);   // along the tangent y
    const std::optional<float> r = SampleSr(u2.x, hero);
    if (!r) return std::nullopt;
    const float phi = 2 * Pi * u2.y;
    const std::optional<float> rMax = SampleSr(0.999f, hero);
    if (!rMax || *r >= *rMax) return std::nullopt;
    const float l = 2 * std::sqrt(*rMax * *rMax - *r * *r);
    const Point3f start = po_ + (f.x * std::cos(phi) + f.y * std::sin(phi)) * *r - f.z * (l / 2);
    return BSSRDFProbeSegment{start, start + f.z * l};
}

SampledSpectrum TabulatedBSSRDF::PdfSp(const Point3f &pi, const Normal3f &ni) const {
    const Frame f = Frame::FromZ(ns_);
    const Vector3f d = f.ToLocal(pi - po_), n = f.ToLocal(ni);
    // The radius each axis's projection sees, and the share of samples along it.
    const float rProj[3] = {std::sqrt(d.y * d.y + d.z * d.z), std::sqrt(d.z * d.z + d.x * d.x), std::sqrt(d.x * d.x + d.y * d.y)};
    const float axisProb[3] = {.25f, .25f, .5f};
    SampledSpectrum pdf(0.f);
    for (int axis = 0; axis < 3; ++axis) pdf += PdfSr(rProj[axis]) * (std::abs(n[axis]) * axisProb[axis]);
    return pdf;
}

}  // namespace bendrt
