// RGB to spectrum, after Jakob and Hanika (2019), "A Low-Dimensional Function Space for
// Efficient Spectral Upsampling": a reflectance is s(lambda) = S(c0 lambda^2 + c1 lambda + c2)
// with the sigmoid S(x) = 1/2 + x / (2 sqrt(1 + x^2)), smooth and bounded in [0, 1]. Each
// colour space has a table of coefficients over its RGB cube, each entry fitted by Gauss-Newton
// so that the spectrum, lit by the space's illuminant and seen by the CIE 1931 observer, has
// the entry's RGB (least CIELAB error). The tables are computed at build time
// (tools/make_rgb_spectrum_tables.cpp) by FitSigmoidPolynomial below and embedded in the
// library; lookups interpolate trilinearly.
#pragma once
#include <array>
#include <cmath>
#include <functional>
#include <span>

#include "core/color.h"

namespace bendrt {

struct RGBSigmoidPolynomial {
    float c0 = 0, c1 = 0, c2 = 0;  // in lambda (nm)
    float operator()(float lambda) const {
        float x = (c0 * lambda + c1) * lambda + c2;
        if (std::isinf(x)) return x > 0 ? 1.f : 0.f;
        return 0.5f + x / (2 * std::sqrt(1 + x * x));
    }
    float MaxValue() const;
};

// What a fit needs of a colour space: its illuminant (any scale) and XYZ -> linear RGB.
struct SpectrumFitTarget {
    std::function<double(double lambdaNm)> illuminant;
    std::array<double, 9> rgbFromXYZ;  // row-major
    std::array<double, 9> xyzFromRGB;
};

// The coefficients (for lambda normalised to [0, 1] over 360-830 nm) whose spectrum has linear
// RGB `rgb` in [0, 1]^3, starting from `start` (the previous entry's solution); returns the
// final CIELAB residual norm.
double FitSigmoidPolynomial(const SpectrumFitTarget &target, const std::array<double, 3> &rgb,
                            std::array<double, 3> *coefficients);
// Normalised-lambda coefficients to coefficients in nm.
RGBSigmoidPolynomial ToNanometres(const std::array<double, 3> &c);

// The table: res^3 entries for each of the three "largest component" slabs (res = kTableRes).
inline constexpr int kRGBToSpectrumRes = 64;
inline constexpr size_t kRGBToSpectrumTableFloats = size_t(3) * kRGBToSpectrumRes * kRGBToSpectrumRes * kRGBToSpectrumRes * 3;
class RGBToSpectrumTable {
  public:
    // z nodes: smoothstep(smoothstep(k / (res - 1))) (denser near black and white).
    static float ZNode(int k);
    // data: 3 * res^3 * 3 floats, [maxComponent][z][y][x][coefficient] (the generator's layout).
    explicit RGBToSpectrumTable(std::span<const float> data);
    // The spectrum for a linear RGB in [0, 1]^3 (values outside are clamped).
    RGBSigmoidPolynomial operator()(RGB rgb) const;
    // The table of RGBColorSpace::All()[index], embedded at build time.
    static const RGBToSpectrumTable &Embedded(int index);

  private:
    std::span<const float> data_;
};

// Writes the whole table for `target` (3 * res^3 * 3 floats) in the layout above; `parallel`
// runs a loop body over [0, n) (the tool passes TBB). Returns the worst residual.
double ComputeRGBToSpectrumTable(const SpectrumFitTarget &target, float *out,
                                 const std::function<void(int n, const std::function<void(int)> &)> &parallel);

}  // namespace bendrt
