#include "materials/material_registry.h"

namespace bendrt {

namespace {
struct Entry {
    const char *name;
    std::shared_ptr<Material> (*create)(const MaterialCreateContext &);
};
const Entry kMaterials[] = {
    {"diffuse", CreateDiffuseMaterial},
    {"conductor", CreateConductorMaterial},
    {"dielectric", CreateDielectricMaterial},
    {"interface", CreateInterfaceMaterial},
};
}  // namespace

std::vector<std::string> RegisteredMaterials() {
    std::vector<std::string> r;
    for (const auto &e : kMaterials) r.push_back(e.name);
    return r;
}

std::shared_ptr<Material> CreateMaterial(const std::string &type, const MaterialCreateContext &ctx) {
    for (const auto &e : kMaterials)
        if (type == e.name) {
            ctx.params.GetOneString("type", "");  // MakeNamedMaterial's own parameter
            auto m = e.create(ctx);
            ctx.params.ReportUnused();
            return m;
        }
    throw UserError(ctx.loc, type + ": material type unknown.");
}

}  // namespace bendrt
