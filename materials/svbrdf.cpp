// Material "svbrdf": the Ashikhmin-Shirley BRDF driven by an svbrdf texture's maps.
#include <sstream>

#include "materials/bxdfs/ashikhmin_shirley_bxdf.h"
#include "materials/material_registry.h"
#include "materials/measured_texture_material.h"
#include "materials/textures/svbrdf_texture.h"

namespace bendrt {

const char kSvbrdfDoc[] = R"doc(### `svbrdf`
The anisotropic Ashikhmin-Shirley BRDF (thesis Eq. 2.6) with its parameters read per texel from an
`svbrdf` texture: Schlick-Fresnel specular lobe with exponents nu along the tangent dP/du and nv
along the bitangent, and the coupled diffuse term 28/(23π) Rd (1 − Rs)(1 − (1 − cosθi/2)^5)
(1 − (1 − cosθo/2)^5). The map's normal (if any) perturbs the shading frame. Importance sampling
as Ashikhmin & Shirley 2000: the half vector from the anisotropic lobe or a cosine-weighted
direction, chosen per texel in proportion to the specular share of the reflectance. The surface
is two-sided.

| parameter | type | default | meaning |
|---|---|---|---|
| `svbrdf` | texture (an `svbrdf` texture) | (required) | the parameter maps |

    Texture "mesh" "spectrum" "svbrdf" "string filename" "mesh.exr"
    Material "svbrdf" "texture svbrdf" "mesh"
)doc";

namespace {
class SvbrdfMaterial final : public MeasuredTextureMaterial<SvbrdfTexture> {
  public:
    using MeasuredTextureMaterial::MeasuredTextureMaterial;
    const BxDF *GetBxDF(MaterialEvalContext &ctx, ScratchBuffer &scratch) const override {
        AsParameters a = tex_->Parameters(ctx.tex);
        if (tex_->Measured().HasNormalMap()) {
            // Tangent-space normal: (N.X, N.Y, N.Z) in (tangent, bitangent, normal).
            Vector3f n = Normalize(ctx.shading.FromLocal(a.N));
            ctx.shading = Frame::FromNormalTangent(n, ctx.shading.x);
        }
        // The measured RGB, lifted per evaluation (unbounded: edits may leave [0, 1]).
        return scratch.Alloc<AshikhminShirleyBxDF>(LiftRGB(a.Rd, SpectrumKind::Unbounded, ctx.lambda),
                                                   LiftRGB(a.Rs, SpectrumKind::Unbounded, ctx.lambda), a.nu, a.nv,
                                                   a.specularWeight);
    }
};
}  // namespace

std::shared_ptr<Material> CreateSvbrdfMaterial(const MaterialCreateContext &ctx) {
    return std::make_shared<SvbrdfMaterial>(ctx);
}

}  // namespace bendrt
