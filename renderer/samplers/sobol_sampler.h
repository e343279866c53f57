// pbrt-v4's SobolSampler: one Sobol' sequence over the whole image. The first two dimensions,
// scaled by the image side rounded up to a power of two, are the film position, so a pixel's
// samples are the sequence's points that fall in it (found by SobolPixelIndex); every other
// dimension (2 ... 1023, then wrapping to 2) is that point's next coordinate, randomised per
// dimension by a hash of (dimension, seed).
#pragma once
#include "renderer/samplers/sampler.h"
#include "renderer/samplers/sobol_sequence.h"

namespace bendrt {

class SobolSampler final : public Sampler {
  public:
    SobolSampler(int spp, Point2i resolution, SobolRandomization r, int seed);
    int SamplesPerPixel() const override { return spp_; }
    void StartPixelSample(Point2i p, int sampleIndex, int dimension) override;
    float Get1D() override;
    Point2f Get2D() override;
    Point2f GetPixel2D() override;
    std::unique_ptr<Sampler> Clone() const override { return std::make_unique<SobolSampler>(*this); }
    std::string ToString() const override;
    uint64_t SobolIndex() const { return sobolIndex_; }

  private:
    float Dimension(int d) const;
    int spp_, scale_;
    SobolRandomization randomization_;
    int seed_;
    SobolPixelIndex pixelIndex_;
    Point2i pixel_;
    int dimension_ = 2;
    uint64_t sobolIndex_ = 0;
};

}  // namespace bendrt
