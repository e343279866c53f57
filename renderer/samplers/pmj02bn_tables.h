// The pmj02bn point sets the pmj02bn sampler draws from, generated at build time by
// tools/make_pmj02bn_tables.cpp (renderer/samplers/pmj02_construction.h) into
// <build>/generated/pmj02bn_tables.cpp. Each set is a progressive (0,2)-sequence of 4096 points.
#pragma once
#include <cstdint>

#include "renderer/core/vecmath.h"

namespace bendrt {

constexpr int kPmj02bnSets = 5;
constexpr int kPmj02bnSamplesPerSet = 4096;

extern const uint32_t kPmj02bnTables[kPmj02bnSets][kPmj02bnSamplesPerSet][2];

inline Point2f Pmj02bnSample(int set, int index) {
    const uint32_t *p = kPmj02bnTables[set % kPmj02bnSets][index % kPmj02bnSamplesPerSet];
    return {float(p[0] * 0x1p-32), float(p[1] * 0x1p-32)};
}

}  // namespace bendrt
