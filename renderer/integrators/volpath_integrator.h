// pbrt-v4's VolPathIntegrator: path tracing through participating media by delta tracking
// against each medium's majorants, with null-collision ratio tracking for shadow rays, and
// spectral MIS (Miller et al. 2019's r_u / r_l ratios) so that chromatic media are sampled by
// every wavelength of the path, not only the hero's. Surfaces, lights and emission are as in
// PathLi, but multiple importance sampling uses the balance heuristic (the ratios' sum), as
// pbrt-v4's volpath does. Shapes with the "interface" material only bound media: paths and
// shadow rays pass through them.
#pragma once
#include "renderer/integrators/integrator.h"
#include "renderer/render/render_scene.h"

namespace bendrt {

SampledSpectrum VolPathLi(const RenderScene &scene, Ray ray, SampledWavelengths &lambda, Sampler &sampler,
                          ScratchBuffer &scratch, RayCounter &counter, const RayDifferentials *differentials = nullptr);

}  // namespace bendrt
