// pbrt-v4's named scattering media (the homogeneous medium's "preset", the subsurface
// material's "name").
#pragma once
#include <optional>
#include <string>

#include "core/color.h"

namespace bendrt {

// Measured scattering coefficients (mm^-1, sRGB) of pbrt-v4's named media: Jensen et al. 2001
// ("Apple", "Skin1", "Wholemilk", ...) and Narasimhan et al. 2006 ("Espresso", "Merlot", ...).
// False for an unknown name.
struct MeasuredMediumCoefficients {
    RGB sigma_a, sigma_s;  // sigma_s is the reduced scattering coefficient the papers measured
};
std::optional<MeasuredMediumCoefficients> MeasuredMedium(const std::string &name);
// Their names, for messages.
std::string MeasuredMediumNames();

}  // namespace bendrt
