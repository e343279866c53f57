#include "materials/material_registry.h"

namespace bendrt {

namespace {
struct Entry {
    const char *name;
    std::shared_ptr<Material> (*create)(const MaterialCreateContext &);
    const char *doc;
};
const Entry kMaterials[] = {
    {"diffuse", CreateDiffuseMaterial, kDiffuseDoc},
    {"conductor", CreateConductorMaterial, kConductorDoc},
    {"dielectric", CreateDielectricMaterial, kDielectricDoc},
    {"interface", CreateInterfaceMaterial, kInterfaceDoc},
    {"svbrdf", CreateSvbrdfMaterial, kSvbrdfDoc},
    {"btf", CreateBtfMaterial, kBtfDoc},
};
}  // namespace

std::vector<std::string> RegisteredMaterials() {
    std::vector<std::string> r;
    for (const auto &e : kMaterials) r.push_back(e.name);
    return r;
}

const char *MaterialDoc(const std::string &type) {
    for (const auto &e : kMaterials)
        if (type == e.name) return e.doc;
    return nullptr;
}

std::string MaterialReferenceMarkdown() {
    std::string s;
    for (const auto &e : kMaterials) s += std::string(s.empty() ? "" : "\n") + e.doc;
    return s;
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
