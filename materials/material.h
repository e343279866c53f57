// Material: turns textures at a surface point into a BxDF. Materials are created from the
// scene's parameter dictionary by the registry (material_registry.h); each plugin's file
// opens with its parameter table.
#pragma once
#include <functional>
#include <memory>
#include <string>

#include "materials/bxdf.h"
#include "materials/textures/texture.h"
#include "core/scratch_buffer.h"

namespace bendrt {

// The surface's differential geometry in render space, for bump and normal mapping. The
// defaults describe the z = 0 plane parameterised by (x, y) (the `bsdf` command's surface).
struct SurfaceDifferentials {
    Normal3f n{0, 0, 1};  // geometric normal
    Vector3f dpdu{1, 0, 0}, dpdv{0, 1, 0};
    Normal3f dndu{}, dndv{};
};

struct MaterialEvalContext {
    TextureEvalContext tex;
    Vector3f wo;    // render space, towards the viewer
    Frame shading;  // in: from the geometry (shading normal, dP/du); a normal map may change it
    SurfaceDifferentials geometry = {};
    // The wavelengths the BxDF is for (the RGB basis by default). A material whose index of
    // refraction varies with wavelength terminates the secondary ones here (pbrt-v4's
    // dispersion); the integrator carries that on.
    SampledWavelengths lambda = SampledWavelengths::RGB();
    // pbrt-v4's "regularize": the path has bounced off a non-specular surface, so microfacet
    // lobes are widened (TrowbridgeReitzDistribution::Regularize).
    bool regularize = false;
};

class TabulatedBSSRDF;

class Material {
  public:
    virtual ~Material() = default;
    // The BxDF at this point, allocated in `scratch`, in the frame ctx.shading (which the
    // material may perturb, e.g. by a normal map); nullptr means "no surface" (an interface
    // that rays pass through).
    virtual const BxDF *GetBxDF(MaterialEvalContext &ctx, ScratchBuffer &scratch) const = 0;
    virtual std::string ToString() const = 0;
    // pbrt-v4's "interface": no surface, only a boundary between media (volpath passes through
    // it, shadow rays included).
    virtual bool IsInterface() const { return false; }
    // The BSSRDF at this point (subsurface scattering; allocated in scratch), or nullptr. `ctx` is
    // as GetBxDF left it (its shading frame bumped), so call GetBxDF first.
    virtual const TabulatedBSSRDF *GetBSSRDF(const MaterialEvalContext &ctx, ScratchBuffer &scratch) const {
        return nullptr;
    }
    // The measured texture (svbrdf, btf) the material reads, for the G-buffer's footprint in mm
    // and for `bendrt compare`; nullptr for analytic materials.
    virtual const Texture *MeasuredTexture() const { return nullptr; }
};

struct MaterialCreateContext {
    const ParameterDictionary &params;
    const FileLoc &loc;
    const NamedTextures &textures;
    const std::string &searchDirectory;
    // The named material `name` (MakeNamedMaterial), created on first request; nullptr if there
    // is none. Throws UserError for a cycle. Unset where no named materials exist.
    std::function<std::shared_ptr<const Material>(const std::string &name)> namedMaterial = {};
};

}  // namespace bendrt
