#include "renderer/samplers/sobol_sampler.h"

#include <algorithm>
#include <bit>
#include <stdexcept>

namespace bendrt {

namespace {
int ImageScale(Point2i resolution) {
    return int(std::bit_ceil(uint32_t(std::max({resolution.x, resolution.y, 1}))));
}
}  // namespace

SobolSampler::SobolSampler(int spp, Point2i resolution, SobolRandomization r, int seed)
    : spp_(spp), scale_(ImageScale(resolution)), randomization_(r), seed_(seed),
      pixelIndex_(std::countr_zero(uint32_t(scale_))) {
    // Every index the image needs must fit the generator matrices' 52 columns.
    int indexBits = 2 * pixelIndex_.Log2Scale() + int(std::bit_width(uint32_t(std::max(spp - 1, 0))));
    if (indexBits > kSobolMatrixSize)
        throw std::invalid_argument("sobol sampler: " + std::to_string(spp) + " samples per pixel at " +
                                    std::to_string(scale_) + " pixels a side need more than 2^52 sample indices");
}

void SobolSampler::StartPixelSample(Point2i p, int sampleIndex, int dimension) {
    pixel_ = p;
    dimension_ = std::max(2, dimension);
    sobolIndex_ = pixelIndex_(uint64_t(sampleIndex), p);
}

float SobolSampler::Dimension(int d) const {
    uint32_t hash = uint32_t(MixBits((uint64_t(uint32_t(d)) << 32) ^ uint64_t(uint32_t(seed_))));
    return SobolSample(sobolIndex_, d, randomization_, hash);
}

float SobolSampler::Get1D() {
    if (dimension_ >= kSobolDimensions) dimension_ = 2;
    return Dimension(dimension_++);
}

Point2f SobolSampler::Get2D() {
    if (dimension_ + 1 >= kSobolDimensions) dimension_ = 2;
    Point2f u(Dimension(dimension_), Dimension(dimension_ + 1));
    dimension_ += 2;
    return u;
}

Point2f SobolSampler::GetPixel2D() {
    // Unrandomised, so the point stays in its pixel; the offset within it is what the film uses.
    float u[2];
    for (int d = 0; d < 2; ++d) {
        double v = SobolSampleBits(sobolIndex_, d) * 0x1p-32 * scale_ - (d == 0 ? pixel_.x : pixel_.y);
        u[d] = float(std::clamp(v, 0.0, double(OneMinusEpsilon)));
    }
    return {u[0], u[1]};
}

std::string SobolSampler::ToString() const {
    return "sobol spp=" + std::to_string(spp_) + " scale=" + std::to_string(scale_);
}

}  // namespace bendrt
