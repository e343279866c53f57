// pbrt-v4's TabulatedBSSRDF: a separable BSSRDF whose radial profile Sr comes from a
// BSSRDFTable (beam_diffusion.h) scaled to the medium's sigma_t, with pbrt-v4's probe-segment
// sampling: a radius from the hero wavelength's profile, an axis of the local frame (the normal
// half the time, each tangent a quarter), and a segment through the surface along it that the
// integrator intersects with the scene. The exit direction's factor is NormalizedFresnelBxDF.
#pragma once
#include <optional>

#include "core/vecmath.h"
#include "materials/bssrdf/beam_diffusion.h"
#include "materials/bxdf.h"

namespace bendrt {

// The exit's directional factor (1 - Fr(cos theta_i)) / (c pi), normalised so that it integrates
// to 1 against cos theta over the hemisphere; eta^2 for radiance (the light leaves the denser
// medium). Cosine-sampled.
class NormalizedFresnelBxDF final : public BxDF {
  public:
    explicit NormalizedFresnelBxDF(float eta) : eta_(eta) {}
    std::string ToString() const override { return "normalized fresnel"; }

  private:
    SampledSpectrum Eval(const Vector3f &wo, const Vector3f &wi, TransportMode mode) const override;
    std::optional<BSDFSample> Sample(const Vector3f &wo, float uc, const Point2f &u, TransportMode mode,
                                     ReflTrans lobes) const override;
    float Pdf(const Vector3f &wo, const Vector3f &wi, TransportMode mode, ReflTrans lobes) const override;
    float eta_;
};

struct BSSRDFProbeSegment {
    Point3f p0, p1;
};

class TabulatedBSSRDF {
  public:
    // po: the entry point, ns its shading normal; `table` must outlive this.
    TabulatedBSSRDF(const Point3f &po, const Normal3f &ns, float eta, const SampledSpectrum &sigma_a,
                    const SampledSpectrum &sigma_s, const BSSRDFTable *table);

    // The spatial profile from po to pi (per unit area, per wavelength).
    SampledSpectrum Sp(const Point3f &pi) const { return Sr(Distance(po_, pi)); }
    SampledSpectrum Sr(float r) const;
    // A radius distributed as channel `hero`'s profile (nullopt where that channel does not
    // scatter), and the density of r under every channel's profile.
    std::optional<float> SampleSr(float u, int hero) const;
    SampledSpectrum PdfSr(float r) const;
    // The probe segment for samples u1 (the axis), u2 (radius, angle).
    std::optional<BSSRDFProbeSegment> SampleSp(float u1, const Point2f &u2, int hero) const;
    // The density (per unit area, per channel) of finding pi (normal ni) by SampleSp's three axes.
    SampledSpectrum PdfSp(const Point3f &pi, const Normal3f &ni) const;
    float Eta() const { return eta_; }

  private:
    // Channel i's profile at distance r (scene units) and the effective albedo it integrates to;
    // nullopt outside the table.
    std::optional<float> Profile(int i, float r, float *rhoEff) const;
    Point3f po_;
    Normal3f ns_;
    float eta_;
    SampledSpectrum sigma_t_, rho_;
    const BSSRDFTable *table_;
};

}  // namespace bendrt
