// Blue-noise dither textures by void and cluster (Ulichney 1993), the per-pixel offsets
// pbrt-v4's pmj02bn sampler rotates its points by (pbrt-v4 ships textures of this kind; bendrt
// generates its own at build time, tools/make_sampler_tables.cpp). Each texture is a ranking of
// its pixels: thresholding it at any level gives an evenly spread (blue-noise) point pattern,
// so neighbouring pixels get offsets far apart and the error looks like fine grain.
#pragma once
#include <cstdint>
#include <vector>

namespace bendrt {

// A size x size texture (row-major) holding every rank 0 .. size^2 - 1 once, deterministic in
// `seed`; energy is a toroidal Gaussian of standard deviation `sigma` pixels.
std::vector<uint32_t> VoidAndClusterRanks(int size, uint64_t seed, float sigma = 1.5f);

}  // namespace bendrt
