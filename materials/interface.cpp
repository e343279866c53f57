// Material "interface": marks a boundary without a surface.
#include "materials/material_registry.h"

namespace bendrt {

const char kInterfaceDoc[] = R"doc(### `interface`
No surface: rays continue straight through without a scattering vertex (pbrt-v4's
`interface`, used to bound media). No parameters.
)doc";

namespace {
class InterfaceMaterial final : public Material {
  public:
    const BxDF *GetBxDF(MaterialEvalContext &, ScratchBuffer &) const override { return nullptr; }
    std::string ToString() const override { return "interface"; }
    bool IsInterface() const override { return true; }
};
}  // namespace

std::shared_ptr<Material> CreateInterfaceMaterial(const MaterialCreateContext &) {
    return std::make_shared<InterfaceMaterial>();
}

}  // namespace bendrt
