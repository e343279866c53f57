// Unidirectional path tracing with next-event estimation and multiple importance sampling
// (power heuristic), following pbrt-v4's PathIntegrator: maxdepth bounds the number of
// scattering vertices, emission found by BSDF sampling is MIS-weighted against light
// sampling, Russian roulette after depth 1 on beta * etaScale. Media are ignored, as pbrt-v4's
// "path" ignores them.
#pragma once
#include "renderer/integrators/integrator.h"
#include "renderer/render/render_scene.h"

namespace bendrt {

SampledSpectrum PathLi(const RenderScene &scene, Ray ray, SampledWavelengths &lambda, Sampler &sampler,
                       ScratchBuffer &scratch, RayCounter &counter, const RayDifferentials *differentials = nullptr);

}  // namespace bendrt
