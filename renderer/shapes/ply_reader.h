// PLY mesh reader (ASCII, binary little- and big-endian): vertex positions, normals
// (nx ny nz), uvs (u v | s t | texture_u texture_v | texture_s texture_t) and polygon faces
// (triangulated as fans). Unknown elements and properties are skipped.
#pragma once
#include <string>

#include "renderer/shapes/triangle_mesh.h"

namespace bendrt {

// Throws UserError "file.ply: ..." naming the header line or byte offset of the problem.
MeshData ReadPlyMesh(const std::string &path);

}  // namespace bendrt
