// Material "measured": a tabulated BRDF from the RGL material database (pbrt-v4's `measured`).

#include "materials/bxdfs/measured_bxdf.h"
#include "materials/material_registry.h"
#include "core/error.h"
#include "core/file_path.h"

namespace bendrt {

const char kMeasuredDoc[] = R"doc(### `measured`
A measured isotropic or anisotropic BRDF in the tabulated format of Dupuy & Jakob, "An Adaptive
Parameterization for Efficient Material Acquisition and Rendering" (SIGGRAPH Asia 2018): the
`.bsdf` files of the RGL material database (rgl.epfl.ch/materials), as pbrt-v4 reads them.
Spectral data is projected to linear RGB when the file is loaded (and lifted back to the path's
wavelengths per evaluation); files are cached, so a scene
may name one many times. Reflection only, two-sided; importance sampling follows the data's own
luminance-weighted warp.

| parameter | type | default | meaning |
|---|---|---|---|
| `filename` | string | (required) | the `.bsdf` file, relative to the scene file |

    Material "measured" "string filename" "brdfs/aniso_morpho_melenaus_spec.bsdf"

Conditioning is on the direction a path arrives from, in f, pdf and sampling alike (pbrt-v4
after its fix #215). A malformed file is an error naming the file and the field.
)doc";

namespace {
class MeasuredMaterial final : public Material {
  public:
    MeasuredMaterial(std::shared_ptr<const MeasuredBrdf> brdf, std::string filename)
        : brdf_(std::move(brdf)), filename_(std::move(filename)) {}
    const BxDF *GetBxDF(MaterialEvalContext &ctx, ScratchBuffer &scratch) const override {
        return scratch.Alloc<MeasuredBxDF>(brdf_.get(), ctx.lambda);
    }
    std::string ToString() const override { return "measured \"" + filename_ + "\""; }

  private:
    std::shared_ptr<const MeasuredBrdf> brdf_;
    std::string filename_;
};
}  // namespace

std::shared_ptr<Material> CreateMeasuredMaterial(const MaterialCreateContext &ctx) {
    std::string filename = ctx.params.GetOneString("filename", "");
    if (filename.empty()) throw UserError(ctx.loc, "\"filename\" must be specified for the measured material");
    std::string path = ResolveFilePath(ctx.searchDirectory, filename);
    std::shared_ptr<const MeasuredBrdf> brdf;
    try {
        brdf = ReadMeasuredBrdfCached(path);
    } catch (const UserError &e) {
        throw e.At(ctx.loc);
    }
    return std::make_shared<MeasuredMaterial>(brdf, filename);
}

}  // namespace bendrt
