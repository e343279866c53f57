// pbrt-v4's PMJ02BNSampler. The film positions of a pixel are its share of the first
// tile^2 x spp points of pmj02bn set 0 (the largest power-of-two tile of pixels whose points
// fit one set), so neighbouring pixels' samples are one (0,2)-net between them. Each further 2D
// request uses the next set (wrapping, with the sample index permuted once the sets run out),
// and 1D requests are stratified with a permuted stratum; both are offset per pixel and
// dimension by a Cranley-Patterson rotation read from blue-noise textures, so neighbouring
// pixels' rotations differ as much as they can.
// Differences from pbrt-v4: the point sets and the textures are bendrt's own (the same
// constructions, generated at build time: 16 textures of 64^2 where pbrt-v4 has 48 of 128^2),
// and the seed shifts the textures (pbrt-v4's seed changes only the permutations).
#pragma once
#include <memory>
#include <vector>

#include "renderer/samplers/sampler.h"

namespace bendrt {

class Pmj02bnSampler final : public Sampler {
  public:
    // spp: a power of two, at most kPmj02bnSamplesPerSet (the factory rounds and checks).
    Pmj02bnSampler(int spp, int seed);
    int SamplesPerPixel() const override { return spp_; }
    void StartPixelSample(Point2i p, int sampleIndex, int dimension) override {
        pixel_ = p;
        sampleIndex_ = sampleIndex;
        dimension_ = std::max(2, dimension);
    }
    float Get1D() override;
    Point2f Get2D() override;
    Point2f GetPixel2D() override;
    std::unique_ptr<Sampler> Clone() const override { return std::make_unique<Pmj02bnSampler>(*this); }
    std::string ToString() const override;
    int PixelTileSize() const { return tile_; }

  private:
    uint64_t PixelHash() const;
    float Offset(int dimension) const;
    int spp_, seed_, tile_;
    // Per pixel of the tile, its spp film offsets in progressive order (shared by the clones).
    std::shared_ptr<const std::vector<Point2f>> pixelSamples_;
    Point2i pixel_;
    int sampleIndex_ = 0, dimension_ = 2;
};

}  // namespace bendrt
