// Bump and normal mapping for every material (pbrt-v4's "displacement" float texture and
// "normalmap" image): a decorator that perturbs the shading frame, then asks the material.
#pragma once
#include <memory>

#include "materials/material.h"

namespace bendrt {

// Reads "displacement" and "normalmap" from the material's parameters; returns `m` itself
// when neither is given. With both, the normal map wins (as in pbrt-v4) and a warning says so.
std::shared_ptr<Material> WithBumpMapping(std::shared_ptr<Material> m, const MaterialCreateContext &ctx);

// The shading normal and tangent after displacing the surface by `displacement` along its
// shading normal (finite differences of du = dv = 0.0005 in uv, pbrt-v4's fallback when a ray
// has no differentials): dp/du' = dp/du + (d(u+du) - d(u))/du n + d dn/du, likewise in v.
Frame BumpedFrame(const Texture &displacement, const MaterialEvalContext &ctx);

// The shading frame from a tangent-space normal map texel (RGB in [0, 1] -> [-1, 1]^3, +z along
// the normal, +x along dp/du), as pbrt-v4's NormalMap.
Frame NormalMappedFrame(const RGB &texel, const MaterialEvalContext &ctx);

}  // namespace bendrt
