#include "renderer/integrators/integrator.h"

#include "renderer/integrators/path_integrator.h"
#include "renderer/integrators/volpath_integrator.h"

namespace bendrt {

namespace {
const char kPathDoc[] = R"(### integrator `path`
pbrt-v4's path tracer: next-event estimation and BSDF sampling combined by the power heuristic,
Russian roulette after depth 1. Participating media are ignored (rays pass through them), as
pbrt-v4's `path` ignores them; "interface" surfaces block shadow rays.
)";
const char kVolPathDoc[] = R"(### integrator `volpath`
pbrt-v4's volumetric path tracer, its default: delta tracking through media against majorants,
ratio tracking for shadow rays (which pass "interface" surfaces), spectral MIS over the path's
wavelengths for chromatic media, the balance heuristic between light and BSDF/phase sampling.
)";
const IntegratorType kIntegrators[] = {
    {"path", [](const RenderScene &s, Ray r, SampledWavelengths &l, Sampler &sa, ScratchBuffer &b, RayCounter &c,
                const RayDifferentials *d) { return PathLi(s, r, l, sa, b, c, d); },
     kPathDoc},
    {"volpath", [](const RenderScene &s, Ray r, SampledWavelengths &l, Sampler &sa, ScratchBuffer &b, RayCounter &c,
                   const RayDifferentials *d) { return VolPathLi(s, r, l, sa, b, c, d); },
     kVolPathDoc},
};
}  // namespace

const Registry<IntegratorType> &IntegratorRegistry() {
    static const Registry<IntegratorType> r(kIntegrators, "integrator type");
    return r;
}

}  // namespace bendrt
