// RGB colour spaces as pbrt-v4 defines them: primaries, and an illuminant spectrum whose XYZ is
// the white point, normalised to luminance 1 (an RGB illuminant of (1, 1, 1) is that spectrum).
// The four pbrt-v4 names ("srgb", "dci-p3", "rec2020", "aces2065-1") each have an
// RGB-to-spectrum table fitted at build time; the scene's ColorSpace directive picks one.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "core/color.h"
#include "core/rgb_to_spectrum.h"

namespace bendrt {

using Matrix3d = std::array<double, 9>;  // row-major

class RGBColorSpace {
  public:
    // Primaries' chromaticities; the white point is the illuminant's, integrated spectrally.
    RGBColorSpace(std::string name, std::array<double, 2> r, std::array<double, 2> g, std::array<double, 2> b,
                  double (*illuminant)(double lambdaNm))
        : RGBColorSpace(std::move(name), -1, r, g, b, illuminant) {}
    const std::string &Name() const { return name_; }
    // The illuminant, scaled so that its CIE Y (the y-bar integral over CieYIntegral()) is 1.
    double Illuminant(double lambdaNm) const { return illuminant_(lambdaNm) * illuminantScale_; }
    const Matrix3d &XYZFromRGB() const { return xyzFromRGB_; }
    const Matrix3d &RGBFromXYZ() const { return rgbFromXYZ_; }
    RGB ToRGB(const std::array<double, 3> &xyz) const;
    // `rgb` of this space as the same XYZ in `to`; the value itself when `to` is this space.
    RGB Convert(const RGB &rgb, const RGBColorSpace &to) const;
    std::array<double, 3> ToXYZ(const RGB &rgb) const;
    // The fit target of this space's RGB-to-spectrum table.
    SpectrumFitTarget FitTarget() const;

    // The white point's chromaticity (x, y): the illuminant's.
    const std::array<double, 2> &White() const { return white_; }
    // The primaries' and white's chromaticities: r, g, b, white (x, y each), as OpenEXR stores them.
    std::array<float, 8> Chromaticities() const;
    // This space's place in All(), which is also its table's place in the embedded tables.
    int Index() const { return index_; }

    static const RGBColorSpace &SRGB();
    // pbrt-v4's named spaces, sRGB first; Named returns nullptr for other names.
    static const std::vector<const RGBColorSpace *> &All();
    static const RGBColorSpace *Named(const std::string &name);
    // The space whose chromaticities are these (within 1e-3), or nullptr.
    static const RGBColorSpace *WithChromaticities(const std::array<float, 8> &c);

  private:
    RGBColorSpace(std::string name, int index, std::array<double, 2> r, std::array<double, 2> g,
                  std::array<double, 2> b, double (*illuminant)(double lambdaNm));
    std::string name_;
    int index_ = -1;
    std::array<double, 6> primaries_{};
    std::array<double, 2> white_{};
    double (*illuminant_)(double);
    double illuminantScale_ = 1;
    Matrix3d xyzFromRGB_, rgbFromXYZ_;
};

Matrix3d Multiply(const Matrix3d &a, const Matrix3d &b);
Matrix3d Inverse(const Matrix3d &m);
std::array<double, 3> Apply(const Matrix3d &m, const std::array<double, 3> &v);

}  // namespace bendrt
