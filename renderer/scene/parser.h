// pbrt-v4 scene parser: tokens -> directives -> SceneDescription. Every error in the input
// is collected; at the end one UserError lists them all, each "file:line:col: message".
#pragma once
#include <string>

#include "renderer/scene/scene_description.h"

namespace bendrt {

// Parses the scene file at `path`. Relative Include/Import paths resolve against the
// directory of this file (pbrt's search directory), then as written.
SceneDescription ParseSceneFile(const std::string &path);
// Parses scene text; `name` is used in messages, `searchDir` for relative paths.
SceneDescription ParseSceneString(const std::string &text, const std::string &name,
                                  const std::string &searchDir = ".");

// Parses a bare parameter list in scene syntax (e.g. the PARAMS of `bendrt edit`); `name` is
// used in error locations.
ParameterDictionary ParseParameterList(const std::string &text, const std::string &name);

}  // namespace bendrt
