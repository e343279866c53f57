// pbrt-v4's HaltonSampler: one Halton sequence over the whole image (bases 2 and 3 place the
// first two dimensions inside the pixel, the image tiled every 128 pixels per axis), later
// dimensions the radical inverses in the following primes (1000 of them, then wrapping to
// dimension 2), randomised by per-digit random permutations (default), Owen scrambling, or not.
#pragma once
#include <atomic>
#include <cstdint>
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

    // One prime base's constants for the digit loops.
    struct Base {
        uint32_t base;
        int nDigits;        // the base-b digits a float radical inverse resolves (pbrt-v4's loop bound)
        float scale;        // base^-nDigits, rounded as pbrt-v4's loop rounds it
        uint64_t reciprocal;  // Lemire et al. 2019: a / base = (a * reciprocal) >> 64 for 32-bit a
        uint64_t Quotient(uint64_t a) const {
            return a <= UINT32_MAX ? uint64_t((static_cast<unsigned __int128>(reciprocal) * a) >> 64) : a / base;
        }
    };

  private:
    float SampleDimension(int dimension) const;
    const Base *bases_;  // kPrimeTableSize of them, shared by every sampler
    int spp_;
    HaltonRandomization randomization_;
    int baseScales_[2], baseExponents_[2];
    int64_t multInverse_[2];
    uint64_t haltonIndex_ = 0;
    int dimension_ = 0;
    // Shared by the clones: one table of digit permutations per prime base, each made on the
    // dimension's first use (a path uses tens of the 1000 dimensions; making all of them was a
    // fifth of a small scene's start-up).
    struct PermutedDigits {
        std::vector<uint16_t> perm;  // digit d's permutation at [d * base, (d + 1) * base)
        // Once the index has no digits left, each further digit is 0 and permutes to perm[d][0]:
        // digits d... contribute power[d] = base^(nDigits - d) as a shift and zeroTail[d].
        std::vector<uint64_t> power, zeroTail;
    };
    class DigitPermutations {
      public:
        explicit DigitPermutations(int seed);
        const PermutedDigits &For(int dimension) const {
            const PermutedDigits *t = made_[size_t(dimension)].load(std::memory_order_acquire);
            return t ? *t : Make(dimension);
        }

      private:
        const PermutedDigits &Make(int dimension) const;
        int seed_;
        mutable std::mutex mutex_;
        mutable std::unique_ptr<std::atomic<const PermutedDigits *>[]> made_;
        mutable std::vector<std::unique_ptr<PermutedDigits>> tables_;
    };
    std::shared_ptr<const DigitPermutations> permutations_;
};

}  // namespace bendrt
