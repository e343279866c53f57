// SVBRDF maps as one multi-channel float EXR: channels Rd.R Rd.G Rd.B Rs.R Rs.G Rs.B nu nv,
// optionally N.X N.Y N.Z and H, and a float attribute "mmPerTexel". Read and written with
// OpenEXR (ReadImageFile); row 0 of the image is row 0 of every plane.
#pragma once
#include <memory>
#include <string>

#include "materials/svbrdf_maps.h"

namespace bendrt {

// Throws UserError "file: message" naming the channel for malformed files.
std::shared_ptr<SvbrdfMaps> ReadSvbrdfExr(const std::string &path);
// Cached by path (loads shared between textures naming the same file).
std::shared_ptr<const SvbrdfMaps> ReadSvbrdfExrCached(const std::string &path);
// Writes through a temporary file and a rename. Throws UserError on failure.
void WriteSvbrdfExr(const std::string &path, const SvbrdfMaps &maps);

}  // namespace bendrt
