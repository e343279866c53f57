// The tables the pmj02bn sampler draws from, generated at build time by
// tools/make_sampler_tables.cpp into <build>/generated/sampler_tables.cpp:
//  - pmj02bn point sets (renderer/samplers/pmj02_construction.h), each a progressive
//    (0,2)-sequence of 4096 points, as 32-bit fixed point;
//  - blue-noise dither textures (renderer/samplers/blue_noise_construction.h), each a ranking
//    of its 64 x 64 pixels scaled to 16 bits, for the per-pixel rotation offsets.
#pragma once
#include <cstdint>

#include "core/vecmath.h"

namespace bendrt {

constexpr int kPmj02bnSets = 5;
constexpr int kPmj02bnSamplesPerSet = 4096;
extern const uint32_t kPmj02bnTables[kPmj02bnSets][kPmj02bnSamplesPerSet][2];

constexpr int kBlueNoiseTextures = 16;
constexpr int kBlueNoiseResolution = 64;
extern const uint16_t kBlueNoiseTables[kBlueNoiseTextures][kBlueNoiseResolution][kBlueNoiseResolution];

inline Point2f Pmj02bnSample(int set, int index) {
    const uint32_t *p = kPmj02bnTables[set % kPmj02bnSets][index % kPmj02bnSamplesPerSet];
    return {float(p[0] * 0x1p-32), float(p[1] * 0x1p-32)};
}

// The offset in [0, 1) of texture `texture` at pixel p (row y, column x; the textures tile).
inline float BlueNoise(int texture, Point2i p) {
    const int r = kBlueNoiseResolution;
    return kBlueNoiseTables[texture % kBlueNoiseTextures][((p.y % r) + r) % r][((p.x % r) + r) % r] * (1.f / 65536.f);
}

}  // namespace bendrt
