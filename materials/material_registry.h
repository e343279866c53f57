// The material types, one table: name -> Create. A new material is one file plus one row.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "materials/material.h"
#include "core/registry.h"

namespace bendrt {

struct MaterialType {
    const char *name;
    std::shared_ptr<Material> (*create)(const MaterialCreateContext &);
    const char *doc;
};
const Registry<MaterialType> &MaterialRegistry();

// Creates a material of `type`; unknown types, bad and unused parameters are UserErrors.
std::shared_ptr<Material> CreateMaterial(const std::string &type, const MaterialCreateContext &ctx);

// Documentation blocks; each opens its material's file.
extern const char kDiffuseDoc[], kConductorDoc[], kDielectricDoc[], kInterfaceDoc[], kSvbrdfDoc[], kBtfDoc[], kMixDoc[],
    kCoatedDiffuseDoc[], kCoatedConductorDoc[], kDiffuseTransmissionDoc[], kHairDoc[], kMeasuredDoc[], kSubsurfaceDoc[], kThinDielectricDoc[];

std::shared_ptr<Material> CreateDiffuseMaterial(const MaterialCreateContext &ctx);
std::shared_ptr<Material> CreateConductorMaterial(const MaterialCreateContext &ctx);
std::shared_ptr<Material> CreateDielectricMaterial(const MaterialCreateContext &ctx);
std::shared_ptr<Material> CreateInterfaceMaterial(const MaterialCreateContext &ctx);
std::shared_ptr<Material> CreateSvbrdfMaterial(const MaterialCreateContext &ctx);
std::shared_ptr<Material> CreateBtfMaterial(const MaterialCreateContext &ctx);
std::shared_ptr<Material> CreateMixMaterial(const MaterialCreateContext &ctx);
std::shared_ptr<Material> CreateCoatedDiffuseMaterial(const MaterialCreateContext &ctx);
std::shared_ptr<Material> CreateCoatedConductorMaterial(const MaterialCreateContext &ctx);
std::shared_ptr<Material> CreateDiffuseTransmissionMaterial(const MaterialCreateContext &ctx);
std::shared_ptr<Material> CreateHairMaterial(const MaterialCreateContext &ctx);
std::shared_ptr<Material> CreateMeasuredMaterial(const MaterialCreateContext &ctx);
std::shared_ptr<Material> CreateSubsurfaceMaterial(const MaterialCreateContext &ctx);
std::shared_ptr<Material> CreateThinDielectricMaterial(const MaterialCreateContext &ctx);

}  // namespace bendrt
