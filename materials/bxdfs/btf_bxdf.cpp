#include "materials/bxdfs/btf_bxdf.h"

#include "core/sampling.h"

namespace bendrt {

SampledSpectrum BtfBxDF::Eval(const Vector3f &woIn, const Vector3f &wiIn, TransportMode) const {
    if (!SameHemisphere(woIn, wiIn)) return SampledSpectrum(0.f);
    Vector3f wo = woIn, wi = wiIn;
    if (wo.z < 0) {
        wo.z = -wo.z;
        wi.z = -wi.z;
    }
    // The texel and view part is prepared once per shading point (per thread, reused while the
    // same BxDF asks for further light directions).
    thread_local BtfShadingPoint sp;
    if (sp.btf != btf_ || sp.btfId != btf_->Id() || sp.st.x != st_.x || sp.st.y != st_.y || sp.wo != wo) btf_->Prepare(st_, wo, &sp);
    RGB v = btf_->Eval(sp, wi);
    if (btf_->CosineIncluded()) v /= std::max(wi.z, 1e-4f);
    return LiftRGB(v, SpectrumKind::Unbounded, lambda_);
}

std::optional<BSDFSample> BtfBxDF::Sample(const Vector3f &wo, float, const Point2f &u, TransportMode,
                                          ReflTrans lobes) const {
    if (!Has(lobes, ReflTrans::Reflection)) return std::nullopt;
    Vector3f wi = SampleCosineHemisphere(u);
    if (wo.z < 0) wi.z = -wi.z;
    float pdf = CosineHemispherePDF(std::abs(wi.z));
    if (pdf == 0) return std::nullopt;
    return BSDFSample{f(wo, wi), wi, pdf};
}

float BtfBxDF::Pdf(const Vector3f &wo, const Vector3f &wi, TransportMode, ReflTrans lobes) const {
    if (!Has(lobes, ReflTrans::Reflection)) return 0;
    return SameHemisphere(wo, wi) ? CosineHemispherePDF(std::abs(wi.z)) : 0.f;
}

}  // namespace bendrt
