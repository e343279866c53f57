// Samplers: every value is a deterministic function of (pixel, sample index, dimension,
// seed), so renders are bit-identical whatever the thread count or tile order.
#pragma once
#include <memory>
#include <string>

#include "core/paramdict.h"
#include "core/rng.h"

namespace bendrt {

class Sampler {
  public:
    virtual ~Sampler() = default;
    virtual int SamplesPerPixel() const = 0;
    virtual void StartPixelSample(Point2i p, int sampleIndex, int dimension = 0) = 0;
    virtual float Get1D() = 0;
    virtual Point2f Get2D() = 0;
    // The 2D sample for the film position (pbrt-v4 keeps it apart from the others).
    virtual Point2f GetPixel2D() { return Get2D(); }
    virtual std::unique_ptr<Sampler> Clone() const = 0;
    virtual std::string ToString() const = 0;
};

class IndependentSampler final : public Sampler {
  public:
    IndependentSampler(int spp, int seed) : spp_(spp), seed_(seed) {}
    int SamplesPerPixel() const override { return spp_; }
    void StartPixelSample(Point2i p, int sampleIndex, int dimension) override {
        rng_.SetSequence(Hash(p.x, p.y, seed_), 0);
        rng_.Advance(sampleIndex * 65536ull + dimension);
    }
    float Get1D() override { return rng_.Uniform(); }
    Point2f Get2D() override { float a = rng_.Uniform(); return {a, rng_.Uniform()}; }
    std::unique_ptr<Sampler> Clone() const override { return std::make_unique<IndependentSampler>(*this); }
    std::string ToString() const override { return "independent spp=" + std::to_string(spp_); }

  private:
    int spp_, seed_;
    RNG rng_;
};

// Jittered strata per dimension, decorrelated across dimensions by hashed permutations.
class StratifiedSampler final : public Sampler {
  public:
    StratifiedSampler(int xs, int ys, bool jitter, int seed) : xs_(xs), ys_(ys), jitter_(jitter), seed_(seed) {}
    int SamplesPerPixel() const override { return xs_ * ys_; }
    void StartPixelSample(Point2i p, int sampleIndex, int dimension) override;
    float Get1D() override;
    Point2f Get2D() override;
    std::unique_ptr<Sampler> Clone() const override { return std::make_unique<StratifiedSampler>(*this); }
    std::string ToString() const override;

  private:
    int xs_, ys_;
    bool jitter_;
    int seed_;
    Point2i pixel_;
    int sampleIndex_ = 0, dimension_ = 0;
    RNG rng_;
};

// pbrt-v4's ZSobolSampler (Ahmed and Wonka 2020): Owen-scrambled Sobol' points indexed
// along a randomly permuted Morton curve, so neighbouring pixels' samples are blue-noise
// distributed. Only the first two Sobol' dimensions are used, padded across dimensions.
class ZSobolSampler final : public Sampler {
  public:
    ZSobolSampler(int spp, Point2i resolution, int seed);
    int SamplesPerPixel() const override { return 1 << log2SPP_; }
    void StartPixelSample(Point2i p, int sampleIndex, int dimension) override;
    float Get1D() override;
    Point2f Get2D() override;
    std::unique_ptr<Sampler> Clone() const override { return std::make_unique<ZSobolSampler>(*this); }
    std::string ToString() const override;
    uint64_t SampleIndex() const;

  private:
    int log2SPP_, nBase4Digits_, seed_;
    uint64_t mortonIndex_ = 0;
    // Per pixel sample, the base-4 digits of the Morton index and the digits above each
    // (only the permutation chosen from them depends on the dimension).
    uint8_t digits_[32];
    uint64_t higherDigits_[32];
    int dimension_ = 0;
};

// Creates the scene's sampler. pbrt-v4 names that are not implemented map to the nearest
// implemented one with a one-line warning. `sppOverride` > 0 replaces pixelsamples.
std::unique_ptr<Sampler> CreateSampler(const std::string &type, const ParameterDictionary &params, const FileLoc &loc,
                                       Point2i resolution, int sppOverride, int seedOverride);

// Kensler's hashed permutation: element i of a random permutation of [0, n) chosen by p.
int PermutationElement(uint32_t i, uint32_t n, uint32_t p);
// Owen scrambling of a 32-bit fixed-point value (Laine and Karras / pbrt-v4's fast scrambler).
uint32_t FastOwenScramble(uint32_t v, uint32_t seed);

}  // namespace bendrt
