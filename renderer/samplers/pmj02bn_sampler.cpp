#include "renderer/samplers/pmj02bn_sampler.h"

#include <bit>
#include <cmath>
#include <stdexcept>

#include "renderer/samplers/sampler_tables.h"

namespace bendrt {

Pmj02bnSampler::Pmj02bnSampler(int spp, int seed) : spp_(spp), seed_(seed) {
    if (spp < 1 || spp > kPmj02bnSamplesPerSet || !std::has_single_bit(uint32_t(spp)))
        throw std::invalid_argument("pmj02bn sampler: " + std::to_string(spp) +
                                    " samples per pixel is not a power of two up to " +
                                    std::to_string(kPmj02bnSamplesPerSet));
    // The largest power-of-two tile with tile^2 * spp points in one set: those points are a
    // (0,2)-net, so each of the tile's pixels (an elementary interval) holds exactly spp of them.
    tile_ = 1;
    while (4 * tile_ * tile_ * spp <= kPmj02bnSamplesPerSet) tile_ *= 2;
    auto samples = std::make_shared<std::vector<Point2f>>(size_t(tile_) * tile_ * spp);
    std::vector<int> filled(size_t(tile_) * tile_, 0);
    for (int i = 0; i < tile_ * tile_ * spp; ++i) {
        const uint32_t *p = kPmj02bnTables[0][i];
        // In double: the pixel a point falls in must not change by rounding.
        double x = p[0] * 0x1p-32 * tile_, y = p[1] * 0x1p-32 * tile_;
        int px = int(x), py = int(y);
        size_t pixel = size_t(py) * tile_ + px;
        if (filled[pixel] == spp) throw std::logic_error("pmj02bn tables: set 0 is not a (0,2)-net");
        (*samples)[pixel * spp + size_t(filled[pixel]++)] =
            Point2f(std::min(float(x - px), OneMinusEpsilon), std::min(float(y - py), OneMinusEpsilon));
    }
    pixelSamples_ = std::move(samples);
}

uint64_t Pmj02bnSampler::PixelHash() const {
    return Hash(pixel_.x, pixel_.y, dimension_, seed_);  // as the other samplers' permutations
}

float Pmj02bnSampler::Offset(int dimension) const {
    // Dimension d reads texture d mod 16; each further round of 16 dimensions, and each seed,
    // shifts the textures on the torus (a shifted blue-noise texture is still blue noise).
    const uint64_t h = Hash(dimension / kBlueNoiseTextures, seed_);
    const int r = kBlueNoiseResolution;
    return BlueNoise(dimension, Point2i{pixel_.x + int(h % uint64_t(r)), pixel_.y + int((h >> 16) % uint64_t(r))});
}

float Pmj02bnSampler::Get1D() {
    int index = PermutationElement(uint32_t(sampleIndex_), uint32_t(spp_), uint32_t(PixelHash()));
    float delta = Offset(dimension_);
    ++dimension_;
    return std::min((index + delta) / spp_, OneMinusEpsilon);
}

Point2f Pmj02bnSampler::Get2D() {
    int index = sampleIndex_;
    int set = dimension_ / 2;
    // Past the last set the sets repeat; a permuted index keeps the repeats decorrelated.
    if (set >= kPmj02bnSets) index = PermutationElement(uint32_t(sampleIndex_), uint32_t(spp_), uint32_t(PixelHash()));
    Point2f u = Pmj02bnSample(set, index);
    u.x += Offset(dimension_);
    u.y += Offset(dimension_ + 1);
    if (u.x >= 1) u.x -= 1;
    if (u.y >= 1) u.y -= 1;
    dimension_ += 2;
    return {std::min(u.x, OneMinusEpsilon), std::min(u.y, OneMinusEpsilon)};
}

Point2f Pmj02bnSampler::GetPixel2D() {
    int px = ((pixel_.x % tile_) + tile_) % tile_, py = ((pixel_.y % tile_) + tile_) % tile_;
    return (*pixelSamples_)[(size_t(py) * tile_ + px) * spp_ + size_t(sampleIndex_ % spp_)];
}

std::string Pmj02bnSampler::ToString() const {
    return "pmj02bn spp=" + std::to_string(spp_) + " tile=" + std::to_string(tile_);
}

}  // namespace bendrt
