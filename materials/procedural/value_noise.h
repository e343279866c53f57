// Deterministic value noise and fractal sums of it, for the procedural materials: a hashed
// lattice of values in [-1, 1] interpolated with a quintic fade; reproducible for a seed.
#pragma once
#include <cmath>
#include <cstdint>

#include "core/rng.h"

namespace bendrt {

class ValueNoise {
  public:
    explicit ValueNoise(uint32_t seed) : seed_(seed) {}
    // Noise at p (lattice spacing 1), in [-1, 1].
    float operator()(float x, float y) const {
        float fx = std::floor(x), fy = std::floor(y);
        int ix = int(fx), iy = int(fy);
        float tx = Fade(x - fx), ty = Fade(y - fy);
        float a = Lattice(ix, iy), b = Lattice(ix + 1, iy), c = Lattice(ix, iy + 1), d = Lattice(ix + 1, iy + 1);
        return (1 - ty) * ((1 - tx) * a + tx * b) + ty * ((1 - tx) * c + tx * d);
    }
    // Sum of `octaves` octaves (lacunarity 2, gain 0.5), normalised to [-1, 1].
    float Fbm(float x, float y, int octaves = 4) const {
        float sum = 0, amp = 1, norm = 0;
        for (int o = 0; o < octaves; ++o) {
            sum += amp * ValueNoise(seed_ + 1013u * uint32_t(o))(x, y);
            norm += amp;
            amp *= 0.5f;
            x *= 2;
            y *= 2;
        }
        return sum / norm;
    }

  private:
    static float Fade(float t) { return t * t * t * (t * (t * 6 - 15) + 10); }
    float Lattice(int x, int y) const {
        return float(MixBits(Hash(x, y, seed_)) >> 40) * 0x1p-23f - 1.f;
    }
    uint32_t seed_;
};

}  // namespace bendrt
