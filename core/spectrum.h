// The linear sRGB that stands for each of pbrt-v4's spectral parameter forms. Renders use the
// spectra themselves (core/spectra.h); these RGB values serve the RGB basis (BSDF tools,
// bakers), light selection by power, and parameters read as RGB.
#pragma once
#include <optional>
#include <span>
#include <string>

#include "core/color.h"

namespace bendrt {

// A blackbody emitter at temperature kelvin, as linear RGB with luminance 1
// (pbrt-v4 divides light scales by the spectrum's photometric value, so the same holds there).
RGB BlackbodyToRGB(float kelvin);

// Interleaved (lambda nm, value) pairs integrated against the CIE 1931 observer, white-
// balanced so that a constant spectrum c maps to RGB(c). Throws std::invalid_argument for
// an odd count or unsorted wavelengths.
RGB SampledSpectrumToRGB(std::span<const float> lambdaValuePairs);

// pbrt-v4's named spectra ("metal-Cu-eta", "glass-BK7", ...), as RGB; nullopt if unknown.
std::optional<RGB> NamedSpectrumRGB(const std::string &name);

}  // namespace bendrt
