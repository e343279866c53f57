// pbrt-v4's pixel sensor: a path's spectral radiance to the output's linear RGB (the film's
// colour space: sRGB unless a ColorSpace directive precedes the Film). The sensor
// integrates radiance against its three response curves (a Monte Carlo estimate over the
// path's wavelengths): the CIE 1931 observer for "cie1931", a camera's measured r, g, b for
// the others (core/camera_responses). A matrix takes the sensor's triple to XYZ:
//   - cie1931: a von Kries adaptation in Bradford LMS from the white of the "whitebalance"
//     illuminant (CIE D of that temperature, a blackbody below 4000 K) to the output's white,
//     or none when "whitebalance" is 0 (its default);
//   - a camera: the least-squares fit, over the 24 ColorChecker reflectances, of the camera's
//     responses under the white-balance illuminant (6500 K by default) to the swatches' XYZ
//     under the output's illuminant, so the fit both colour-corrects and white-balances.
// Then the imaging ratio: exposure time x ISO / 100 (1 by default).
#pragma once
#include <array>
#include <vector>

#include "core/color.h"
#include "core/color_space.h"
#include "core/paramdict.h"
#include "core/sampled_spectrum.h"
#include "core/spectra.h"

namespace bendrt {

class PixelSensor {
  public:
    // The CIE 1931 observer, unbalanced, imaging ratio 1, to linear sRGB.
    PixelSensor() : PixelSensor(Cie1931(nullptr, 1)) {}
    // `whiteIlluminant`: the illuminant balanced to the output's white; nullptr for none.
    static PixelSensor Cie1931(const Spectrum *whiteIlluminant, float imagingRatio,
                               const RGBColorSpace &output = RGBColorSpace::SRGB());
    static PixelSensor Camera(const Spectrum &r, const Spectrum &g, const Spectrum &b,
                              const Spectrum &whiteIlluminant, float imagingRatio,
                              const RGBColorSpace &output = RGBColorSpace::SRGB());

    // A sample's value at its wavelengths to output RGB. In the RGB basis the value is linear
    // sRGB: the white balance (as a von Kries adaptation), the output space and the imaging
    // ratio apply.
    const RGBColorSpace &Output() const { return *output_; }
    RGB ToRGB(const SampledSpectrum &L, const SampledWavelengths &lambda) const;

    // The sensor's triple (its curves' integrals against a spectrum, divided by the y-bar
    // integral, as the renderer's spectra are normalised) for a whole spectrum; and XYZ from it.
    std::array<double, 3> SensorResponse(const Spectrum &s) const;
    const Matrix3d &XYZFromSensor() const { return xyzFromSensor_; }

  private:
    PixelSensor(std::array<std::vector<float>, 3> curves, const Matrix3d &xyzFromSensor, const Matrix3d &rgbBasis,
                float imagingRatio, const RGBColorSpace &output);
    float Curve(int c, float lambda) const;

    std::array<std::vector<float>, 3> curves_;  // 1 nm samples over kLambdaMin..kLambdaMax
    Matrix3d xyzFromSensor_;
    std::array<float, 9> outputFromSensor_;     // sensor triple -> output RGB, row-major
    std::array<float, 9> rgbBasisBalance_;      // linear sRGB -> output RGB (the RGB basis)
    float imagingRatio_ = 1;
    const RGBColorSpace *output_;
};

// From the film's "iso" (100), "whitebalance" (0 for cie1931, 6500 for cameras; 0 is none)
// and "sensor" ("cie1931" or a camera pbrt-v4 names), and the camera's shutter interval as the
// exposure time; the output is the film directive's colour space. An unknown sensor is an
// error at its parameter.
PixelSensor CreatePixelSensor(const ParameterDictionary &film, float exposureTime, const FileLoc &loc);

// pbrt-v4's WhiteBalance: XYZ to XYZ, a von Kries scaling in Bradford LMS from the source white's
// chromaticity to the target's.
Matrix3d WhiteBalance(std::array<double, 2> sourceXy, std::array<double, 2> targetXy);

}  // namespace bendrt
