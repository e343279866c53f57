// The medium types, one table: `MakeNamedMedium "name" "string type" TYPE ...` -> Create. A new
// medium is one file plus one row; `bendrt help media` and the README reference come from the
// table.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/cie_data.h"
#include "core/paramdict.h"
#include "core/registry.h"
#include "core/spectra.h"
#include "core/transform.h"
#include "materials/measured_media.h"
#include "renderer/media/medium.h"

namespace bendrt {

struct MediumCreateContext {
    const ParameterDictionary &params;
    const FileLoc &loc;
    const Transform &renderFromMedium;  // the CTM at MakeNamedMedium
    const std::string &searchDirectory;
};

struct MediumType {
    const char *name;
    std::unique_ptr<Medium> (*create)(const MediumCreateContext &);
    const char *doc;
};
const Registry<MediumType> &MediumRegistry();

// Creates a medium of `type`; unknown types, bad and unused parameters are UserErrors.
std::unique_ptr<Medium> CreateMedium(const std::string &type, const MediumCreateContext &ctx);

// A coefficient parameter (sigma_a, sigma_s) as pbrt-v4 reads it: an rgb value is an unbounded
// spectrum, any other spectrum is used as given; `def` (a constant) when absent.
SpectralValue MediumCoefficient(const ParameterDictionary &p, const std::string &name, float def);
// The emission parameter "Le" times `scale` (an illuminant, normalised as lights are), or nullopt
// when absent or zero.
std::optional<SpectralValue> MediumEmission(const ParameterDictionary &p, float scale);

// pbrt-v4 normalises most emission spectra to luminance 1 per unit of scale (lights, the
// homogeneous and uniformgrid media's "Le") but not two: an rgbgrid's "Le" and a temperature
// grid's blackbody are used as they are, and its sensor integrates them against the unnormalised
// y-bar. bendrt's film divides by the y-bar integral, so those two are scaled by it (106.857) to
// render as pbrt-v4 renders them.
inline float UnnormalisedEmissionScale() { return float(CieYIntegral()); }
// A temperature grid's emission at `kelvin` (after its offset and scale), as pbrt-v4's grid and
// NanoVDB media: none at or below 100 K, else BlackbodySpectrum (peak 1), unnormalised as above;
// in the RGB basis its sRGB.
SampledSpectrum TemperatureEmission(float kelvin, const SampledWavelengths &lambda);


// The box "p0"-"p1" of a grid or cloud medium (default the unit cube; a UserError naming `type`
// unless p0 < p1 on every axis), with the transform into the medium's space.
MediumBox ReadMediumBox(const MediumCreateContext &ctx, const char *type);
// "g", the Henyey-Greenstein asymmetry (default 0; a UserError outside (-1, 1)).
float ReadAsymmetry(const ParameterDictionary &p);

// A grid medium's "nx", "ny", "nz" (each >= 1; UserError at `loc` otherwise).
void CheckGridSize(const ParameterDictionary &p, const FileLoc &loc, int *nx, int *ny, int *nz);
// A grid medium's per-sample values `name` (x fastest), empty when absent; a UserError at the
// parameter unless there are `count` (nx*ny*nz) of them.
std::vector<float> GridValues(const ParameterDictionary &p, const std::string &name, size_t count);

std::unique_ptr<Medium> CreateHomogeneousMedium(const MediumCreateContext &ctx);
std::unique_ptr<Medium> CreateGridMedium(const MediumCreateContext &ctx);
std::unique_ptr<Medium> CreateRGBGridMedium(const MediumCreateContext &ctx);
std::unique_ptr<Medium> CreateCloudMedium(const MediumCreateContext &ctx);
std::unique_ptr<Medium> CreateNanoVdbMedium(const MediumCreateContext &ctx);
extern const char kHomogeneousMediumDoc[], kGridMediumDoc[], kRGBGridMediumDoc[], kCloudMediumDoc[], kNanoVdbMediumDoc[];

}  // namespace bendrt
