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

// Every prime base's constants, made once. A 32-bit division is ~25 cycles and a float
// radical inverse in a small base takes up to 24 of them: multiplying by the reciprocal
// instead made the sampler a third as costly.
const HaltonSampler::Base *Bases() {
    static const std::vector<HaltonSampler::Base> bases = [] {
        std::vector<HaltonSampler::Base> b;
        for (int base : Primes()) {
            HaltonSampler::Base c{uint32_t(base), 0, 1, UINT64_MAX / uint64_t(base) + 1};
            // pbrt-v4's loop bound and its rounding of base^-n.
            const float invBase = 1.f / float(base);
            while (1 - float(base - 1) * c.scale < 1) {
                ++c.nDigits;
                c.scale *= invBase;
            }
            b.push_back(c);
        }
        return b;
    }();
    return bases.data();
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
    const Base &b = Bases()[baseIndex];
    const uint64_t base = b.base;
    const float invBase = 1.f / float(base);
    uint64_t reversed = 0;
    float invBaseM = 1;
    while (a) {
        const uint64_t next = b.Quotient(a);
        reversed = reversed * base + (a - next * base);
        invBaseM *= invBase;
        a = next;
    }
    return std::min(reversed * invBaseM, OneMinusEpsilon);
}

HaltonSampler::HaltonSampler(int spp, Point2i resolution, HaltonRandomization r, int seed)
    : bases_(Bases()), spp_(spp), randomization_(r) {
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
    : seed_(seed), made_(new std::atomic<const PermutedDigits *>[kPrimeTableSize]), tables_(kPrimeTableSize) {
    for (int i = 0; i < kPrimeTableSize; ++i) made_[size_t(i)].store(nullptr, std::memory_order_relaxed);
}

const HaltonSampler::PermutedDigits &HaltonSampler::DigitPermutations::Make(int dimension) const {
    std::lock_guard<std::mutex> lock(mutex_);
    if (const PermutedDigits *t = made_[size_t(dimension)].load(std::memory_order_acquire)) return *t;
    const Base &b = Bases()[dimension];
    const uint64_t base = b.base, baseSeed = Hash(int(base), seed_);
    const size_t n = size_t(b.nDigits);
    auto t = std::make_unique<PermutedDigits>();
    t->perm.resize(n * base);
    for (size_t d = 0; d < n; ++d) {
        const uint64_t dseed = MixBits(Hash(int(d), baseSeed));
        for (uint64_t v = 0; v < base; ++v)
            t->perm[d * base + v] = uint16_t(PermutationElement(uint32_t(v), uint32_t(base), uint32_t(dseed)));
    }
    t->power.assign(n + 1, 1);
    t->zeroTail.assign(n + 1, 0);
    for (size_t d = n; d-- > 0;) {
        t->power[d] = t->power[d + 1] * base;
        t->zeroTail[d] = uint64_t(t->perm[d * base]) * t->power[d + 1] + t->zeroTail[d + 1];
    }
    made_[size_t(dimension)].store(t.get(), std::memory_order_release);
    tables_[size_t(dimension)] = std::move(t);
    return *tables_[size_t(dimension)];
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
    const Base &b = bases_[dimension];
    const uint64_t base = b.base;
    uint64_t a = haltonIndex_, reversed = 0;
    switch (randomization_) {
    case HaltonRandomization::None: return RadicalInverse(dimension, haltonIndex_);
    case HaltonRandomization::PermuteDigits: {
        // Every digit (zeros above the index's own included) is permuted, as pbrt-v4 does; the
        // zeros' share is tabulated.
        const PermutedDigits &t = permutations_->For(dimension);
        int d = 0;
        for (; a != 0 && d < b.nDigits; ++d) {
            const uint64_t next = b.Quotient(a);
            reversed = reversed * base + t.perm[size_t(d) * base + (a - next * base)];
            a = next;
        }
        reversed = reversed * t.power[size_t(d)] + t.zeroTail[size_t(d)];
        return std::min(b.scale * float(reversed), OneMinusEpsilon);
    }
    case HaltonRandomization::Owen: {
        const float invBase = 1.f / float(base);
        float invBaseM = 1;
        const uint64_t hash = MixBits(1 + (uint64_t(dimension) << 4));
        while (1 - invBaseM < 1) {
            const uint64_t next = b.Quotient(a);
            int digit = int(a - next * base);
            // Each digit permuted by a hash of the digits above it: nested (Owen) scrambling.
            digit = PermutationElement(uint32_t(digit), uint32_t(base), uint32_t(MixBits(hash ^ reversed)));
            reversed = reversed * base + uint64_t(digit);
            invBaseM *= invBase;
            a = next;
        }
        return std::min(invBaseM * float(reversed), OneMinusEpsilon);
    }
    }
    return 0;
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
