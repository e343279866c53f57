// pbrt-v4's displacement of triangle meshes (TriQuadMesh::Displace): refine every triangle by
// splitting its longest edge at the midpoint until all its edges are shorter than an edge length
// (measured in render space), sharing split vertices between neighbours so that no cracks open;
// then move each vertex along its (interpolated) normal by the displacement at its uv and
// recompute the normals from the displaced triangles.
#pragma once
#include <functional>

#include "core/transform.h"
#include "renderer/shapes/triangle_mesh.h"

namespace bendrt {

// The displacement (object-space distance along the normal) at a vertex.
using DisplacementFunction = std::function<float(const Point3f &p, const Normal3f &n, const Point2f &uv)>;

// Throws std::invalid_argument when the mesh has no uvs (pbrt-v4 requires them) or the refinement
// would pass 2^26 triangles (an edge length far too small for the mesh). Missing normals
// are computed first (pbrt-v4's ComputeNormals); tangents are dropped.
MeshData DisplaceMesh(MeshData mesh, const Transform &renderFromObject, float edgeLength,
                      const DisplacementFunction &displacement);

// pbrt-v4's ComputeNormals: each vertex the normalised sum of its triangles' unit normals.
std::vector<Normal3f> VertexNormals(const std::vector<Point3f> &p, const std::vector<int> &indices);

}  // namespace bendrt
