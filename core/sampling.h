// Warps from [0,1)^2 to domains, each with its pdf (w.r.t. area or solid angle).
#pragma once
#include "core/vecmath.h"

namespace bendrt {

Point2f SampleUniformDiskConcentric(Point2f u);
Vector3f SampleUniformHemisphere(Point2f u);
inline float UniformHemispherePDF() { return Inv2Pi; }
Vector3f SampleUniformSphere(Point2f u);
inline float UniformSpherePDF() { return Inv4Pi; }
Vector3f SampleCosineHemisphere(Point2f u);
inline float CosineHemispherePDF(float cosTheta) { return cosTheta * InvPi; }
// Directions within angle acos(cosThetaMax) of +z, uniform in solid angle.
Vector3f SampleUniformCone(Point2f u, float cosThetaMax);
inline float UniformConePDF(float cosThetaMax) { return 1 / (2 * Pi * (1 - cosThetaMax)); }
// Barycentrics (b0, b1, b2) uniform over a triangle's area (Heitz 2019 low-distortion map).
void SampleUniformTriangle(Point2f u, float b[3]);
// Samples the tent function of radius r on [-r, r]; its pdf is (r - |x|) / r^2.
float SampleTent(float u, float r);

inline float PowerHeuristic(int nf, float fPdf, int ng, float gPdf) {
    float f = nf * fPdf, g = ng * gPdf;
    if (std::isinf(Sqr(f))) return 1;
    if (f == 0 && g == 0) return 0;
    return Sqr(f) / (Sqr(f) + Sqr(g));
}

}  // namespace bendrt
