#include "renderer/lights/diffuse_area_light.h"

#include <sstream>

namespace bendrt {

std::optional<LightLiSample> DiffuseAreaLight::SampleLi(const LightSampleContext &ctx, const Point2f &u,
                                                        float u0) const {
    std::optional<ShapeSample> ss = shape_->SampleSeenFrom(ctx.p, u0, u);
    if (!ss) return std::nullopt;
    Vector3f wi = Normalize(ss->p - ctx.p);
    SampledSpectrum Le = L(ss->p, ss->n, -wi, ctx.lambda);
    if (Le.IsBlack()) return std::nullopt;
    return LightLiSample{Le, wi, ss->pdf, ss->p, ss->n};
}

float DiffuseAreaLight::PDF_Li(const LightSampleContext &ctx, const Vector3f &wi, const Point3f &pOnLight,
                               const Normal3f &nOnLight) const {
    return shape_->PdfSeenFrom(ctx.p, wi, pOnLight, nOnLight);
}

std::optional<LightBounds> DiffuseAreaLight::Bounds() const {
    LightBounds b;
    b.bounds = shape_->Bounds();
    DirectionCone normals = shape_->NormalBounds();
    b.w = normals.w;
    b.cosTheta_o = normals.cosTheta;
    b.cosTheta_e = 0;  // a diffuse emitter: the hemisphere around each normal
    b.twoSided = twoSided_;
    b.phi = L_.rgb.MaxComponent() * shape_->Area() * Pi * (twoSided_ ? 2 : 1);
    return b;
}

std::string DiffuseAreaLight::ToString() const {
    std::ostringstream s;
    s << "diffuse area light L=[" << L_.rgb.r << " " << L_.rgb.g << " " << L_.rgb.b << "] twosided=" << twoSided_ << " on "
      << shape_->ToString();
    return s.str();
}

}  // namespace bendrt
