// Trowbridge-Reitz (GGX) microfacet distribution with visible-normal sampling
// (Heitz 2018), anisotropic along the local x (tangent) and y axes.
#pragma once
#include "core/vecmath.h"

namespace bendrt {

class TrowbridgeReitzDistribution {
  public:
    TrowbridgeReitzDistribution() = default;
    TrowbridgeReitzDistribution(float alpha_x, float alpha_y) : ax_(alpha_x), ay_(alpha_y) {}

    // pbrt-v4's remapping of a user "roughness" to alpha.
    static float RoughnessToAlpha(float roughness) { return std::sqrt(roughness); }

    float alphaX() const { return ax_; }
    float alphaY() const { return ay_; }
    bool EffectivelySmooth() const { return std::max(ax_, ay_) < 1e-3f; }

    float D(const Vector3f &wm) const {
        float tan2Theta = Tan2Theta(wm);
        if (std::isinf(tan2Theta)) return 0;
        float cos4Theta = Sqr(Cos2Theta(wm));
        if (cos4Theta < 1e-16f) return 0;
        float e = tan2Theta * (Sqr(CosPhi(wm) / ax_) + Sqr(SinPhi(wm) / ay_));
        return 1 / (Pi * ax_ * ay_ * cos4Theta * Sqr(1 + e));
    }
    float Lambda(const Vector3f &w) const {
        float tan2Theta = Tan2Theta(w);
        if (std::isinf(tan2Theta)) return 0;
        float alpha2 = Sqr(CosPhi(w) * ax_) + Sqr(SinPhi(w) * ay_);
        return (std::sqrt(1 + alpha2 * tan2Theta) - 1) / 2;
    }
    float G1(const Vector3f &w) const { return 1 / (1 + Lambda(w)); }
    float G(const Vector3f &wo, const Vector3f &wi) const { return 1 / (1 + Lambda(wo) + Lambda(wi)); }
    // Density of visible normals from direction w.
    float D(const Vector3f &w, const Vector3f &wm) const {
        return G1(w) / AbsCosTheta(w) * D(wm) * AbsDot(w, wm);
    }
    float PDF(const Vector3f &w, const Vector3f &wm) const { return D(w, wm); }

    Vector3f Sample_wm(const Vector3f &w, const Point2f &u) const {
        Vector3f wh = Normalize(Vector3f(ax_ * w.x, ay_ * w.y, w.z));
        if (wh.z < 0) wh = -wh;
        Vector3f T1 = (wh.z < 0.99999f) ? Normalize(Cross(Vector3f(0, 0, 1), wh)) : Vector3f(1, 0, 0);
        Vector3f T2 = Cross(wh, T1);
        float r = std::sqrt(u.x), phi = 2 * Pi * u.y;
        Point2f p(r * std::cos(phi), r * std::sin(phi));
        float h = std::sqrt(1 - Sqr(p.x));
        p.y = Lerp((1 + wh.z) / 2, h, p.y);
        float pz = std::sqrt(std::max(0.f, 1 - Sqr(p.x) - Sqr(p.y)));
        Vector3f nh = p.x * T1 + p.y * T2 + pz * wh;
        return Normalize(Vector3f(ax_ * nh.x, ay_ * nh.y, std::max(1e-6f, nh.z)));
    }

  private:
    float ax_ = 0, ay_ = 0;
};

}  // namespace bendrt
