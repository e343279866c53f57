#include "renderer/samplers/padded_sobol_sampler.h"

#include "renderer/samplers/sobol_2d.h"

namespace bendrt {

float PaddedSobolSampler::Dimension(int d, uint32_t index, uint32_t hash) const {
    uint32_t v = d == 0 ? ReverseBits32(index) : SobolDim1(index);
    v = RandomizeSobol(v, randomization_, hash);
    return std::min(v * 0x1p-32f, OneMinusEpsilon);
}

float PaddedSobolSampler::Get1D() {
    uint64_t hash = Hash(pixel_.x, pixel_.y, dimension_, seed_);
    uint32_t index = uint32_t(PermutationElement(uint32_t(sampleIndex_), uint32_t(spp_), uint32_t(hash)));
    ++dimension_;
    return Dimension(0, index, uint32_t(hash >> 32));
}

Point2f PaddedSobolSampler::Get2D() {
    uint64_t hash = Hash(pixel_.x, pixel_.y, dimension_, seed_);
    uint32_t index = uint32_t(PermutationElement(uint32_t(sampleIndex_), uint32_t(spp_), uint32_t(hash)));
    dimension_ += 2;
    return {Dimension(0, index, uint32_t(hash)), Dimension(1, index, uint32_t(hash >> 32))};
}

}  // namespace bendrt
