// glTF 2.0 import through tinygltf (.gltf and .glb): every triangle primitive of the
// default scene's node tree, with node transforms, normals, uvs (v flipped to pbrt's
// bottom-up convention) and tangents; each primitive's baseColorFactor becomes the
// reflectance of a diffuse material.
#pragma once
#include <string>
#include <vector>

#include "core/color.h"
#include "core/transform.h"
#include "renderer/shapes/triangle_mesh.h"

namespace bendrt {

struct GltfPrimitive {
    MeshData mesh;          // in the node's space
    Transform sceneFromNode;  // accumulated node transforms
    RGB baseColor{1, 1, 1};
    std::string name;
};

// Validates every index, accessor and buffer range before reading; throws UserError
// "file: message" for malformed files (never reads out of bounds).
std::vector<GltfPrimitive> ReadGltf(const std::string &path);

}  // namespace bendrt
