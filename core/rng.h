// PCG32 random number generator (O'Neill 2014) and the hashing used to derive
// deterministic streams from (pixel, sample index, seed).
#pragma once
#include <cstdint>
#include <cstring>

#include "core/vecmath.h"

namespace bendrt {

inline uint64_t MixBits(uint64_t v) {
    v ^= (v >> 31);
    v *= 0x7fb5d329728ea185ULL;
    v ^= (v >> 27);
    v *= 0x81dadef4bc2dd44dULL;
    v ^= (v >> 33);
    return v;
}

// MurmurHash64A over the bytes of the arguments.
inline uint64_t MurmurHash64A(const unsigned char *key, size_t len, uint64_t seed) {
    const uint64_t m = 0xc6a4a7935bd1e995ull;
    const int r = 47;
    uint64_t h = seed ^ (len * m);
    const unsigned char *end = key + 8 * (len / 8);
    while (key != end) {
        uint64_t k;
        std::memcpy(&k, key, sizeof(uint64_t));
        key += 8;
        k *= m;
        k ^= k >> r;
        k *= m;
        h ^= k;
        h *= m;
    }
    switch (len & 7) {
    case 7: h ^= uint64_t(key[6]) << 48; [[fallthrough]];
    case 6: h ^= uint64_t(key[5]) << 40; [[fallthrough]];
    case 5: h ^= uint64_t(key[4]) << 32; [[fallthrough]];
    case 4: h ^= uint64_t(key[3]) << 24; [[fallthrough]];
    case 3: h ^= uint64_t(key[2]) << 16; [[fallthrough]];
    case 2: h ^= uint64_t(key[1]) << 8; [[fallthrough]];
    case 1: h ^= uint64_t(key[0]); h *= m;
    }
    h ^= h >> r;
    h *= m;
    h ^= h >> r;
    return h;
}

template <typename... Args> uint64_t Hash(Args... args) {
    constexpr size_t sz = (sizeof(Args) + ... + 0);
    unsigned char buf[sz];
    size_t off = 0;
    ((std::memcpy(buf + off, &args, sizeof(Args)), off += sizeof(Args)), ...);
    return MurmurHash64A(buf, sz, 0);
}

class RNG {
  public:
    RNG() : state_(0x853c49e6748fea9bULL), inc_(0xda3e39cb94b95bdbULL) {}
    RNG(uint64_t seqIndex, uint64_t offset) { SetSequence(seqIndex, offset); }
    explicit RNG(uint64_t seqIndex) { SetSequence(seqIndex, MixBits(seqIndex)); }

    void SetSequence(uint64_t seqIndex, uint64_t offset) {
        state_ = 0u;
        inc_ = (seqIndex << 1u) | 1u;
        Uniform32();
        state_ += offset;
        Uniform32();
    }
    uint32_t Uniform32() {
        uint64_t old = state_;
        state_ = old * 0x5851f42d4c957f2dULL + inc_;
        uint32_t xorshifted = uint32_t(((old >> 18u) ^ old) >> 27u);
        uint32_t rot = uint32_t(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((~rot + 1u) & 31));
    }
    float Uniform() { return std::min(OneMinusEpsilon, float(Uniform32()) * 0x1p-32f); }
    // Skips ahead by delta steps in O(log delta) (Brown 1994).
    void Advance(int64_t idelta) {
        uint64_t curMult = 0x5851f42d4c957f2dULL, curPlus = inc_, accMult = 1u, accPlus = 0u;
        uint64_t delta = uint64_t(idelta);
        while (delta > 0) {
            if (delta & 1) {
                accMult *= curMult;
                accPlus = accPlus * curMult + curPlus;
            }
            curPlus = (curMult + 1) * curPlus;
            curMult *= curMult;
            delta /= 2;
        }
        state_ = accMult * state_ + accPlus;
    }

  private:
    uint64_t state_, inc_;
};

}  // namespace bendrt
