// G-buffer AOVs, as pbrt-v4's `Film "gbuffer"` writes them beside the RGB image, plus ours.
// Each pixel's values come from the camera ray through its centre (lens centre), not averaged
// over the pixel's samples as pbrt-v4 does: a material id or a footprint has no meaningful
// average, and compare needs them exact. Channels (0 where the ray escapes):
//   P.X P.Y P.Z      render-space position          Ng.X Ng.Y Ng.Z  geometric normal
//   Ns.X Ns.Y Ns.Z   shading normal (after normal maps)               u v  surface uv
//   albedo.R/G/B     directional albedo of the BSDF towards the camera (64 stratified samples)
//   Z                camera-space depth (along the view axis)
//   cosView          |n_s · v|: 1 facing the camera, 0 at grazing
//   materialId       RenderScene::MaterialId (0: no surface); labels in the EXR metadata
//   footprint.world  sqrt of the pixel's area on the surface (scene units), from the ray
//                    differentials of the neighbouring pixel centres on the tangent plane
//   footprint.uv     sqrt of the pixel's area in uv, from the uv of the neighbouring pixels'
//                    hits on the same material (central differences; one-sided at edges)
//   footprint.mm     mm per pixel on a measured texture with a uv mapping:
//                    footprint.uv * sqrt(su sv W H) * mmPerTexel; 0 elsewhere
#pragma once
#include <string>
#include <vector>

#include "renderer/film/film.h"
#include "renderer/render/render_scene.h"

namespace bendrt {

struct GBuffer {
    PixelBounds bounds;
    std::vector<std::string> names;
    std::vector<std::vector<float>> planes;  // one per name, row-major over bounds
    const std::vector<float> &Plane(const std::string &name) const;
    float At(const std::string &name, int x, int y) const {  // absolute pixel coordinates
        return Plane(name)[size_t(y - bounds.y0) * bounds.Width() + (x - bounds.x0)];
    }
};

GBuffer ComputeGBuffer(const RenderScene &scene, const PixelBounds &bounds, int threads);

}  // namespace bendrt
