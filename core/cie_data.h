// The CIE tables the spectral renderer is built on: the CIE 1931 2-degree standard observer
// (x-bar, y-bar, z-bar at 5 nm, 360-830 nm: CIE 015's table, whose 1 nm table is its
// interpolation), CIE standard illuminant D65 and the daylight basis S0, S1, S2 (5 nm, 300-830
// nm). Between the nodes the functions are linear; outside the tables they are zero.
#pragma once
#include <span>

namespace bendrt {

inline constexpr float kLambdaMin = 360, kLambdaMax = 830;

float CieX(float lambdaNm);
float CieY(float lambdaNm);
float CieZ(float lambdaNm);
// The integral of y-bar over kLambdaMin..kLambdaMax (1 nm sums, as every projection here uses).
double CieYIntegral();
// D65's relative spectral power (100 at 560 nm).
float CieD65(float lambdaNm);
// The CIE daylight basis function S_i, i = 0, 1, 2.
float CieDaylightBasis(int i, float lambdaNm);
// CIE daylight of chromaticity (x, y) on the daylight locus: (S0 + M1 S1 + M2 S2) / 100, with
// M1, M2 from CIE 015's formula.
double CieDaylight(double x, double y, float lambdaNm);

}  // namespace bendrt
