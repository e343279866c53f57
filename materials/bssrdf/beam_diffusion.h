// The tabulated scattering profile of a homogeneous, semi-infinite medium under a smooth
// dielectric boundary (pbrt-v4's BSSRDFTable): photon beam diffusion (Habel et al. 2013) for the
// multiple scattering, the exact single-scattering term, at 100 single-scattering albedos and 64
// optical radii, with each row's integral (its effective albedo) and CDF for sampling.
#pragma once
#include <vector>

#include "core/sampled_spectrum.h"

namespace bendrt {

// The first and second moments of the dielectric Fresnel reflectance (d'Eon & Irving's fits).
float FresnelMoment1(float eta);
float FresnelMoment2(float eta);

// Radial exitance at distance r from a unit beam entering a medium of coefficients sigma_s,
// sigma_a (g: Henyey-Greenstein asymmetry, eta: the boundary's relative IOR): the multiple-
// scattering (photon beam diffusion) and single-scattering parts.
float BeamDiffusionMS(float sigma_s, float sigma_a, float g, float eta, float r);
float BeamDiffusionSS(float sigma_s, float sigma_a, float g, float eta, float r);

struct BSSRDFTable {
    std::vector<float> rhoSamples, radiusSamples;  // albedos, optical radii
    std::vector<float> profile;                    // [rho][radius]: 2 pi r (SS + MS)
    std::vector<float> rhoEff;                     // each row's integral over r
    std::vector<float> profileCDF;                 // [rho][radius]
    float Profile(int rho, int radius) const { return profile[size_t(rho) * radiusSamples.size() + size_t(radius)]; }
};

// pbrt-v4's ComputeBeamDiffusionBSSRDF: the table for asymmetry g and IOR eta.
BSSRDFTable ComputeBeamDiffusionBSSRDF(float g, float eta, int nRho = 100, int nRadius = 64);

// The scattering coefficients whose effective albedo is rhoEff at mean free path mfp (pbrt-v4's
// SubsurfaceFromDiffuse: the table's albedo inverted per wavelength).
void SubsurfaceFromDiffuse(const BSSRDFTable &t, const SampledSpectrum &rhoEff, const SampledSpectrum &mfp,
                           SampledSpectrum *sigma_a, SampledSpectrum *sigma_s);

}  // namespace bendrt
