// The ColorChecker's 24 reflectance spectra: the training set pbrt-v4 fits a camera sensor's
// XYZ matrix on (renderer/film/pixel_sensor.cpp).
#pragma once
#include "core/spectra.h"

namespace bendrt {

inline constexpr int kColorCheckerSwatches = 24;
// Swatch 0 ("dark skin") .. 23 ("black"); 18 is the white patch (reflectance ~0.9).
const Spectrum &ColorCheckerReflectance(int swatch);

}  // namespace bendrt
