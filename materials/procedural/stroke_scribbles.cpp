#include "materials/procedural/stroke_scribbles.h"

#include <cmath>
#include <stdexcept>

#include "core/rng.h"

namespace bendrt {

namespace {

std::vector<uint8_t> Draw(const std::vector<float> &mask, int w, int h, Vector2f a1, Vector2f a2, const ScribbleOptions &o,
                          int kErode, int kBrush) {
    // Inside[c]: texels of class c (fg: coverage 1, bg: coverage 0) whose (2 kErode + 1)^2
    // neighbourhood is entirely of that class.
    std::vector<char> inside[2];
    for (int c = 0; c < 2; ++c) {
        inside[c].assign(size_t(w) * h, 0);
        for (int y = kErode; y < h - kErode; ++y)
            for (int x = kErode; x < w - kErode; ++x) {
                bool ok = true;
                for (int dy = -kErode; dy <= kErode && ok; ++dy)
                    for (int dx = -kErode; dx <= kErode && ok; ++dx) {
                        float m = mask[size_t(y + dy) * w + x + dx];
                        ok = c == 0 ? m >= 0.999f : m <= 0.001f;
                    }
                inside[c][size_t(y) * w + x] = ok;
            }
    }
    std::vector<uint8_t> rgb(size_t(w) * h * 3, 0);
    RNG rng(o.seed, 0x5eed5c71b1e5ull);
    const float shortest = std::min(Length(Vector3f(a1.x, a1.y, 0)), Length(Vector3f(a2.x, a2.y, 0)));
    const int steps = std::max(4, int(o.lengthCells * shortest));
    // Cells: the centre cell and its neighbours along a1 and a2 (then further out), in that order.
    const Vector2f centre(w / 2.f, h / 2.f);
    const Vector2f offsets[] = {{0, 0}, a1, a2, a1 + a2, a1 * -1.f, a2 * -1.f};
    for (int cell = 0; cell < std::min(o.cells, 6); ++cell) {
        Vector2f anchor = centre + offsets[cell];
        for (int c = 0; c < 2; ++c) {
            // Start: the texel of the class nearest the anchor (within the cell's reach).
            int sx = -1, sy = -1;
            float best = 0.75f * shortest;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x)
                    if (inside[c][size_t(y) * w + x]) {
                        float d = std::hypot(x - anchor.x, y - anchor.y);
                        if (d < best) best = d, sx = x, sy = y;
                    }
            if (sx < 0) continue;
            float angle = 2 * Pi * rng.Uniform();
            int x = sx, y = sy;
            for (int s = 0; s < steps; ++s) {
                for (int dy = -kBrush; dy <= kBrush; ++dy)
                    for (int dx = -kBrush; dx <= kBrush; ++dx) {
                        uint8_t *p = &rgb[(size_t(y + dy) * w + x + dx) * 3];
                        p[0] = c == 0 ? 255 : 0;
                        p[2] = c == 0 ? 0 : 255;
                    }
                // Wander: keep the heading with a little noise; turn when the next texel leaves the class.
                bool moved = false;
                for (int tries = 0; tries < 12 && !moved; ++tries) {
                    float a = angle + (tries == 0 ? 0.4f * (rng.Uniform() - 0.5f) : 2 * Pi * rng.Uniform());
                    int nx = int(std::lround(x + std::cos(a))), ny = int(std::lround(y + std::sin(a)));
                    if ((nx != x || ny != y) && nx >= 0 && ny >= 0 && nx < w && ny < h && inside[c][size_t(ny) * w + nx]) {
                        x = nx, y = ny, angle = a, moved = true;
                    }
                }
                if (!moved) break;
            }
        }
    }
    return rgb;
}

}  // namespace

std::vector<uint8_t> DrawScribbles(const std::vector<float> &mask, int w, int h, Vector2f a1, Vector2f a2,
                                   const ScribbleOptions &o) {
    // A 3-texel brush inside the class eroded by 2; for thin regions a 1-texel brush eroded by 1:
    // either way every stroke texel's 3 x 3 neighbourhood is of its own class.
    for (auto [erode, brush] : {std::pair{2, 1}, std::pair{1, 0}}) {
        std::vector<uint8_t> rgb = Draw(mask, w, h, a1, a2, o, erode, brush);
        bool any[2] = {false, false};
        for (size_t i = 0; i < size_t(w) * h; ++i) any[0] |= rgb[3 * i] == 255, any[1] |= rgb[3 * i + 2] == 255;
        if (any[0] && any[1]) return rgb;
    }
    throw std::invalid_argument("a class has no texel whose 3 x 3 neighbourhood is entirely of that class");
}

}  // namespace bendrt
