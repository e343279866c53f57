// The spectral responses of the camera sensors pbrt-v4 names ("canon_eos_100d", "nikon_d850",
// "sony_ilce_7m3", ...): what the film's "sensor" integrates radiance against, and pbrt-v4's
// named spectra "<sensor>_r", "_g", "_b".
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/spectra.h"

namespace bendrt {

struct CameraResponse {
    std::array<std::shared_ptr<const Spectrum>, 3> rgb;
};

// nullptr for a name pbrt-v4 does not tabulate.
const CameraResponse *FindCameraResponse(const std::string &sensorName);
std::vector<std::string> CameraSensorNames();
// One channel as a named spectrum ("canon_eos_100d_g"); nullptr for other names.
std::shared_ptr<const Spectrum> CameraResponseNamedSpectrum(const std::string &name);

}  // namespace bendrt
