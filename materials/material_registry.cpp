#include "materials/material_registry.h"

#include "materials/bump_mapping.h"

namespace bendrt {

namespace {
const MaterialType kMaterials[] = {
    {"diffuse", CreateDiffuseMaterial, kDiffuseDoc},
    {"conductor", CreateConductorMaterial, kConductorDoc},
    {"dielectric", CreateDielectricMaterial, kDielectricDoc},
    {"interface", CreateInterfaceMaterial, kInterfaceDoc},
    {"svbrdf", CreateSvbrdfMaterial, kSvbrdfDoc},
    {"btf", CreateBtfMaterial, kBtfDoc},
    {"mix", CreateMixMaterial, kMixDoc},
    {"coateddiffuse", CreateCoatedDiffuseMaterial, kCoatedDiffuseDoc},
    {"coatedconductor", CreateCoatedConductorMaterial, kCoatedConductorDoc},
    {"diffusetransmission", CreateDiffuseTransmissionMaterial, kDiffuseTransmissionDoc},
    {"hair", CreateHairMaterial, kHairDoc},
    {"measured", CreateMeasuredMaterial, kMeasuredDoc},
    {"subsurface", CreateSubsurfaceMaterial, kSubsurfaceDoc},
    {"thindielectric", CreateThinDielectricMaterial, kThinDielectricDoc},
};
}  // namespace

const Registry<MaterialType> &MaterialRegistry() {
    static const Registry<MaterialType> r(kMaterials, "material type");
    return r;
}

std::shared_ptr<Material> CreateMaterial(const std::string &type, const MaterialCreateContext &ctx) {
    const MaterialType &t = MaterialRegistry().Get(type, ctx.loc);
    ctx.params.GetOneString("type", "");  // MakeNamedMaterial's own parameter
    auto m = WithBumpMapping(t.create(ctx), ctx);
    ctx.params.ReportUnused();
    return m;
}

}  // namespace bendrt
