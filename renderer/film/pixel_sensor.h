// pbrt-v4's pixel sensor for its default "cie1931" sensor: a path's spectral radiance to XYZ
// by the CIE 1931 observer (a Monte Carlo estimate over its wavelengths), to linear sRGB, then
// the imaging ratio (exposure time x ISO / 100, so 1 by default) and white balancing, a von
// Kries adaptation in Bradford LMS from the white of a CIE illuminant of the given temperature
// (D series, a blackbody below 4000 K, pbrt-v4's Spectra::D) to the output's D65 white.
#pragma once
#include <array>

#include "core/color.h"
#include "core/paramdict.h"
#include "core/sampled_spectrum.h"

namespace bendrt {

struct PixelSensor {
    float imagingRatio = 1;
    std::array<float, 9> balance{1, 0, 0, 0, 1, 0, 0, 0, 1};  // linear RGB -> linear RGB, row-major
    RGB Apply(const RGB &c) const {
        const auto &m = balance;
        return RGB(m[0] * c.r + m[1] * c.g + m[2] * c.b, m[3] * c.r + m[4] * c.g + m[5] * c.b,
                   m[6] * c.r + m[7] * c.g + m[8] * c.b) *
               imagingRatio;
    }
    // A sample's value at its wavelengths to output RGB (the RGB basis: the value itself).
    RGB ToRGB(const SampledSpectrum &L, const SampledWavelengths &lambda) const;
};

// From the film's "iso" (100), "whitebalance" (0: none) and "sensor" ("cie1931"; other sensors
// need their spectral responses, which bendrt lacks: a warning, treated as cie1931 with
// pbrt-v4's 6500 K default balance), and the camera's shutter interval as the exposure time.
PixelSensor CreatePixelSensor(const ParameterDictionary &film, float exposureTime, const FileLoc &loc);

// The chromaticity (x, y) of pbrt-v4's illuminant for temperature T (kelvin).
std::array<double, 2> IlluminantChromaticity(double kelvin);

}  // namespace bendrt
