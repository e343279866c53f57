// Training sets for `bendrt cortex learn` (thesis Ch. 5.3–5.4): textures read from images or
// sliced from BTFs, each paired with its edit. The learning itself is editops/cortex.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "editops/cortex/cortex_learning.h"

namespace bendrt {

// A training texture from an image: its luminance (BT.601 Y, the luminance edits use) as stored —
// 8-bit images as their encoded values in [0, 1], the thesis' retina I = [0, 1]^256², float
// images as they are — area-averaged by the integer factor floor(min(w, h) / size) when that is
// 2 or more, then the central size x size crop. Throws UserError naming the file.
std::vector<float> ReadTrainingTexture(const std::string &path, int size);

// Pairs (T, E T) for images, E given as a function editing the plane in place. The textures are
// size x size and taken to have `mmPerTexel` (default: the retina's, 51.2 texels per degree at
// 57 cm), which sets the set's texels per degree.
using TextureEdit = std::function<void(std::vector<float> &plane, int size, int index)>;
CortexTrainingSet ImageTrainingSet(const std::vector<std::string> &images, int size, const TextureEdit &edit,
                                   double mmPerTexel = 0);

// The mm per texel of the retina seen from the default viewing distance (0.194 mm).
double RetinaMmPerTexel();

// E = a registered edit operator with parameters in scene syntax ('"string band" "roughen" ...'),
// run on the plane as it is (range: the values themselves) with texels of `mmPerTexel` (0: the
// retina's). Parameter errors are UserErrors.
TextureEdit OperatorEdit(const std::string &op, const std::string &params, double mmPerTexel = 0);

// The spotlight pairs (Ch. 5.4.4) from BTFs: viewed from the zenith, lit from θ = 30°, φ = 0° →
// lit from θ = 30°, φ = `degrees`, as ln(Y + 1e-5) of the decoded slices (interpolated between the
// measured directions as rendering does). All BTFs must have one size; texels per degree come
// from their mmPerTexel at 57 cm.
CortexTrainingSet SpotlightTrainingSet(const std::vector<std::string> &btfs, double degrees);

}  // namespace bendrt
