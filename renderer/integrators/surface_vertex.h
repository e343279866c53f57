// What both path integrators do at a surface hit before scattering: the material's BxDF,
// evaluated with the pixel footprint, as pbrt-v4's SurfaceInteraction::GetBSDF does.
#pragma once
#include "core/scratch_buffer.h"
#include "materials/material.h"
#include "renderer/cameras/camera.h"
#include "renderer/render/render_scene.h"

namespace bendrt {

// The BxDF at `si` (allocated in scratch), nullptr where there is no surface (the "interface"
// material, or no material), with its evaluation context in *ctx. The footprint is the camera
// ray's differentials met with the tangent plane at the first hit (*differentials, which this
// consumes: set to nullptr) and the camera's approximation after (pbrt-v4 keeps differentials
// through specular bounces, bendrt does not). A dispersive material may terminate the secondary
// wavelengths in `lambda`. `regularize`: widen near-specular lobes (the Integrator's "regularize"
// once the path has bounced off a non-specular surface).
const BxDF *SurfaceBxDF(const RenderScene &scene, const SurfaceInteraction &si, SampledWavelengths &lambda, int spp,
                        const RayDifferentials *&differentials, ScratchBuffer &scratch, MaterialEvalContext *ctx,
                        bool regularize = false);

}  // namespace bendrt
