// BxDF: a BSDF in its local shading frame (+z = shading normal, +x = tangent dP/du).
// Values exclude the cosine factor; pdfs are per unit solid angle.
#pragma once
#include <optional>
#include <string>

#include "renderer/core/color.h"
#include "renderer/core/vecmath.h"

namespace bendrt {

struct BSDFSample {
    RGB f;
    Vector3f wi;
    float pdf = 0;
    bool specular = false;      // a delta lobe: pdf and f are relative to a Dirac measure
    bool transmission = false;
    float eta = 1;              // relative IOR crossed, for Russian roulette's etaScale
};

class BxDF {
  public:
    virtual ~BxDF() = default;
    virtual RGB f(const Vector3f &wo, const Vector3f &wi) const = 0;
    // Returns nullopt when sampling fails (e.g. wo below the surface for a reflector).
    virtual std::optional<BSDFSample> Sample_f(const Vector3f &wo, float uc, const Point2f &u) const = 0;
    virtual float PDF(const Vector3f &wo, const Vector3f &wi) const = 0;
    // True if every lobe is a delta distribution (light sampling cannot help).
    virtual bool IsSpecular() const { return false; }
    virtual std::string ToString() const = 0;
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

    RGB f(const Vector3f &woRender, const Vector3f &wiRender) const {
        Vector3f wo = frame_.ToLocal(woRender), wi = frame_.ToLocal(wiRender);
        if (wo.z == 0) return RGB(0.f);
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
