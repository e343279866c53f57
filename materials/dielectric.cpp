// Material "dielectric": glass-like interface, smooth or rough.
#include <sstream>

#include "materials/bxdfs/dielectric_bxdf.h"
#include "materials/interface_parameters.h"
#include "materials/material_registry.h"

namespace bendrt {

const char kDielectricDoc[] = R"doc(### `dielectric`
A glass-like interface: smooth (specular reflection and refraction chosen by Fresnel) or rough
(Trowbridge-Reitz microfacets, Walter et al. 2007). Transmitted radiance is scaled by 1/η².

| parameter | type | default | meaning |
|---|---|---|---|
| `eta` | float, spectrum or named spectrum | 1.5 | index of refraction inside / outside; a spectrum that varies with wavelength disperses (pbrt-v4: the path keeps its hero wavelength only) |
| `roughness` | float texture or float | 0 | sets both `uroughness` and `vroughness` |
| `uroughness` | float texture or float | `roughness` | along the tangent dP/du |
| `vroughness` | float texture or float | `roughness` | along the bitangent |
| `remaproughness` | bool | true | alpha = sqrt(roughness) |

    Material "dielectric" "float eta" 1.5
)doc";

namespace {
class DielectricMaterial final : public Material {
  public:
    // `spectralEta`, where the file gave a spectrum, is used at the path's hero wavelength.
    DielectricMaterial(float eta, std::shared_ptr<const Spectrum> spectralEta, MicrofacetRoughness roughness)
        : eta_(eta), spectralEta_(std::move(spectralEta)), roughness_(std::move(roughness)) {}
    const BxDF *GetBxDF(MaterialEvalContext &ctx, ScratchBuffer &scratch) const override {
        // Dispersion: refraction separates the wavelengths, so only the hero one goes on.
        const float eta = IORAt(eta_, spectralEta_.get(), ctx.lambda);
        return scratch.Alloc<DielectricBxDF>(eta, roughness_.Evaluate(ctx));
    }
    std::string ToString() const override {
        std::ostringstream s;
        s << "dielectric eta=" << eta_ << " " << roughness_.ToString();
        return s.str();
    }

  private:
    float eta_;
    std::shared_ptr<const Spectrum> spectralEta_;
    MicrofacetRoughness roughness_;
};

}  // namespace

std::shared_ptr<Material> CreateDielectricMaterial(const MaterialCreateContext &ctx) {
    return std::make_shared<DielectricMaterial>(GetScalarIOR(ctx.params, "eta", 1.5f), GetDispersiveIOR(ctx.params, "eta"),
                                                GetMicrofacetRoughness(ctx.params, "", ctx.textures));
}

}  // namespace bendrt
