// The parameters every microfacet interface reads the same way (dielectric, conductor and the
// coated materials' interfaces): a scalar IOR and the roughness triple. `prefix` is "" or
// pbrt-v4's "interface." / "conductor.".
#pragma once
#include <memory>
#include <string>

#include "core/spectra.h"
#include "materials/bxdfs/layered_bxdf.h"
#include "materials/material.h"
#include "materials/microfacet.h"
#include "materials/textures/texture.h"

namespace bendrt {

// "float NAME" or a spectrum (rgb, named, blackbody…) averaged: no dispersion. Must be positive.
float GetScalarIOR(const ParameterDictionary &params, const std::string &name, float def);

// An IOR that varies with wavelength ("spectrum NAME" not constant): refraction through it
// disperses, so the path keeps its hero wavelength only. nullptr for a constant IOR.
std::shared_ptr<const Spectrum> GetDispersiveIOR(const ParameterDictionary &params, const std::string &name);
// The IOR at the path's wavelengths: `spectral`'s at the hero wavelength (terminating the
// others in ctx.lambda), else `eta`.
float IORAt(float eta, const Spectrum *spectral, SampledWavelengths &lambda);

struct MicrofacetRoughness {
    std::shared_ptr<const Texture> u, v;  // along dP/du and the bitangent
    bool remap = true;                    // alpha = sqrt(roughness), as pbrt-v4
    // At a shading point; regularized where the path asks for it (MaterialEvalContext::regularize).
    TrowbridgeReitzDistribution Evaluate(const MaterialEvalContext &ctx) const;
    std::string ToString() const;
};

// PREFIXroughness (default 0) sets both PREFIXuroughness and PREFIXvroughness;
// "remaproughness" is shared by all prefixes.
MicrofacetRoughness GetMicrofacetRoughness(const ParameterDictionary &params, const std::string &prefix,
                                           const NamedTextures &textures);

// A conductor's complex IOR: PREFIXeta and PREFIXk (default copper), or instead "reflectance",
// the colour at normal incidence (eta = 1, k fitted).
struct ConductorSpectra {
    std::shared_ptr<const Texture> eta, k, reflectance;
    void Evaluate(const TextureEvalContext &ctx, const SampledWavelengths &lambda, SampledSpectrum *eta,
                  SampledSpectrum *k) const;
    std::string ToString() const;
};
struct MaterialCreateContext;
ConductorSpectra GetConductorSpectra(const MaterialCreateContext &ctx, const std::string &prefix);

// The slab of coateddiffuse / coatedconductor: "thickness" (0.01), "albedo" (0: no
// scattering), "g" (0), "maxdepth" (10), "nsamples" (1).
struct CoatingSlab {
    std::shared_ptr<const Texture> thickness, albedo, g;
    int maxDepth = 10, nSamples = 1;
    LayerSlab Evaluate(const TextureEvalContext &ctx, const SampledWavelengths &lambda) const;
    std::string ToString() const;
};
CoatingSlab GetCoatingSlab(const MaterialCreateContext &ctx);

}  // namespace bendrt
