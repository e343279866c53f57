// The Henyey-Greenstein phase function (pbrt-v4's conventions: both directions point away
// from the scattering point, so forward scattering means wi = -wo; g > 0 scatters forward),
// sampled exactly by inverting its CDF in cos(theta).
#pragma once
#include <optional>

#include "core/vecmath.h"

namespace bendrt {

inline float HenyeyGreenstein(float cosTheta, float g) {
    g = std::clamp(g, -0.99f, 0.99f);
    float denom = 1 + Sqr(g) + 2 * g * cosTheta;
    return Inv4Pi * (1 - Sqr(g)) / (denom * SafeSqrt(denom));
}

struct PhaseFunctionSample {
    float p;
    Vector3f wi;
    float pdf;
};

class HGPhaseFunction {
  public:
    explicit HGPhaseFunction(float g) : g_(std::clamp(g, -0.99f, 0.99f)) {}
    float p(const Vector3f &wo, const Vector3f &wi) const { return HenyeyGreenstein(Dot(wo, wi), g_); }
    float PDF(const Vector3f &wo, const Vector3f &wi) const { return p(wo, wi); }
    std::optional<PhaseFunctionSample> Sample_p(const Vector3f &wo, const Point2f &u) const {
        float cosTheta;
        if (std::abs(g_) < 1e-3f) {
            cosTheta = 1 - 2 * u.x;
        } else {
            cosTheta = -1 / (2 * g_) * (1 + Sqr(g_) - Sqr((1 - Sqr(g_)) / (1 + g_ - 2 * g_ * u.x)));
        }
        cosTheta = std::clamp(cosTheta, -1.f, 1.f);
        float sinTheta = SafeSqrt(1 - Sqr(cosTheta));
        Vector3f wi = Frame::FromZ(wo).FromLocal(SphericalDirection(sinTheta, cosTheta, 2 * Pi * u.y));
        float pdf = HenyeyGreenstein(cosTheta, g_);
        return PhaseFunctionSample{pdf, wi, pdf};
    }

  private:
    float g_;
};

}  // namespace bendrt
