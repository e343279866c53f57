#include "renderer/samplers/halton_sampler.h"

#include <utility>

namespace bendrt {

namespace {
const std::vector<int> &Primes() {
    static const std::vector<int> primes = [] {
        std::vector<int> p;
        for (int n = 2; int(p.size()) < HaltonSampler::kPrimeTableSize; ++n) {
            bool prime = true;
            for (int q : p) {
                if (q * q > n) break;
                if (n % q == 0) {
                    prime = false;
                    break;
                }
            }
            if (prime) p.push_back(n);
        }
        return p;
    }();
    return primes;
}

// The number of base-b digits a float radical inverse resolves (pbrt-v4's loop bound).
int DigitCount(int base) {
    float invBase = 1.f / base, invBaseM = 1;
    int n = 0;
    while (1 - (base - 1) * invBaseM < 1) {
        ++n;
        invBaseM *= invBase;
    }
    return n;
}

// The digit-reversed index whose radical inverse is `inverse` / base^nDigits.
uint64_t InverseRadicalInverse(uint64_t inverse, int base, int nDigits) {
    uint64_t index = 0;
    for (int i = 0; i < nDigits; ++i) {
        index = index * uint64_t(base) + inverse % uint64_t(base);
        inverse /= uint64_t(base);
    }
    return index;
}

// x with a * x = 1 (mod n), for coprime a and n.
int64_t MultiplicativeInverse(int64_t a, int64_t n) {
    int64_t t = 0, newT = 1, r = n, newR = a % n;
    while (newR != 0) {
        int64_t q = r / newR;
        t = std::exchange(newT, t - q * newT);
        r = std::exchange(newR, r - q * newR);
    }
    return t < 0 ? t + n : t;
}
}  // namespace

int HaltonSampler::Prime(int i) { return Primes()[size_t(i)]; }

float HaltonSampler::RadicalInverse(int baseIndex, uint64_t a) {
    const int base = Prime(baseIndex);
    const float invBase = 1.f / base;
    uint64_t reversed = 0;
    float invBaseM = 1;
    while (a) {
        uint64_t next = a / uint64_t(base);
        reversed = reversed * uint64_t(base) + (a - next * uint64_t(base));
        invBaseM *= invBase;
        a = next;
    }
    return std::min(reversed * invBaseM, OneMinusEpsilon);
}

HaltonSampler::HaltonSampler(int spp, Point2i resolution, HaltonRandomization r, int seed)
    : spp_(spp), randomization_(r) {
    const int maxResolution = 128;  // pbrt-v4: the image repeats its sample pattern beyond this
    for (int i = 0; i < 2; ++i) {
        int base = i == 0 ? 2 : 3, scale = 1, exp = 0;
        while (scale < std::min(i == 0 ? resolution.x : resolution.y, maxResolution)) {
            scale *= base;
            ++exp;
        }
        baseScales_[i] = scale;
        baseExponents_[i] = exp;
    }
    multInverse_[0] = MultiplicativeInverse(baseScales_[1], baseScales_[0]);
    multInverse_[1] = MultiplicativeInverse(baseScales_[0], baseScales_[1]);
    if (r == HaltonRandomization::PermuteDigits) permutations_ = std::make_shared<const DigitPermutations>(seed);
}

HaltonSampler::DigitPermutations::DigitPermutations(int seed)
    : seed_(seed), once_(new std::once_flag[kPrimeTableSize]), tables_(kPrimeTableSize) {}

const std::vector<uint16_t> &HaltonSampler::DigitPermutations::For(int dimension) const {
    std::call_once(once_[dimension], [&] {
        const int base = Prime(dimension), nDigits = DigitCount(base);
        const uint64_t baseSeed = Hash(base, seed_);
        std::vector<uint16_t> p(size_t(nDigits) * size_t(base));
        for (int d = 0; d < nDigits; ++d) {
            uint64_t dseed = MixBits(Hash(d, baseSeed));
            for (int v = 0; v < base; ++v)
                p[size_t(d) * size_t(base) + size_t(v)] = uint16_t(PermutationElement(uint32_t(v), uint32_t(base), uint32_t(dseed)));
        }
        tables_[size_t(dimension)] = std::move(p);
    });
    return tables_[size_t(dimension)];
}

void HaltonSampler::StartPixelSample(Point2i p, int sampleIndex, int dimension) {
    haltonIndex_ = 0;
    const int64_t stride = int64_t(baseScales_[0]) * baseScales_[1];
    if (stride > 1) {
        for (int i = 0; i < 2; ++i) {
            int pm = ((i == 0 ? p.x : p.y) % 128 + 128) % 128;
            uint64_t offset = InverseRadicalInverse(uint64_t(pm), i == 0 ? 2 : 3, baseExponents_[i]);
            haltonIndex_ += offset * uint64_t(stride / baseScales_[i]) * uint64_t(multInverse_[i]);
        }
        haltonIndex_ %= uint64_t(stride);
    }
    haltonIndex_ += uint64_t(sampleIndex) * uint64_t(stride);
    dimension_ = std::max(2, dimension);
}

float HaltonSampler::SampleDimension(int dimension) const {
    const int base = Prime(dimension);
    const float invBase = 1.f / base;
    uint64_t a = haltonIndex_, reversed = 0;
    float invBaseM = 1;
    switch (randomization_) {
    case HaltonRandomization::None: return RadicalInverse(dimension, haltonIndex_);
    case HaltonRandomization::PermuteDigits: {
        const uint16_t *perm = permutations_->For(dimension).data();
        // Every digit (zeros above the index's own included) is permuted, as pbrt-v4 does. The
        // index fits 32 bits at any practical spp, and 32-bit division is the faster one.
        const bool narrow = a <= UINT32_MAX;
        for (int d = 0; 1 - (base - 1) * invBaseM < 1; ++d) {
            const uint64_t next = narrow ? uint64_t(uint32_t(a) / uint32_t(base)) : a / uint64_t(base);
            const int digit = int(a - next * uint64_t(base));
            reversed = reversed * uint64_t(base) + perm[size_t(d) * size_t(base) + size_t(digit)];
            invBaseM *= invBase;
            a = next;
        }
        break;
    }
    case HaltonRandomization::Owen: {
        const uint64_t hash = MixBits(1 + (uint64_t(dimension) << 4));
        while (1 - invBaseM < 1) {
            uint64_t next = a / uint64_t(base);
            int digit = int(a - next * uint64_t(base));
            // Each digit permuted by a hash of the digits above it: nested (Owen) scrambling.
            digit = PermutationElement(uint32_t(digit), uint32_t(base), uint32_t(MixBits(hash ^ reversed)));
            reversed = reversed * uint64_t(base) + uint64_t(digit);
            invBaseM *= invBase;
            a = next;
        }
        break;
    }
    }
    return std::min(invBaseM * float(reversed), OneMinusEpsilon);
}

float HaltonSampler::Get1D() {
    if (dimension_ >= kPrimeTableSize) dimension_ = 2;
    return SampleDimension(dimension_++);
}

Point2f HaltonSampler::Get2D() {
    if (dimension_ + 1 >= kPrimeTableSize) dimension_ = 2;
    int d = dimension_;
    dimension_ += 2;
    return {SampleDimension(d), SampleDimension(d + 1)};
}

Point2f HaltonSampler::GetPixel2D() {
    // The first two dimensions, unscrambled: the digits that select this pixel shifted away.
    return {RadicalInverse(0, haltonIndex_ >> baseExponents_[0]), RadicalInverse(1, haltonIndex_ / uint64_t(baseScales_[1]))};
}

}  // namespace bendrt
