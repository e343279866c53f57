#include "renderer/lights/infinite_lights.h"

#include <algorithm>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "core/sampling.h"

namespace bendrt {

Vector3f PortalNormal(std::span<const Point3f> p) {
    if (p.size() != 4) throw std::invalid_argument("expected the 4 corners of a rectangle, got " + std::to_string(p.size()) + " points");
    const Vector3f x = p[3] - p[0], y = p[1] - p[0];
    if (!(Length(x) > 0) || !(Length(y) > 0)) throw std::invalid_argument("the portal has a degenerate edge");
    const Vector3f nx = Normalize(x), ny = Normalize(y);
    if (std::abs(Dot(nx, ny)) > 1e-3f) throw std::invalid_argument("the portal's edges are not perpendicular");
    // The fourth corner closes the rectangle: p2 = p1 + (p3 - p0).
    const Vector3f gap = p[2] - (p[1] + x);
    if (Length(gap) > 1e-3f * std::max(Length(x), Length(y)))
        throw std::invalid_argument("the portal's corners are not a rectangle (p2 != p1 + p3 - p0)");
    return Normalize(Cross(nx, ny));
}

std::optional<LightLiSample> UniformInfiniteLight::SampleLi(const LightSampleContext &ctx, const Point2f &u,
                                                            float) const {
    if (ctx.allowIncompletePDF) return std::nullopt;  // BSDF sampling covers a constant sky better
    Vector3f wi;
    float pdf;
    if (portal_) {
        wi = Frame::FromZ(*portal_).FromLocal(SampleUniformHemisphere(u));
        pdf = UniformHemispherePDF();
    } else {
        wi = SampleUniformSphere(u);
        pdf = UniformSpherePDF();
    }
    return LightLiSample{L_.At(ctx.lambda), wi, pdf, ctx.p + wi * (2 * std::max(radius_, 1.f) + Length(ctx.p - center_)), Normal3f()};
}

float UniformInfiniteLight::PDF_Li(const LightSampleContext &ctx, const Vector3f &wi, const Point3f &,
                                   const Normal3f &) const {
    if (ctx.allowIncompletePDF) return 0;
    if (portal_) return Dot(wi, *portal_) > 0 ? UniformHemispherePDF() : 0.f;
    return UniformSpherePDF();
}

std::string UniformInfiniteLight::ToString() const {
    std::ostringstream s;
    s << "infinite L=[" << L_.rgb.r << " " << L_.rgb.g << " " << L_.rgb.b << "]";
    return s.str();
}

// Clarberg's equal-area mapping between the square and the sphere, as in pbrt-v4.
Vector3f EqualAreaSquareToSphere(const Point2f &p) {
    float u = 2 * p.x - 1, v = 2 * p.y - 1;
    float up = std::abs(u), vp = std::abs(v);
    float signedDistance = 1 - (up + vp);
    float d = std::abs(signedDistance);
    float r = 1 - d;
    float phi = (r == 0 ? 1 : (vp - up) / r + 1) * Pi / 4;
    float z = std::copysign(1 - Sqr(r), signedDistance);
    float cosPhi = std::copysign(std::cos(phi), u);
    float sinPhi = std::copysign(std::sin(phi), v);
    return {cosPhi * r * SafeSqrt(2 - Sqr(r)), sinPhi * r * SafeSqrt(2 - Sqr(r)), z};
}

Point2f EqualAreaSphereToSquare(const Vector3f &d) {
    float x = std::abs(d.x), y = std::abs(d.y), z = std::abs(d.z);
    float r = SafeSqrt(1 - z);
    float a = std::max(x, y), b = std::min(x, y);
    b = a == 0 ? 0 : b / a;
    float phi = std::atan(b) * 2 / Pi;
    if (x < y) phi = 1 - phi;
    float v = phi * r;
    float u = r - v;
    if (d.z < 0) {
        std::swap(u, v);
        u = 1 - u;
        v = 1 - v;
    }
    u = std::copysign(u, d.x);
    v = std::copysign(v, d.y);
    return {0.5f * (u + 1), 0.5f * (v + 1)};
}

ImageInfiniteLight::ImageInfiniteLight(const Transform &renderFromLight, std::shared_ptr<const Image> image,
                                       float scale, std::string filename, std::optional<Vector3f> portalNormal)
    : Light(LightType::Infinite), renderFromLight_(renderFromLight), lightFromRender_(Inverse(renderFromLight)),
      image_(std::move(image)), scale_(scale), equalArea_(image_->Width() == image_->Height()),
      filename_(std::move(filename)), portal_(portalNormal) {
    if (renderFromLight.IsSingular())
        throw std::runtime_error("an image infinite light's transformation must be invertible (it is singular)");
    int w = image_->Width(), h = image_->Height();
    std::vector<float> f(size_t(w) * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            Point2f uv((x + 0.5f) / w, (y + 0.5f) / h);
            // Importance ~ radiance x solid angle per texel; a small floor keeps every
            // direction reachable so the estimator stays unbiased.
            float lum = std::max(image_->GetRGB(x, y).Average(), 0.f);
            // Behind the portal: only the floor (a texel may straddle the portal's plane).
            if (portal_ && Dot(renderFromLight_.ApplyVector(UVToDirection(uv)), *portal_) <= 0) lum = 0;
            f[size_t(y) * w + x] = (lum + 1e-6f) * (equalArea_ ? 1.f : std::sin(Pi * uv.y));
        }
    distribution_ = PiecewiseConstant2D(f, w, h);
    // pbrt-v4's compensated distribution: only what exceeds the average, so that MIS with BSDF
    // sampling, which covers the rest, is not spent on the dim sky.
    const double average = std::accumulate(f.begin(), f.end(), 0.0) / double(f.size());
    for (float &v : f) v = std::max(0.f, float(v - average));
    if (std::all_of(f.begin(), f.end(), [](float v) { return v == 0; })) std::fill(f.begin(), f.end(), 1.f);
    compensatedDistribution_ = PiecewiseConstant2D(f, w, h);
}

Point2f ImageInfiniteLight::DirectionToUV(const Vector3f &w) const {
    if (equalArea_) return EqualAreaSphereToSquare(w);
    return {SphericalPhi(w) * Inv2Pi, SphericalTheta(w) * InvPi};
}

Vector3f ImageInfiniteLight::UVToDirection(const Point2f &uv) const {
    if (equalArea_) return EqualAreaSquareToSphere(uv);
    float theta = uv.y * Pi, phi = uv.x * 2 * Pi;
    return SphericalDirection(std::sin(theta), std::cos(theta), phi);
}

float ImageInfiniteLight::UVToSolidAngle(const Point2f &uv) const {
    if (equalArea_) return 4 * Pi;
    // sin(pi * 1) rounds to a tiny negative float at the south pole: never a negative Jacobian.
    return 2 * Pi * Pi * std::max(0.f, std::sin(Pi * uv.y));
}

RGB ImageInfiniteLight::Lookup(const Point2f &uv) const {
    int w = image_->Width(), h = image_->Height();
    float x = uv.x * w - 0.5f, y = uv.y * h - 0.5f;
    int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    float fx = x - x0, fy = y - y0;
    auto texel = [&](int xi, int yi) {
        if (equalArea_) {
            xi = std::clamp(xi, 0, w - 1);
        } else {
            xi = ((xi % w) + w) % w;  // longitude wraps
        }
        yi = std::clamp(yi, 0, h - 1);
        return image_->GetRGB(xi, yi);
    };
    RGB v = (1 - fx) * (1 - fy) * texel(x0, y0) + fx * (1 - fy) * texel(x0 + 1, y0) +
            (1 - fx) * fy * texel(x0, y0 + 1) + fx * fy * texel(x0 + 1, y0 + 1);
    return ClampZero(v) * scale_;
}

SampledSpectrum ImageInfiniteLight::Le(const Ray &ray, const SampledWavelengths &lambda) const {
    if (portal_ && Dot(ray.d, *portal_) <= 0) return SampledSpectrum(0.f);
    Vector3f wl = Normalize(lightFromRender_.ApplyVector(ray.d));
    return LiftRGB(Lookup(DirectionToUV(wl)), SpectrumKind::Illuminant, lambda);
}

std::optional<LightLiSample> ImageInfiniteLight::SampleLi(const LightSampleContext &ctx, const Point2f &u,
                                                          float) const {
    float mapPdf;
    Point2f uv = (ctx.allowIncompletePDF ? compensatedDistribution_ : distribution_).Sample(u, &mapPdf);
    if (mapPdf == 0) return std::nullopt;
    float jac = UVToSolidAngle(uv);
    if (jac == 0) return std::nullopt;
    Vector3f wi = Normalize(renderFromLight_.ApplyVector(UVToDirection(uv)));
    if (portal_ && Dot(wi, *portal_) <= 0) return std::nullopt;  // no radiance behind the portal
    float pdf = mapPdf / jac;
    Point3f pOut = ctx.p + wi * (2 * std::max(radius_, 1.f) + Length(ctx.p - center_));
    return LightLiSample{LiftRGB(Lookup(uv), SpectrumKind::Illuminant, ctx.lambda), wi, pdf, pOut, Normal3f()};
}

float ImageInfiniteLight::PDF_Li(const LightSampleContext &ctx, const Vector3f &wi, const Point3f &,
                                 const Normal3f &) const {
    Vector3f wl = Normalize(lightFromRender_.ApplyVector(wi));
    Point2f uv = DirectionToUV(wl);
    float jac = UVToSolidAngle(uv);
    if (jac == 0) return 0;
    return (ctx.allowIncompletePDF ? compensatedDistribution_ : distribution_).PDF(uv) / jac;
}

float ImageInfiniteLight::Power() const {
    int w = image_->Width(), h = image_->Height();
    double sum = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            Point2f uv((x + 0.5f) / w, (y + 0.5f) / h);
            if (portal_ && Dot(renderFromLight_.ApplyVector(UVToDirection(uv)), *portal_) <= 0) continue;
            sum += image_->GetRGB(x, y).Average() * UVToSolidAngle(uv);
        }
    return float(sum / (double(w) * h)) * scale_ * Pi * Sqr(radius_);
}

}  // namespace bendrt
