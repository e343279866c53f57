#include "renderer/samplers/sampler.h"

#include "core/registry.h"

#include "renderer/samplers/halton_sampler.h"
#include "renderer/samplers/padded_sobol_sampler.h"
#include "renderer/samplers/pmj02bn_sampler.h"
#include "renderer/samplers/sampler_tables.h"
#include "renderer/samplers/sobol_sampler.h"
#include "renderer/samplers/sobol_2d.h"

#include <array>
#include <bit>

namespace bendrt {

int PermutationElement(uint32_t i, uint32_t l, uint32_t p) {
    uint32_t w = l - 1;
    w |= w >> 1;
    w |= w >> 2;
    w |= w >> 4;
    w |= w >> 8;
    w |= w >> 16;
    do {
        i ^= p;
        i *= 0xe170893d;
        i ^= p >> 16;
        i ^= (i & w) >> 4;
        i ^= p >> 8;
        i *= 0x0929eb3f;
        i ^= p >> 23;
        i ^= (i & w) >> 1;
        i *= 1 | p >> 27;
        i *= 0x6935fa69;
        i ^= (i & w) >> 11;
        i *= 0x74dcb303;
        i ^= (i & w) >> 2;
        i *= 0x9e501cc3;
        i ^= (i & w) >> 2;
        i *= 0xc860a3df;
        i &= w;
        i ^= i >> 5;
    } while (i >= l);
    return int((i + p) % l);
}

uint32_t FastOwenScramble(uint32_t v, uint32_t seed) { return FastOwenScrambleInline(v, seed); }

// --- stratified -----------------------------------------------------------------------
void StratifiedSampler::StartPixelSample(Point2i p, int sampleIndex, int dimension) {
    pixel_ = p;
    sampleIndex_ = sampleIndex;
    dimension_ = dimension;
    rng_.SetSequence(Hash(p.x, p.y, seed_), 0);
    rng_.Advance(sampleIndex * 65536ull + dimension);
}

float StratifiedSampler::Get1D() {
    uint64_t hash = Hash(pixel_.x, pixel_.y, dimension_, seed_);
    int n = SamplesPerPixel();
    int stratum = PermutationElement(uint32_t(sampleIndex_), uint32_t(n), uint32_t(hash));
    ++dimension_;
    float delta = jitter_ ? rng_.Uniform() : 0.5f;
    return std::min((stratum + delta) / n, OneMinusEpsilon);
}

Point2f StratifiedSampler::Get2D() {
    uint64_t hash = Hash(pixel_.x, pixel_.y, dimension_, seed_);
    int n = SamplesPerPixel();
    int stratum = PermutationElement(uint32_t(sampleIndex_), uint32_t(n), uint32_t(hash));
    dimension_ += 2;
    int x = stratum % xs_, y = stratum / xs_;
    float dx = jitter_ ? rng_.Uniform() : 0.5f, dy = jitter_ ? rng_.Uniform() : 0.5f;
    return {std::min((x + dx) / xs_, OneMinusEpsilon), std::min((y + dy) / ys_, OneMinusEpsilon)};
}

std::string StratifiedSampler::ToString() const {
    return "stratified " + std::to_string(xs_) + "x" + std::to_string(ys_) + (jitter_ ? " jittered" : "");
}

// --- zsobol -----------------------------------------------------------------------------
static uint64_t LeftShift2(uint64_t x) {
    x &= 0xffffffff;
    x = (x ^ (x << 16)) & 0x0000ffff0000ffff;
    x = (x ^ (x << 8)) & 0x00ff00ff00ff00ff;
    x = (x ^ (x << 4)) & 0x0f0f0f0f0f0f0f0f;
    x = (x ^ (x << 2)) & 0x3333333333333333;
    x = (x ^ (x << 1)) & 0x5555555555555555;
    return x;
}
static uint64_t EncodeMorton2(uint32_t x, uint32_t y) { return (LeftShift2(y) << 1) | LeftShift2(x); }

static int Log2Int(uint64_t v) { return v ? 63 - std::countl_zero(v) : 0; }

ZSobolSampler::ZSobolSampler(int spp, Point2i res, int seed) : seed_(seed) {
    uint64_t sppPow2 = std::bit_ceil(uint64_t(std::max(spp, 1)));
    log2SPP_ = Log2Int(sppPow2);
    int res2 = int(std::bit_ceil(uint64_t(std::max(res.x, res.y))));
    int log4SPP = (log2SPP_ + 1) / 2;
    nBase4Digits_ = Log2Int(uint64_t(res2)) + log4SPP;
}

void ZSobolSampler::StartPixelSample(Point2i p, int sampleIndex, int dimension) {
    dimension_ = dimension;
    mortonIndex_ = (EncodeMorton2(uint32_t(p.x), uint32_t(p.y)) << log2SPP_) | uint64_t(sampleIndex);
    bool pow2Samples = log2SPP_ & 1;
    for (int i = nBase4Digits_ - 1; i >= (pow2Samples ? 1 : 0); --i) {
        int digitShift = 2 * i - (pow2Samples ? 1 : 0);
        digits_[i] = uint8_t((mortonIndex_ >> digitShift) & 3);
        higherDigits_[i] = mortonIndex_ >> (digitShift + 2);
    }
}

uint64_t ZSobolSampler::SampleIndex() const {
    static const uint8_t permutations[24][4] = {
        {0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 1, 3}, {0, 2, 3, 1}, {0, 3, 2, 1}, {0, 3, 1, 2},
        {1, 0, 2, 3}, {1, 0, 3, 2}, {1, 2, 0, 3}, {1, 2, 3, 0}, {1, 3, 2, 0}, {1, 3, 0, 2},
        {2, 1, 0, 3}, {2, 1, 3, 0}, {2, 0, 1, 3}, {2, 0, 3, 1}, {2, 3, 0, 1}, {2, 3, 1, 0},
        {3, 1, 2, 0}, {3, 1, 0, 2}, {3, 2, 1, 0}, {3, 2, 0, 1}, {3, 0, 2, 1}, {3, 0, 1, 2}};
    uint64_t sampleIndex = 0;
    bool pow2Samples = log2SPP_ & 1;
    int lastDigit = pow2Samples ? 1 : 0;
    for (int i = nBase4Digits_ - 1; i >= lastDigit; --i) {
        int digitShift = 2 * i - (pow2Samples ? 1 : 0);
        int p = int((MixBits(higherDigits_[i] ^ (0x55555555u * uint64_t(dimension_))) >> 24) % 24);
        int digit = permutations[p][digits_[i]];
        sampleIndex |= uint64_t(digit) << digitShift;
    }
    if (pow2Samples) {
        int digit = int(mortonIndex_ & 1);
        sampleIndex |= uint64_t(digit ^ (MixBits((mortonIndex_ >> 1) ^ (0x55555555u * uint64_t(dimension_))) & 1));
    }
    return sampleIndex;
}

// The first two Sobol' dimensions: van der Corput (bit reversal) and the Pascal-matrix
// sequence whose direction numbers satisfy v_i = v_{i-1} ^ (v_{i-1} >> 1).
float ZSobolSampler::Get1D() {
    uint64_t idx = SampleIndex();
    uint32_t seed = uint32_t(DimensionSeed(dimension_, seed_));
    ++dimension_;
    return std::min(OwenScrambledDim0(idx, seed) * 0x1p-32f, OneMinusEpsilon);
}

Point2f ZSobolSampler::Get2D() {
    uint64_t idx = SampleIndex();
    uint64_t h = DimensionSeed(dimension_, seed_);
    dimension_ += 2;
    float x = OwenScrambledDim0(idx, uint32_t(h)) * 0x1p-32f;
    float y = FastOwenScrambleInline(SobolDim1(idx), uint32_t(h >> 32)) * 0x1p-32f;
    return {std::min(x, OneMinusEpsilon), std::min(y, OneMinusEpsilon)};
}

std::string ZSobolSampler::ToString() const { return "zsobol spp=" + std::to_string(SamplesPerPixel()); }

// --- factory ---------------------------------------------------------------------------------
namespace {

// What every sampler's creation reads: the scene's parameters with the command line's overrides.
struct SamplerArgs {
    const ParameterDictionary &params;
    const FileLoc &loc;
    Point2i resolution;
    int sppOverride, seed;

    int Samples(int def) const {
        int spp = params.GetOneInt("pixelsamples", def);
        if (sppOverride > 0) spp = sppOverride;
        if (spp < 1) throw UserError(loc, "\"pixelsamples\" must be positive");
        return spp;
    }
    std::string Randomization(const std::string &def) const {
        std::string r = params.GetOneString("randomization", def);
        if (r != "none" && r != "permutedigits" && r != "fastowen" && r != "owen")
            throw UserError(params.Find("randomization")->loc,
                            "\"" + r + "\": randomization unknown (none, permutedigits, fastowen, owen)");
        return r;
    }
    // The next power of two, with a warning where that is not spp.
    int RoundedUp(int spp, const char *name, const char *why) const {
        int rounded = int(std::bit_ceil(uint32_t(spp)));
        if (rounded != spp)
            Warning(&loc, std::string(name) + " sampler: " + std::to_string(spp) + " samples rounded up to " +
                              std::to_string(rounded) + why);
        return rounded;
    }
};

std::unique_ptr<Sampler> CreateHalton(const SamplerArgs &a) {
    std::string r = a.Randomization("permutedigits");
    if (r == "fastowen")
        throw UserError(a.params.Find("randomization")->loc, "\"fastowen\" randomization is not supported by the Halton sampler");
    return std::make_unique<HaltonSampler>(a.Samples(16), a.resolution,
                                           r == "none"   ? HaltonRandomization::None
                                           : r == "owen" ? HaltonRandomization::Owen
                                                         : HaltonRandomization::PermuteDigits,
                                           a.seed);
}

SobolRandomization SobolRandomizationOf(const SamplerArgs &a) {
    std::string r = a.Randomization("fastowen");
    return r == "none"            ? SobolRandomization::None
           : r == "permutedigits" ? SobolRandomization::PermuteDigits
           : r == "owen"          ? SobolRandomization::Owen
                                  : SobolRandomization::FastOwen;
}

std::unique_ptr<Sampler> CreatePaddedSobol(const SamplerArgs &a) {
    SobolRandomization sr = SobolRandomizationOf(a);
    return std::make_unique<PaddedSobolSampler>(a.Samples(16), sr, a.seed);
}

std::unique_ptr<Sampler> CreateSobol(const SamplerArgs &a) {
    SobolRandomization sr = SobolRandomizationOf(a);
    const int spp = a.Samples(16);
    try {
        return std::make_unique<SobolSampler>(spp, a.resolution, sr, a.seed);
    } catch (const std::invalid_argument &e) {
        throw UserError(a.loc, e.what());
    }
}

std::unique_ptr<Sampler> CreatePmj02bn(const SamplerArgs &a) {
    int spp = a.Samples(16);
    if (spp > kPmj02bnSamplesPerSet)
        throw UserError(a.loc, "pmj02bn sampler: " + std::to_string(spp) + " samples per pixel; its point sets hold " +
                                   std::to_string(kPmj02bnSamplesPerSet) + " (use \"sobol\" or \"zsobol\" for more)");
    return std::make_unique<Pmj02bnSampler>(
        a.RoundedUp(spp, "pmj02bn", " (its pixel samples are a (0,2)-net only for powers of two)"), a.seed);
}

std::unique_ptr<Sampler> CreateIndependent(const SamplerArgs &a) {
    int spp = a.params.GetOneInt("pixelsamples", 4);
    if (a.sppOverride > 0) spp = a.sppOverride;
    return std::make_unique<IndependentSampler>(spp, a.seed);
}

std::unique_ptr<Sampler> CreateStratified(const SamplerArgs &a) {
    int xs = a.params.GetOneInt("xsamples", 4), ys = a.params.GetOneInt("ysamples", 4);
    bool jitter = a.params.GetOneBool("jitter", true);
    if (a.sppOverride > 0) {
        xs = int(std::sqrt(float(a.sppOverride)));
        while (a.sppOverride % xs) --xs;
        ys = a.sppOverride / xs;
    }
    if (xs < 1 || ys < 1) throw UserError(a.loc, "stratified sampler: xsamples and ysamples must be positive");
    return std::make_unique<StratifiedSampler>(xs, ys, jitter, a.seed);
}

std::unique_ptr<Sampler> CreateZSobol(const SamplerArgs &a) {
    a.params.Ignore("randomization", "zsobol always uses its hashed Owen scrambling (pbrt-v4's fastowen)");
    const int spp = a.Samples(16);
    a.RoundedUp(spp, "zsobol", "");  // ZSobolSampler rounds up itself
    return std::make_unique<ZSobolSampler>(spp, a.resolution, a.seed);
}

struct SamplerType {
    const char *name;
    std::unique_ptr<Sampler> (*create)(const SamplerArgs &a);
};
const SamplerType kSamplers[] = {
    {"independent", CreateIndependent}, {"stratified", CreateStratified}, {"zsobol", CreateZSobol},
    {"halton", CreateHalton},           {"sobol", CreateSobol},           {"paddedsobol", CreatePaddedSobol},
    {"pmj02bn", CreatePmj02bn},
};

}  // namespace

std::unique_ptr<Sampler> CreateSampler(const std::string &type, const ParameterDictionary &params, const FileLoc &loc,
                                       Point2i resolution, int sppOverride, int seedOverride) {
    int seed = params.GetOneInt("seed", 0);
    if (seedOverride >= 0) seed = seedOverride;
    const SamplerArgs args{params, loc, resolution, sppOverride, seed};
    static const Registry<SamplerType> samplers(kSamplers, "sampler type");
    std::unique_ptr<Sampler> s = samplers.Get(type, loc).create(args);
    if (s->SamplesPerPixel() < 1) throw UserError(loc, "sampler needs at least one sample per pixel");
    params.ReportUnused();
    return s;
}

}  // namespace bendrt
