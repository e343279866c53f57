// The integrators, one table: `Integrator TYPE` -> the radiance estimator a render loop calls per
// camera sample. pbrt-v4's "path" ignores media; "volpath" (pbrt-v4's default) adds them.
#pragma once
#include <cstdint>

#include "core/registry.h"
#include "core/sampled_spectrum.h"
#include "core/scratch_buffer.h"
#include "renderer/shapes/interaction.h"

namespace bendrt {

class RenderScene;
class Sampler;
struct RayDifferentials;

struct RayCounter {
    uint64_t closest = 0, shadow = 0;
};

// Radiance along `ray` at the wavelengths `lambda`; consumes sampler dimensions in a fixed order
// per vertex. A dispersive interface terminates the secondary wavelengths in `lambda`, which the
// caller must then use to weight the result (the film's sensor divides by lambda.PDF()).
// `differentials`: the camera ray's (Camera::GenerateDifferentials), for the first hit's
// footprint; later hits, or all without them, approximate it from the camera as pbrt-v4 does.
using RadianceEstimator = SampledSpectrum (*)(const RenderScene &scene, Ray ray, SampledWavelengths &lambda,
                                              Sampler &sampler, ScratchBuffer &scratch, RayCounter &counter,
                                              const RayDifferentials *differentials);

struct IntegratorType {
    const char *name;
    RadianceEstimator li;
    const char *doc;
};
const Registry<IntegratorType> &IntegratorRegistry();

}  // namespace bendrt
