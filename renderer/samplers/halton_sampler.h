// pbrt-v4's HaltonSampler: one Halton sequence over the whole image (bases 2 and 3 place the
// first two dimensions inside the pixel, the image tiled every 128 pixels per axis), later
// dimensions the radical inverses in the following primes (1000 of them, then wrapping to
// dimension 2), randomised by per-digit random permutations (default), Owen scrambling, or not.
#pragma once
#include <memory>
#include <mutex>
#include <vector>

#include "renderer/samplers/sampler.h"

namespace bendrt {

enum class HaltonRandomization { None, PermuteDigits, Owen };

class HaltonSampler final : public Sampler {
  public:
    HaltonSampler(int spp, Point2i resolution, HaltonRandomization r, int seed);
    int SamplesPerPixel() const override { return spp_; }
    void StartPixelSample(Point2i p, int sampleIndex, int dimension) override;
    float Get1D() override;
    Point2f Get2D() override;
    Point2f GetPixel2D() override;
    std::unique_ptr<Sampler> Clone() const override { return std::make_unique<HaltonSampler>(*this); }
    std::string ToString() const override { return "halton spp=" + std::to_string(spp_); }

    uint64_t HaltonIndex() const { return haltonIndex_; }
    static constexpr int kPrimeTableSize = 1000;
    static int Prime(int i);
    static float RadicalInverse(int baseIndex, uint64_t a);

  private:
    float SampleDimension(int dimension) const;
    int spp_;
    HaltonRandomization randomization_;
    int baseScales_[2], baseExponents_[2];
    int64_t multInverse_[2];
    uint64_t haltonIndex_ = 0;
    int dimension_ = 0;
    // Shared by the clones: one table of digit permutations per prime base, each made on the
    // dimension's first use (a path uses tens of the 1000 dimensions; making all of them was a
    // fifth of a small scene's start-up).
    class DigitPermutations {
      public:
        explicit DigitPermutations(int seed);
        const std::vector<uint16_t> &For(int dimension) const;

      private:
        int seed_;
        mutable std::unique_ptr<std::once_flag[]> once_;
        mutable std::vector<std::vector<uint16_t>> tables_;
    };
    std::shared_ptr<const DigitPermutations> permutations_;
};

}  // namespace bendrt
