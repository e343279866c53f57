#include "renderer/shapes/curves.h"

#include <sstream>
#include <stdexcept>

namespace bendrt {

namespace {
Point3f Bezier(const std::array<Point3f, 4> &p, float u, Vector3f *deriv) {
    float s = 1 - u;
    if (deriv) *deriv = 3 * (s * s * (p[1] - p[0]) + 2 * s * u * (p[2] - p[1]) + u * u * (p[3] - p[2]));
    return p[0] * (s * s * s) + p[1] * (3 * s * s * u) + p[2] * (3 * s * u * u) + p[3] * (u * u * u);
}
Point3f LerpP(float t, const Point3f &a, const Point3f &b) { return a * (1 - t) + b * t; }
Vector3f Slerp(float t, const Vector3f &a, const Vector3f &b) {
    float cosTheta = std::clamp(Dot(a, b), -1.f, 1.f), theta = std::acos(cosTheta);
    if (theta < 1e-4f) return Normalize(a * (1 - t) + b * t);
    return (a * std::sin((1 - t) * theta) + b * std::sin(t * theta)) / std::sin(theta);
}
}  // namespace

std::array<Point3f, 4> CubicBezierSegment(const std::vector<Point3f> &cp, int degree, bool bspline, int seg) {
    if (!bspline) {
        const Point3f *p = &cp[size_t(seg * degree)];
        if (degree == 3) return {p[0], p[1], p[2], p[3]};
        return {p[0], LerpP(2.f / 3, p[0], p[1]), LerpP(1.f / 3, p[1], p[2]), p[2]};  // degree elevation
    }
    const Point3f *p = &cp[size_t(seg)];
    if (degree == 3) {
        // Uniform cubic B-spline to Bézier.
        Point3f p01 = LerpP(2.f / 3, p[0], p[1]), p12 = LerpP(1.f / 3, p[1], p[2]);
        Point3f p23 = LerpP(2.f / 3, p[1], p[2]), p34 = LerpP(1.f / 3, p[2], p[3]);
        return {LerpP(0.5f, p01, p12), p12, p23, LerpP(0.5f, p23, p34)};
    }
    Point3f p01 = LerpP(0.5f, p[0], p[1]), p12 = LerpP(0.5f, p[1], p[2]);
    return {p01, LerpP(2.f / 3, p01, p[1]), LerpP(1.f / 3, p[1], p12), p12};
}

Curves::Curves(CurveType type, std::vector<CurveSegment> segments) : type_(type), segments_(std::move(segments)) {}

unsigned Curves::AddToEmbree(RTCDevice device, RTCScene scene) const {
    RTCGeometry geom = rtcNewGeometry(device, type_ == CurveType::Ribbon ? RTC_GEOMETRY_TYPE_NORMAL_ORIENTED_BEZIER_CURVE
                                                                         : RTC_GEOMETRY_TYPE_FLAT_BEZIER_CURVE);
    const size_t n = segments_.size();
    auto *vb = static_cast<float *>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), 4 * n));
    auto *ib = static_cast<unsigned *>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, sizeof(unsigned), n));
    float *nb = nullptr;
    if (type_ == CurveType::Ribbon)
        nb = static_cast<float *>(
            rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_NORMAL, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 4 * n));
    for (size_t s = 0; s < n; ++s) {
        const CurveSegment &seg = segments_[s];
        for (int k = 0; k < 4; ++k) {
            float *v = vb + 4 * (4 * s + size_t(k));
            v[0] = seg.cp[size_t(k)].x;
            v[1] = seg.cp[size_t(k)].y;
            v[2] = seg.cp[size_t(k)].z;
            // Radii linear in u: Bézier weights of evenly spaced values interpolate linearly.
            v[3] = 0.5f * Lerp(k / 3.f, seg.width0, seg.width1);
            if (nb) {
                Vector3f nk = Slerp(k / 3.f, seg.n0, seg.n1);
                nb[3 * (4 * s + size_t(k))] = nk.x;
                nb[3 * (4 * s + size_t(k)) + 1] = nk.y;
                nb[3 * (4 * s + size_t(k)) + 2] = nk.z;
            }
        }
        ib[s] = unsigned(4 * s);
    }
    InstallAlphaFilter(geom);
    return CommitAndAttach(geom, scene);
}

SurfaceInteraction Curves::Interaction(const Ray &ray, float t, unsigned primID, float u, float) const {
    const CurveSegment &seg = segments_[primID];
    u = std::clamp(u, 0.f, 1.f);
    Vector3f dc;
    Point3f c = Bezier(seg.cp, u, &dc);
    if (!(LengthSquared(dc) > 0)) dc = seg.cp[3] - seg.cp[0];
    const float w = std::max(Lerp(u, seg.width0, seg.width1), 1e-12f);
    SurfaceInteraction si;
    si.p = ray(t);
    // The direction across the curve: facing the ray (flat, cylinder) or normal to the ribbon.
    Vector3f across;
    if (type_ == CurveType::Ribbon) across = Cross(Slerp(u, seg.n0, seg.n1), dc);
    else across = Cross(ray.d, dc);  // pbrt-v4: v grows along ray x tangent
    if (!(LengthSquared(across) > 0)) {
        Vector3f unused;
        CoordinateSystem(Normalize(dc), &across, &unused);
    }
    across = Normalize(across);
    const float v = std::clamp(0.5f + Dot(si.p - c, across) / w, 0.f, 1.f);
    const float du = seg.u1 - seg.u0;
    si.dpdu = dc / du;
    si.dpdv = across * w;
    si.n = Normalize(Cross(si.dpdu, si.dpdv));
    if (type_ != CurveType::Ribbon && Dot(si.n, ray.d) > 0) si.n = -si.n;
    si.ns = si.n;
    if (type_ == CurveType::Cylinder) {
        // pbrt-v4's "cylinder": the shading normal turns from -across to +across over the width.
        float theta = Lerp(v, -Pi / 2, Pi / 2);
        Vector3f side = Normalize(Cross(si.n, si.dpdu));
        si.ns = Normalize(si.n * std::cos(theta) + side * std::sin(theta));
    }
    si.dndu = si.dndv = Normal3f();
    si.uv = Point2f(seg.u0 + u * du, v);
    si.wo = -Normalize(ray.d);
    si.material = material;
    si.areaLight = areaLight;
    return si;
}

float Curves::Area() const {
    double a = 0;
    for (const auto &seg : segments_) {
        Point3f prev = seg.cp[0];
        for (int i = 1; i <= 16; ++i) {
            float u = i / 16.f;
            Point3f p = Bezier(seg.cp, u, nullptr);
            a += Length(p - prev) * Lerp(u - 1 / 32.f, seg.width0, seg.width1);
            prev = p;
        }
    }
    return float(a);
}

ShapeSample Curves::SampleArea(float, const Point2f &) const {
    throw std::logic_error("curves cannot be sampled as area lights");
}

Bounds3f Curves::Bounds() const {
    Bounds3f b;
    for (const auto &seg : segments_) {
        float r = 0.5f * std::max(seg.width0, seg.width1);
        for (const Point3f &p : seg.cp) {
            b.Extend(p - Vector3f(r, r, r));
            b.Extend(p + Vector3f(r, r, r));
        }
    }
    return b;
}

std::string Curves::ToString() const {
    std::ostringstream s;
    s << "curves " << (type_ == CurveType::Flat ? "flat" : type_ == CurveType::Cylinder ? "cylinder" : "ribbon") << ", "
      << segments_.size() << " segments";
    return s.str();
}

}  // namespace bendrt
