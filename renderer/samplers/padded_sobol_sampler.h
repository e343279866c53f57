// pbrt-v4's PaddedSobolSampler: per pixel, the first two dimensions of the Sobol' (0,2)-sequence
// for every 1D or 2D request, the sample index permuted and the points scrambled by a hash of
// (pixel, dimension, seed), so dimensions are decorrelated while each pair stays stratified.
#pragma once
#include "renderer/samplers/sampler.h"
#include "renderer/samplers/sobol_sequence.h"

namespace bendrt {

class PaddedSobolSampler final : public Sampler {
  public:
    PaddedSobolSampler(int spp, SobolRandomization r, int seed) : spp_(spp), randomization_(r), seed_(seed) {}
    int SamplesPerPixel() const override { return spp_; }
    void StartPixelSample(Point2i p, int sampleIndex, int dimension) override {
        pixel_ = p;
        sampleIndex_ = sampleIndex;
        dimension_ = dimension;
    }
    float Get1D() override;
    Point2f Get2D() override;
    std::unique_ptr<Sampler> Clone() const override { return std::make_unique<PaddedSobolSampler>(*this); }
    std::string ToString() const override { return "paddedsobol spp=" + std::to_string(spp_); }

  private:
    float Dimension(int d, uint32_t index, uint32_t hash) const;
    int spp_;
    SobolRandomization randomization_;
    int seed_;
    Point2i pixel_;
    int sampleIndex_ = 0, dimension_ = 0;
};

}  // namespace bendrt
