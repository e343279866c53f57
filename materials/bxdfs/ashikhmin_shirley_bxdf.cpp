#include "materials/bxdfs/ashikhmin_shirley_bxdf.h"

#include <sstream>

#include "core/sampling.h"

namespace bendrt {

namespace {
inline float Pow5(float x) { return (x * x) * (x * x) * x; }
// The exponent nu cos^2 phi + nv sin^2 phi of the half vector h.
inline float Exponent(const Vector3f &h, float nu, float nv) {
    float s2 = h.x * h.x + h.y * h.y;
    if (s2 <= 0) return 0.5f * (nu + nv);  // at the pole every phi gives (n.h)^e = 1
    return (nu * h.x * h.x + nv * h.y * h.y) / s2;
}
// Mirrors a pair below the surface into the upper hemisphere (two-sided surface).
inline void Upper(Vector3f *wo, Vector3f *wi) {
    if (wo->z < 0) {
        wo->z = -wo->z;
        wi->z = -wi->z;
    }
}
}  // namespace

SampledSpectrum AshikhminShirleyBxDF::Eval(const Vector3f &woIn, const Vector3f &wiIn, TransportMode) const {
    Vector3f wo = woIn, wi = wiIn;
    Upper(&wo, &wi);
    if (wo.z <= 0 || wi.z <= 0) return SampledSpectrum(0.f);
    Vector3f h = wo + wi;
    if (LengthSquared(h) == 0) return SampledSpectrum(0.f);
    h = Normalize(h);
    float hi = Dot(wi, h);
    float spec = std::sqrt((nu_ + 1) * (nv_ + 1)) / (8 * Pi) * std::pow(h.z, Exponent(h, nu_, nv_)) /
                 (hi * std::max(wi.z, wo.z));
    float schlick = Pow5(1 - hi);
    float diffuseShape = 28.f / (23.f * Pi) * (1 - Pow5(1 - wi.z / 2)) * (1 - Pow5(1 - wo.z / 2));
    SampledSpectrum r;
    for (int c = 0; c < kSpectrumSamples; ++c) {
        float F = Rs_[c] + (1 - Rs_[c]) * schlick;
        r[c] = spec * F + Rd_[c] * (1 - Rs_[c]) * diffuseShape;
    }
    return r;
}

float AshikhminShirleyBxDF::HalfVectorPDF(const Vector3f &h) const {
    if (h.z <= 0) return 0;
    return std::sqrt((nu_ + 1) * (nv_ + 1)) / (2 * Pi) * std::pow(h.z, Exponent(h, nu_, nv_));
}

Vector3f AshikhminShirleyBxDF::SampleHalfVector(const Point2f &u) const {
    // phi = atan(sqrt((nu+1)/(nv+1)) tan(pi/2 xi)) in the first quadrant, mirrored into the
    // others (the lobe is symmetric about both axes).
    float q = u.x * 4;
    int quadrant = std::min(int(q), 3);
    float xi = q - quadrant;
    float phi = std::atan(std::sqrt((nu_ + 1) / (nv_ + 1)) * std::tan(PiOver2 * xi));
    switch (quadrant) {
    case 1: phi = Pi - phi; break;
    case 2: phi = Pi + phi; break;
    case 3: phi = 2 * Pi - phi; break;
    default: break;
    }
    float c = std::cos(phi), s = std::sin(phi);
    float e = nu_ * c * c + nv_ * s * s;
    float cosTheta = std::pow(1 - u.y, 1 / (e + 1));
    float sinTheta = SafeSqrt(1 - cosTheta * cosTheta);
    return {sinTheta * c, sinTheta * s, cosTheta};
}

std::optional<BSDFSample> AshikhminShirleyBxDF::Sample(const Vector3f &woIn, float uc, const Point2f &u,
                                                       TransportMode, ReflTrans lobes) const {
    if (!Has(lobes, ReflTrans::Reflection)) return std::nullopt;
    bool flip = woIn.z < 0;
    Vector3f wo(woIn.x, woIn.y, std::abs(woIn.z));
    if (wo.z == 0) return std::nullopt;
    Vector3f wi;
    if (uc < ws_) {
        Vector3f h = SampleHalfVector(u);
        wi = Reflect(wo, h);
        if (wi.z <= 0) return std::nullopt;
    } else {
        wi = SampleCosineHemisphere(u);
        if (wi.z <= 0) return std::nullopt;
    }
    if (flip) {
        wo.z = -wo.z;
        wi.z = -wi.z;
    }
    float pdf = PDF(woIn, wi);
    if (pdf == 0) return std::nullopt;
    return BSDFSample{f(woIn, wi), wi, pdf};
}

float AshikhminShirleyBxDF::Pdf(const Vector3f &woIn, const Vector3f &wiIn, TransportMode, ReflTrans lobes) const {
    if (!Has(lobes, ReflTrans::Reflection)) return 0;
    Vector3f wo = woIn, wi = wiIn;
    Upper(&wo, &wi);
    if (wo.z <= 0 || wi.z <= 0) return 0;
    Vector3f h = Normalize(wo + wi);
    float specPdf = HalfVectorPDF(h) / (4 * Dot(wo, h));
    return ws_ * specPdf + (1 - ws_) * CosineHemispherePDF(wi.z);
}

std::string AshikhminShirleyBxDF::ToString() const {
    std::ostringstream s;
    s << "AshikhminShirleyBxDF Rd=[" << Rd_[0] << " " << Rd_[1] << " " << Rd_[2] << "] Rs=[" << Rs_[0] << " " << Rs_[1]
      << " " << Rs_[2] << "] nu=" << nu_ << " nv=" << nv_;
    return s.str();
}

}  // namespace bendrt
