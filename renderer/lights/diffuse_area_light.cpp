#include "renderer/lights/diffuse_area_light.h"

#include <sstream>

namespace bendrt {

std::optional<LightLiSample> DiffuseAreaLight::SampleLi(const LightSampleContext &ctx, const Point2f &u,
                                                        float u0) const {
    ShapeSample ss = shape_->SampleArea(u0, u);
    Vector3f d = ss.p - ctx.p;
    float d2 = LengthSquared(d);
    if (d2 == 0 || ss.pdf == 0) return std::nullopt;
    Vector3f wi = d / std::sqrt(d2);
    float cosLight = AbsDot(ss.n, wi);
    if (cosLight == 0) return std::nullopt;
    float pdf = ss.pdf * d2 / cosLight;  // area -> solid angle
    RGB Le = L(ss.p, ss.n, ss.uv, -wi);
    if (Le.IsBlack() || !std::isfinite(pdf)) return std::nullopt;
    return LightLiSample{Le, wi, pdf, ss.p, ss.n};
}

float DiffuseAreaLight::PDF_Li(const LightSampleContext &ctx, const Vector3f &wi, const Point3f &pOnLight,
                               const Normal3f &nOnLight) const {
    float d2 = DistanceSquared(ctx.p, pOnLight);
    float cosLight = AbsDot(nOnLight, wi);
    if (cosLight == 0) return 0;
    return d2 / (cosLight * shape_->Area());
}

std::string DiffuseAreaLight::ToString() const {
    std::ostringstream s;
    s << "diffuse area light L=[" << L_.r << " " << L_.g << " " << L_.b << "] twosided=" << twoSided_ << " on "
      << shape_->ToString();
    return s.str();
}

}  // namespace bendrt
