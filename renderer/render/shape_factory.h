// The shape types, one table: `Shape TYPE ...` -> Create (shape_factory.cpp), each row with its
// documentation block (`bendrt help shapes`, the README reference).
#pragma once
#include <memory>
#include <optional>
#include <vector>

#include "core/color.h"
#include "core/registry.h"
#include "renderer/scene/scene_description.h"
#include "renderer/shapes/shape.h"

namespace bendrt {

struct CreatedShape {
    std::unique_ptr<Shape> shape;
    std::optional<RGB> baseColor;  // glTF with "usematerials": the primitive's own diffuse colour
};

struct ShapeType {
    const char *name;
    std::vector<CreatedShape> (*create)(const ShapeEntity &entity, const std::string &searchDir,
                                        const NamedTextures &textures);
    const char *doc;
};
const Registry<ShapeType> &ShapeRegistry();

// Throws UserError at the directive (or naming the mesh file) for bad input.
// "alpha" (a float or float texture from `textures`) becomes each shape's cut-out.
std::vector<CreatedShape> CreateShapes(const ShapeEntity &entity, const std::string &searchDir,
                                       const NamedTextures &textures);

}  // namespace bendrt
