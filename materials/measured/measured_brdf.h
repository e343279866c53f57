// MeasuredBrdf: an isotropic or anisotropic BRDF in Dupuy & Jakob's adaptive parameterisation
// (SIGGRAPH Asia 2018), read from the RGL database's .bsdf files as pbrt-v4 reads them.
//
// The file tabulates, per incident direction (theta_i, phi_i), the visible normal distribution
// D_wi(wm) as a 2D warp over the unit square, and the BRDF's remaining factor R (the "spectra",
// Fresnel and shadowing) over that warp's *sample* space, where the measurement placed its
// samples; the luminance of R over the same space drives importance sampling. With u(theta) =
// sqrt(2 theta / pi) and u(phi) = (phi + pi) / 2pi for directions, and the NDF D and the
// projected area sigma tabulated directly,
//     f(wo, wi) = R(wo, s) D(wm) / (4 sigma(wo) cos theta_i),   s = vndf^-1(u(wm) | wo).
// Isotropic files (phi_i with at most 2 entries) tabulate wm's azimuth relative to wo's.
// Spectra are projected to linear RGB at load (the projection is linear, so interpolating RGB
// equals interpolating the spectrum); files with an "rgb" field [phi_i, theta_i, 3, n, n]
// instead of "spectra" are read as RGB directly.
#pragma once
#include <array>
#include <memory>
#include <string>

#include "core/color.h"
#include "core/piecewise_linear_2d.h"

namespace bendrt {

struct MeasuredBrdf {
    PiecewiseLinear2D ndf, sigma;            // D(u_m) and sigma(u_i), raw values
    PiecewiseLinear2D vndf, luminance;       // conditioned on (phi_i, theta_i), normalized warps
    std::array<PiecewiseLinear2D, 3> rgb;    // R per channel, conditioned on (phi_i, theta_i)
    bool isotropic = true;
    std::string description;                  // the file's own text
};

// Reads and validates a .bsdf file: every field's type and shape, consistent resolutions,
// finite values. Throws UserError "path: field \"name\": ..." on bad input.
std::shared_ptr<const MeasuredBrdf> ReadMeasuredBrdf(const std::string &path);
// The same through the one file cache (core/file_cache.h): read again when the file changed.
std::shared_ptr<const MeasuredBrdf> ReadMeasuredBrdfCached(const std::string &path);

// The parameterisation's maps between angles and unit-square coordinates, and the Jacobian
// |d omega / d u| of a direction with unit-square x = ux and sin(theta) = sinTheta.
inline float ThetaToU(float theta) { return std::sqrt(std::max(0.f, theta) * (2 / Pi)); }
inline float PhiToU(float phi) { return (phi + Pi) * Inv2Pi; }
inline float UToTheta(float u) { return u * u * (Pi / 2); }
inline float UToPhi(float u) { return (2 * u - 1) * Pi; }
inline float DirectionJacobian(float ux, float sinTheta) { return std::max(2 * Pi * Pi * ux * sinTheta, 1e-6f); }

}  // namespace bendrt
