// Catmull-Rom splines over non-uniform nodes (pbrt's spline interpolation, Christensen &
// Burley's tabulated BSSRDF profiles need them): interpolation weights, integration with a
// running CDF, inversion of a monotone spline, and sampling a 2D table's second dimension in
// proportion to the spline (Newton-bisection on the segment's antiderivative). End segments use
// one-sided differences.
#pragma once
#include <optional>
#include <span>

namespace bendrt {

// The four weights of the spline at x for the nodes around it (*offset is the first one's index,
// -1 at the first interval, whose weight is then zero); false when x lies outside the nodes.
bool CatmullRomWeights(std::span<const float> nodes, float x, int *offset, float weights[4]);

// The integral of the spline through (nodes, f); cdf[i] receives the integral up to nodes[i].
float IntegrateCatmullRom(std::span<const float> nodes, std::span<const float> f, std::span<float> cdf);

// The x at which the spline through the increasing values f takes value u (clamped to the ends).
float InvertCatmullRom(std::span<const float> nodes, std::span<const float> f, float u);

// Samples x in nodes2 in proportion to the spline, interpolated in the first dimension at alpha,
// of the row-major table values[nodes1][nodes2] (cdf: IntegrateCatmullRom of each row); *fval and
// *pdf receive the interpolated value and the density there. 0 when alpha is outside nodes1.
float SampleCatmullRom2D(std::span<const float> nodes1, std::span<const float> nodes2, std::span<const float> values,
                         std::span<const float> cdf, float alpha, float u, float *fval = nullptr, float *pdf = nullptr);

}  // namespace bendrt
