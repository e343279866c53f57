// The scene's edit operators, one table: name -> Apply. The operators themselves are pure
// functions in editops/ over TextureStacks; this layer reads their parameters from the one
// parameter dictionary (so scene files and `bendrt edit` share parser and error messages) and
// turns editops' std::invalid_argument into a UserError at the offending parameter.
#pragma once
#include <span>
#include <string>
#include <vector>

#include "editops/appearance_bending.h"
#include "editops/texture_stack.h"
#include "renderer/core/paramdict.h"

namespace bendrt {

// Applies operator `op` to `planes` of `stack`: as one image (one plane, or three RGB planes),
// or with `eachPlane` to every plane independently (a BTF's eigen-textures). Reads and checks
// every parameter except "group" and "mask" (the caller resolves those). Throws UserError.
void ApplyEditOp(const std::string &op, TextureStack &stack, const std::vector<int> &planes,
                 const ParameterDictionary &params, const FileLoc &loc, std::span<const float> mask,
                 bool eachPlane = false);
bool IsRegisteredEditOp(const std::string &op);

// bend's parameters as editops settings (also used for --explain).
BendSettings BendSettingsFromParams(const ParameterDictionary &params);

// A mask image (any format OpenImageIO reads; the first channel, linear) of the given size.
std::vector<float> ReadMaskImage(const std::string &path, int width, int height);

}  // namespace bendrt
