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
    // pbrt-v4's path regularization: near-specular lobes widened (alpha doubled into [0.1, 0.3])
    // after a non-specular bounce, trading a little bias for far less noise in caustics.
    void Regularize() {
        if (ax_ < 0.3f) ax_ = std::clamp(2 * ax_, 0.1f, 0.3f);
        if (ay_ < 0.3f) ay_ = std::clamp(2 * ay_, 0.1f, 0.3f);
    }

    // pbrt-v4's D and Lambda in Cartesian form: for a unit vector, tan^2(theta) cos^2(phi) is
    // x^2 / z^2 and tan^2(theta) sin^2(phi) is y^2 / z^2, so no sin(theta), cos(phi), sin(phi)
    // (two square roots and four divisions) are needed. Grazing directions give 0, as in pbrt-v4.
    float D(const Vector3f &wm) const {
        const float z2 = Sqr(wm.z);
        if (Sqr(z2) < 1e-16f) return 0;
        const float s = Sqr(wm.x / ax_) + Sqr(wm.y / ay_) + z2;  // cos^2(theta) (1 + e)
        return 1 / (Pi * ax_ * ay_ * Sqr(s));
    }
    float Lambda(const Vector3f &w) const {
        const float z2 = Sqr(w.z);
        if (z2 == 0) return 0;
        const float alpha2Tan2Theta = (Sqr(w.x * ax_) + Sqr(w.y * ay_)) / z2;
        if (std::isinf(alpha2Tan2Theta)) return 0;
        return (std::sqrt(1 + alpha2Tan2Theta) - 1) / 2;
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
