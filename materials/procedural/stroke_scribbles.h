// Strokes drawn from a ground-truth mask the way a user draws them, for testing the
// stroke-driven masks: in each of a few lattice cells near the map's centre one short scribble
// in the foreground and one in the background, each a seeded random walk of a 3-texel brush
// that stays inside its class eroded by 2 texels (thin regions: a 1-texel brush, eroded by 1),
// so no stroke touches the other class (the thesis' requirement S_F ∩ B = S_B ∩ F = ∅).
#pragma once
#include <cstdint>
#include <vector>

#include "core/vecmath.h"

namespace bendrt {

struct ScribbleOptions {
    int cells = 3;          // lattice cells with strokes
    float lengthCells = 0.35f;  // scribble length, in units of the shorter lattice vector
    uint32_t seed = 1;
};

// RGB, 8 bit, width x height: red (255, 0, 0) foreground, blue (0, 0, 255) background, black
// elsewhere. `mask` is the foreground coverage in [0, 1]; a1, a2 the lattice vectors (texels).
// Throws std::invalid_argument when a class has no texel whose 3 x 3 neighbourhood is all its own.
std::vector<uint8_t> DrawScribbles(const std::vector<float> &mask, int width, int height, Vector2f a1, Vector2f a2,
                                   const ScribbleOptions &options);

}  // namespace bendrt
