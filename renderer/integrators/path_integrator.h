// Unidirectional path tracing with next-event estimation and multiple importance sampling
// (power heuristic), following pbrt-v4's PathIntegrator: maxdepth bounds the number of
// scattering vertices, emission found by BSDF sampling is MIS-weighted against light
// sampling, Russian roulette after depth 1 on beta * etaScale.
#pragma once
#include <cstdint>

#include "core/scratch_buffer.h"
#include "renderer/render/render_scene.h"

namespace bendrt {

struct RayCounter {
    uint64_t closest = 0, shadow = 0;
};

// Radiance along `ray` at the wavelengths `lambda` (spectral transport, pbrt-v4's
// SampledSpectrum; the RGB basis works too); consumes sampler dimensions in a fixed order per
// vertex. A dispersive interface terminates the secondary wavelengths in `lambda`, which the
// caller must then use to weight the result (the film's sensor divides by lambda.PDF()).
// `differentials`: the camera ray's (Camera::GenerateDifferentials), for the first hit's
// footprint; later hits, or all without them, approximate it from the camera as pbrt-v4 does.
SampledSpectrum PathLi(const RenderScene &scene, Ray ray, SampledWavelengths &lambda, Sampler &sampler,
                       ScratchBuffer &scratch, RayCounter &counter, const RayDifferentials *differentials = nullptr);

}  // namespace bendrt
