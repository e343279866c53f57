// Creates shapes from a `Shape` directive: trianglemesh, plymesh, sphere, disk, bilinearmesh, gltf.
#pragma once
#include <memory>
#include <optional>
#include <vector>

#include "renderer/core/color.h"
#include "renderer/scene/scene_description.h"
#include "renderer/shapes/shape.h"

namespace bendrt {

struct CreatedShape {
    std::unique_ptr<Shape> shape;
    std::optional<RGB> baseColor;  // set for glTF primitives: they bring their own diffuse colour
};

// Throws UserError at the directive (or naming the mesh file) for bad input.
std::vector<CreatedShape> CreateShapes(const ShapeEntity &entity, const std::string &searchDir);

}  // namespace bendrt
