#include "materials/bxdfs/btf_bxdf.h"

#include "renderer/core/sampling.h"

namespace bendrt {

RGB BtfBxDF::Eval(const Vector3f &woIn, const Vector3f &wiIn, TransportMode) const {
    if (!SameHemisphere(woIn, wiIn)) return RGB(0.f);
    Vector3f wo = woIn, wi = wiIn;
    if (wo.z < 0) {
        wo.z = -wo.z;
        wi.z = -wi.z;
    }
    RGB v = btf_->Eval(st_, wi, wo);
    if (btf_->CosineIncluded()) v /= std::max(wi.z, 1e-4f);
    return v;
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
