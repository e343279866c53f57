// Loop subdivision surfaces as pbrt-v4's "loopsubdiv": `levels` rounds of Loop's 1-to-4 split
// (Warren's weights beta = 3/16 at valence 3, 3/(8n) otherwise; boundary edges and vertices
// follow the cubic B-spline of the boundary polygon), then every vertex pushed to its limit
// position (gamma = 1/(n + 3/(8 beta)); on boundaries the cubic B-spline's 1/6, where pbrt-v4
// uses 1/5, which is not the limit of its own boundary rule). Vertex normals are the
// area-weighted face normals of the final mesh (pbrt-v4 evaluates the limit tangents; both
// tend to the limit normal as the level grows).
#pragma once
#include "renderer/shapes/triangle_mesh.h"

namespace bendrt {

// Throws std::invalid_argument for indices out of range or not a multiple of three.
MeshData LoopSubdivide(int levels, const std::vector<int> &indices, const std::vector<Point3f> &p);

}  // namespace bendrt
