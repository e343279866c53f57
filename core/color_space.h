// RGB colour spaces as pbrt-v4 defines them: primaries, and an illuminant spectrum whose XYZ is
// the white point, normalised to luminance 1 (an RGB illuminant of (1, 1, 1) is that spectrum).
#pragma once
#include <array>
#include <string>

#include "core/color.h"
#include "core/rgb_to_spectrum.h"

namespace bendrt {

using Matrix3d = std::array<double, 9>;  // row-major

class RGBColorSpace {
  public:
    // Primaries' chromaticities; the white point is the illuminant's, integrated spectrally.
    RGBColorSpace(std::string name, std::array<double, 2> r, std::array<double, 2> g, std::array<double, 2> b,
                  double (*illuminant)(double lambdaNm));
    const std::string &Name() const { return name_; }
    // The illuminant, scaled so that its CIE Y (the y-bar integral over CieYIntegral()) is 1.
    double Illuminant(double lambdaNm) const { return illuminant_(lambdaNm) * illuminantScale_; }
    const Matrix3d &XYZFromRGB() const { return xyzFromRGB_; }
    const Matrix3d &RGBFromXYZ() const { return rgbFromXYZ_; }
    RGB ToRGB(const std::array<double, 3> &xyz) const;
    std::array<double, 3> ToXYZ(const RGB &rgb) const;
    // The fit target of this space's RGB-to-spectrum table.
    SpectrumFitTarget FitTarget() const;

    static const RGBColorSpace &SRGB();

  private:
    std::string name_;
    double (*illuminant_)(double);
    double illuminantScale_ = 1;
    Matrix3d xyzFromRGB_, rgbFromXYZ_;
};

Matrix3d Multiply(const Matrix3d &a, const Matrix3d &b);
Matrix3d Inverse(const Matrix3d &m);
std::array<double, 3> Apply(const Matrix3d &m, const std::array<double, 3> &v);

}  // namespace bendrt
