// Writing a live scene back as scene text: the scene file as it was read, with its Edit
// directives replaced by the edit stacks the live scene holds now (at the end of the file), the
// directives of materials changed live rewritten in place, and masks set live written as EXR
// files beside it with `Mask "name" "image"` directives. `bendrt render` of the saved file gives
// the live scene's image (same spp and seed): every number is written exactly.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "renderer/render/live_scene.h"

namespace bendrt {

// Writes `path` (in the scene file's directory, where its file names resolve; not the scene file
// itself) through a temporary file and a rename. Returns the files written, the scene first.
// Throws UserError: a scene not read from a file, an Edit or changed directive in an included
// file, a change to the default material.
// " \"float gain\" [ 2.5 ] ...": the parameters in scene syntax, every number exact, each after a space.
std::string ParamsText(const ParameterDictionary &params);

struct SaveOptions {
    // Stacks to write instead of the live ones, by texture (the studio's while it shows a
    // texture unedited, and the scene its judge compares against).
    std::map<std::string, std::vector<EditEntity>> stacks;
    // A comment line written above a live mask's directive (how the studio computed it).
    std::map<std::string, std::string> maskNotes;
};
std::vector<std::string> SaveLiveScene(const LiveScene &live, const std::string &path, const SaveOptions &options = {});

}  // namespace bendrt
