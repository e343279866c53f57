// Material "subsurface": pbrt-v4's SubsurfaceMaterial — a dielectric boundary over a homogeneous
// scattering medium whose light re-emerges elsewhere, through a tabulated BSSRDF (photon beam
// diffusion, materials/bssrdf). The volpath integrator samples it; path ignores it, as pbrt-v4.
#include "materials/bssrdf/tabulated_bssrdf.h"
#include "materials/bxdfs/dielectric_bxdf.h"
#include "materials/interface_parameters.h"
#include "materials/material_registry.h"
#include "materials/measured_media.h"

namespace bendrt {

const char kSubsurfaceDoc[] = R"doc(### `subsurface`
Subsurface scattering as pbrt-v4: a smooth or rough dielectric boundary (`eta`, roughness as
`dielectric`) over a homogeneous medium, rendered with a tabulated BSSRDF (photon beam
diffusion plus single scattering, sampled by probe rays through the surface). The medium is given
one of four ways, as in pbrt-v4: by `name` (a measured medium; its coefficients are reduced ones, so
`g` is set to 0), by `sigma_a` and `sigma_s`, by `reflectance` (the effective albedo, inverted per
wavelength) with `mfp`, or not at all (whole milk). Only `volpath` renders the subsurface part.

| parameter | type | default | meaning |
|---|---|---|---|
| `name` | string | — | a measured medium ("Skin1", "Ketchup", "Marble", …; `bendrt help media` lists them), in mm⁻¹ |
| `sigma_a`, `sigma_s` | spectrum texture | whole milk (mm⁻¹) | absorption and scattering coefficients, both or neither |
| `reflectance` | spectrum texture | — | instead of the coefficients: the diffuse reflectance to match |
| `mfp` | spectrum texture | 1 | with `reflectance`: the mean free path |
| `scale` | float | 1 | multiplies the coefficients (or divides the mean free path): scene units per mm |
| `g` | float | 0 | Henyey–Greenstein asymmetry of the medium |
| `eta` | float | 1.33 | the boundary's index of refraction |
| `roughness`, `uroughness`, `vroughness`, `remaproughness` | float texture, bool | 0, true | the boundary's microfacet roughness |
)doc";

namespace {

class SubsurfaceMaterial final : public Material {
  public:
    SubsurfaceMaterial(float scale, float eta, float g, std::shared_ptr<const Texture> sigma_a,
                       std::shared_ptr<const Texture> sigma_s, std::shared_ptr<const Texture> reflectance,
                       std::shared_ptr<const Texture> mfp, MicrofacetRoughness roughness)
        : scale_(scale), eta_(eta), g_(g), sigma_a_(std::move(sigma_a)), sigma_s_(std::move(sigma_s)),
          reflectance_(std::move(reflectance)), mfp_(std::move(mfp)), roughness_(std::move(roughness)),
          table_(ComputeBeamDiffusionBSSRDF(g, eta)) {}

    const BxDF *GetBxDF(MaterialEvalContext &ctx, ScratchBuffer &scratch) const override {
        return scratch.Alloc<DielectricBxDF>(eta_, roughness_.Evaluate(ctx));
    }
    const TabulatedBSSRDF *GetBSSRDF(const MaterialEvalContext &ctx, ScratchBuffer &scratch) const override {
        SampledSpectrum sig_a, sig_s;
        if (sigma_a_) {
            sig_a = ClampZero(sigma_a_->EvaluateSpectrum(ctx.tex, SpectrumKind::Unbounded, ctx.lambda) * scale_);
            sig_s = ClampZero(sigma_s_->EvaluateSpectrum(ctx.tex, SpectrumKind::Unbounded, ctx.lambda) * scale_);
        } else {
            const SampledSpectrum mfree = ClampZero(mfp_->EvaluateSpectrum(ctx.tex, SpectrumKind::Unbounded, ctx.lambda) * scale_);
            const SampledSpectrum r = Map(reflectance_->EvaluateSpectrum(ctx.tex, SpectrumKind::Albedo, ctx.lambda),
                                          [](float x) { return std::clamp(x, 0.f, 1.f); });
            SubsurfaceFromDiffuse(table_, r, mfree, &sig_a, &sig_s);
        }
        return scratch.Alloc<TabulatedBSSRDF>(ctx.tex.p, ctx.shading.z, eta_, sig_a, sig_s, &table_);
    }
    std::string ToString() const override {
        std::string s = "subsurface eta=" + std::to_string(eta_) + " g=" + std::to_string(g_) + " scale=" + std::to_string(scale_);
        if (sigma_a_) s += " sigma_a=" + sigma_a_->ToString() + " sigma_s=" + sigma_s_->ToString();
        else s += " reflectance=" + reflectance_->ToString() + " mfp=" + mfp_->ToString();
        return s + " " + roughness_.ToString();
    }

  private:
    float scale_, eta_, g_;
    std::shared_ptr<const Texture> sigma_a_, sigma_s_, reflectance_, mfp_;
    MicrofacetRoughness roughness_;
    BSSRDFTable table_;
};

}  // namespace

std::shared_ptr<Material> CreateSubsurfaceMaterial(const MaterialCreateContext &ctx) {
    const ParameterDictionary &p = ctx.params;
    float g = p.GetOneFloat("g", 0);
    if (!(g > -1 && g < 1)) throw UserError(p.Find("g")->loc, "\"g\" must lie in (-1, 1)");
    std::shared_ptr<const Texture> sigma_a, sigma_s, reflectance, mfp;
    if (const std::string name = p.GetOneString("name", ""); !name.empty()) {
        auto m = MeasuredMedium(name);
        if (!m) throw UserError(p.Find("name")->loc, "\"" + name + "\": unknown measured medium (" + MeasuredMediumNames() + ")");
        if (g != 0) Warning(&p.Find("g")->loc, "\"g\": ignored with a named medium (its coefficients are reduced ones)");
        g = 0;
        sigma_a = std::make_shared<ConstantTexture>(m->sigma_a);
        sigma_s = std::make_shared<ConstantTexture>(m->sigma_s);
    } else {
        sigma_a = GetSpectrumTexture(p, "sigma_a", std::nullopt, ctx.textures, false);
        sigma_s = GetSpectrumTexture(p, "sigma_s", std::nullopt, ctx.textures, false);
        if (bool(sigma_a) != bool(sigma_s))
            throw UserError(ctx.loc, std::string("subsurface: \"") + (sigma_a ? "sigma_a" : "sigma_s") + "\" given without \"" +
                                         (sigma_a ? "sigma_s" : "sigma_a") + "\"");
        if (!sigma_a) {
            reflectance = GetSpectrumTexture(p, "reflectance", std::nullopt, ctx.textures, true);
            if (reflectance) {
                mfp = GetSpectrumTexture(p, "mfp", RGB(1.f), ctx.textures, false);
            } else {
                // Whole milk (Jensen et al. 2001), pbrt-v4's default.
                sigma_a = std::make_shared<ConstantTexture>(RGB(.0011f, .0024f, .014f));
                sigma_s = std::make_shared<ConstantTexture>(RGB(2.55f, 3.21f, 3.77f));
            }
        }
    }
    const float scale = p.GetOneFloat("scale", 1);
    if (!(scale > 0)) throw UserError(p.Find("scale")->loc, "\"scale\" must be positive");
    const float eta = GetScalarIOR(p, "eta", 1.33f);
    return std::make_shared<SubsurfaceMaterial>(scale, eta, g, std::move(sigma_a), std::move(sigma_s), std::move(reflectance),
                                                std::move(mfp), GetMicrofacetRoughness(p, "", ctx.textures));
}

}  // namespace bendrt
