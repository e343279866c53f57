// Strokes: an RGB(A) image of the texture's size in which a user painted the foreground in red
// (R > 200, G < 60, B < 60) and the background in blue (R < 60, G < 60, B > 200); every other
// texel is unlabelled. Values are the 8-bit code values (16-bit images scaled to 0-255).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace bendrt {

struct StrokeLabels {
    int width = 0, height = 0;
    std::vector<int8_t> label;  // +1 foreground, -1 background, 0 unlabelled; row-major
    std::vector<int> foreground, background;  // texel indices y * width + x, ascending
};

// `pixels` holds `channels` (>= 3) values per texel, row-major, in [0, 255]. Throws
// std::invalid_argument when the size is not width x height or a class has no stroke.
StrokeLabels LabelStrokes(const std::vector<float> &pixels, int width, int height, int channels, int expectWidth,
                          int expectHeight);

}  // namespace bendrt
