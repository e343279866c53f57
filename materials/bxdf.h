// BxDF: a BSDF in its local shading frame (+z = shading normal, +x = tangent dP/du).
// Values exclude the cosine factor; pdfs are per unit solid angle. Values are spectra at the
// wavelengths the material was evaluated for (MaterialEvalContext::lambda), or RGB in the RGB
// basis (core/sampled_spectrum.h).
#pragma once
#include <optional>
#include <string>

#include "core/color.h"
#include "core/sampled_spectrum.h"
#include "core/vecmath.h"

namespace bendrt {

struct BSDFSample {
    SampledSpectrum f;
    Vector3f wi;
    float pdf = 0;
    bool specular = false;      // a delta lobe: pdf and f are relative to a Dirac measure
    bool transmission = false;
    float eta = 1;              // relative IOR crossed, for Russian roulette's etaScale
    // f and pdf are a path's products (a layered BSDF's random walk): only f/pdf is meaningful,
    // and MIS must ask PDF() for the density (pbrt-v4's pdfIsProportional).
    bool pdfIsProportional = false;
};

// Which quantity a path carries: radiance (camera paths) or importance (the adjoint). Only
// refraction differs: radiance is scaled by 1/eta'^2, importance is not. A layered BSDF needs
// both (its random walk traces the light's side in importance mode).
enum class TransportMode { Radiance, Importance };
inline TransportMode operator!(TransportMode m) {
    return m == TransportMode::Radiance ? TransportMode::Importance : TransportMode::Radiance;
}

// Which lobes Sample_f/PDF may use (pbrt-v4's BxDFReflTransFlags).
enum class ReflTrans : unsigned { Reflection = 1, Transmission = 2, All = 3 };
inline bool Has(ReflTrans set, ReflTrans lobe) { return (unsigned(set) & unsigned(lobe)) != 0; }

// The public calls default to radiance and every lobe; implementations override the private
// Eval/Sample/Pdf (non-virtual interface, so the short calls are never hidden).
class BxDF {
  public:
    virtual ~BxDF() = default;
    SampledSpectrum f(const Vector3f &wo, const Vector3f &wi, TransportMode mode = TransportMode::Radiance) const {
        return Eval(wo, wi, mode);
    }
    // Returns nullopt when sampling fails (e.g. wo below the surface for a reflector, or no
    // lobe in `lobes`).
    std::optional<BSDFSample> Sample_f(const Vector3f &wo, float uc, const Point2f &u,
                                       TransportMode mode = TransportMode::Radiance,
                                       ReflTrans lobes = ReflTrans::All) const {
        return Sample(wo, uc, u, mode, lobes);
    }
    float PDF(const Vector3f &wo, const Vector3f &wi, TransportMode mode = TransportMode::Radiance,
              ReflTrans lobes = ReflTrans::All) const {
        return Pdf(wo, wi, mode, lobes);
    }
    // True if every lobe is a delta distribution (light sampling cannot help).
    virtual bool IsSpecular() const { return false; }
    virtual std::string ToString() const = 0;

  private:
    virtual SampledSpectrum Eval(const Vector3f &wo, const Vector3f &wi, TransportMode mode) const = 0;
    virtual std::optional<BSDFSample> Sample(const Vector3f &wo, float uc, const Point2f &u, TransportMode mode,
                                             ReflTrans lobes) const = 0;
    virtual float Pdf(const Vector3f &wo, const Vector3f &wi, TransportMode mode, ReflTrans lobes) const = 0;
};

// A BxDF placed in a shading frame at a surface point.
class BSDF {
  public:
    BSDF() = default;
    BSDF(const Frame &shading, const BxDF *bxdf) : frame_(shading), bxdf_(bxdf) {}
    explicit operator bool() const { return bxdf_ != nullptr; }
    const BxDF *GetBxDF() const { return bxdf_; }
    const Frame &ShadingFrame() const { return frame_; }
    bool IsSpecular() const { return bxdf_->IsSpecular(); }

    SampledSpectrum f(const Vector3f &woRender, const Vector3f &wiRender) const {
        Vector3f wo = frame_.ToLocal(woRender), wi = frame_.ToLocal(wiRender);
        if (wo.z == 0) return SampledSpectrum(0.f);
        return bxdf_->f(wo, wi);
    }
    std::optional<BSDFSample> Sample_f(const Vector3f &woRender, float uc, const Point2f &u) const {
        Vector3f wo = frame_.ToLocal(woRender);
        if (wo.z == 0) return std::nullopt;
        auto s = bxdf_->Sample_f(wo, uc, u);
        if (!s || s->pdf == 0 || s->f.IsBlack() || s->wi.z == 0) return std::nullopt;
        s->wi = frame_.FromLocal(s->wi);
        return s;
    }
    float PDF(const Vector3f &woRender, const Vector3f &wiRender) const {
        Vector3f wo = frame_.ToLocal(woRender), wi = frame_.ToLocal(wiRender);
        if (wo.z == 0) return 0;
        return bxdf_->PDF(wo, wi);
    }

  private:
    Frame frame_;
    const BxDF *bxdf_ = nullptr;
};

}  // namespace bendrt
