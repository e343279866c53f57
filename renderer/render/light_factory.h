// The light types, one table: `LightSource TYPE ...` -> Create. A new light is a Light subclass
// plus one row in kLights (light_factory.cpp), with its documentation block; `bendrt help
// lights` and the README reference come from the table. Area lights (`AreaLightSource`) have
// their own table: they are created per shape.
#pragma once
#include <memory>
#include <string>

#include "core/registry.h"
#include "renderer/lights/light.h"
#include "renderer/scene/scene_description.h"
#include "renderer/shapes/shape.h"

namespace bendrt {

struct LightCreateContext {
    const ParameterDictionary &params;
    const FileLoc &loc;
    const Transform &renderFromLight;
    const std::string &searchDirectory;
    float scale;  // "scale" (read by the caller; "power" is each type's own)
};

struct LightSourceType {
    const char *name;
    std::unique_ptr<Light> (*create)(const LightCreateContext &ctx);
    const char *doc;
};

struct AreaLightType {
    const char *name;
    std::unique_ptr<Light> (*create)(const ParameterDictionary &params, const FileLoc &loc, const Shape *shape);
    const char *doc;
};

const Registry<LightSourceType> &LightRegistry();
const Registry<AreaLightType> &AreaLightRegistry();

// The emission parameter `name` times `scale`, as pbrt-v4 reads an illuminant: an rgb value is
// the colour space's RGB illuminant, any other spectrum is first normalised to luminance 1 (pbrt-v4
// divides light scales by the spectrum's photometric value); RGB(1) when absent. Its RGB is the
// spectrum's sRGB (light selection by power, the RGB basis). Lights and emissive media read it.
SpectralValue EmissionSpectrum(const ParameterDictionary &p, const std::string &name, float scale);

// Unknown types, bad and unused parameters are UserErrors.
std::unique_ptr<Light> CreateLight(const TransformedEntity &e, const std::string &searchDirectory);
std::unique_ptr<Light> CreateAreaLight(const SceneEntity &e, const Shape *shape);

}  // namespace bendrt
