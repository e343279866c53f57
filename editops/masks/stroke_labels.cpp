#include "editops/masks/stroke_labels.h"

#include <stdexcept>

namespace bendrt {

StrokeLabels LabelStrokes(const std::vector<float> &pixels, int width, int height, int channels, int expectWidth,
                          int expectHeight) {
    if (width != expectWidth || height != expectHeight)
        throw std::invalid_argument("strokes are " + std::to_string(width) + "x" + std::to_string(height) +
                                    ", the material " + std::to_string(expectWidth) + "x" +
                                    std::to_string(expectHeight));
    if (channels < 3) throw std::invalid_argument("strokes must be an RGB or RGBA image (this one has " +
                                                  std::to_string(channels) + " channel(s))");
    if (pixels.size() != size_t(width) * height * channels) throw std::invalid_argument("strokes: pixel buffer size");
    StrokeLabels s{width, height, std::vector<int8_t>(size_t(width) * height, 0), {}, {}};
    for (size_t i = 0; i < s.label.size(); ++i) {
        const float *p = &pixels[i * channels];
        if (channels >= 4 && p[3] < 128) continue;  // transparent paint is no paint
        if (p[0] > 200 && p[1] < 60 && p[2] < 60) {
            s.label[i] = 1;
            s.foreground.push_back(int(i));
        } else if (p[0] < 60 && p[1] < 60 && p[2] > 200) {
            s.label[i] = -1;
            s.background.push_back(int(i));
        }
    }
    if (s.foreground.empty()) throw std::invalid_argument("strokes: no foreground stroke (red: R > 200, G < 60, B < 60)");
    if (s.background.empty()) throw std::invalid_argument("strokes: no background stroke (blue: R < 60, G < 60, B > 200)");
    return s;
}

}  // namespace bendrt
