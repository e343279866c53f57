// Two BxDF interfaces with a homogeneous slab between them (pbrt-v4's LayeredBxDF, after
// Guo et al. 2018): f, Sample_f and PDF are Monte Carlo estimates of a random walk between the
// top interface (z = thickness) and the bottom one (z = 0), through a medium of unit extinction,
// single-scattering `albedo` (black: no scattering, only attenuation) and Henyey-Greenstein
// asymmetry g. f() averages `nSamples` walks with next-event estimation at each interface
// (MIS-weighted); Sample_f returns one walk's throughput products with pdfIsProportional;
// PDF() is pbrt-v4's estimate mixed with 10 % uniform density, for MIS only. Every estimate is
// seeded by a hash of its arguments, so f and PDF are deterministic functions.
// Two-sided (as coateddiffuse and coatedconductor use it): a wo below the surface is mirrored.
#pragma once
#include "materials/bxdf.h"

namespace bendrt {

struct LayerSlab {
    float thickness = 0.01f;
    SampledSpectrum albedo{0.f};
    float g = 0;
    int maxDepth = 10;
    int nSamples = 1;
};

class LayeredBxDF : public BxDF {
  public:
    // `top` and `bottom` must outlive this (they live in the same scratch buffer).
    LayeredBxDF(const BxDF *top, const BxDF *bottom, const LayerSlab &slab, bool twoSided = true);
    bool IsSpecular() const override { return false; }
    std::string ToString() const override;

  private:
    SampledSpectrum Eval(const Vector3f &wo, const Vector3f &wi, TransportMode mode) const override;
    std::optional<BSDFSample> Sample(const Vector3f &wo, float uc, const Point2f &u, TransportMode mode,
                                     ReflTrans lobes) const override;
    float Pdf(const Vector3f &wo, const Vector3f &wi, TransportMode mode, ReflTrans lobes) const override;

    const BxDF *top_, *bottom_;
    LayerSlab slab_;
    bool twoSided_;
};

}  // namespace bendrt
