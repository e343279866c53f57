#include "renderer/samplers/blue_noise_construction.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/rng.h"

namespace bendrt {

namespace {

// The energy of every pixel: the sum over the set pixels of a toroidal Gaussian, kept up to date
// as pixels are set and cleared (a kernel truncated at 4 sigma, where it is below 4e-4).
class EnergyField {
  public:
    EnergyField(int size, float sigma) : n_(size), energy_(size_t(size) * size, 0.f) {
        r_ = std::min(int(std::ceil(4 * sigma)), (size - 1) / 2);
        for (int dy = -r_; dy <= r_; ++dy)
            for (int dx = -r_; dx <= r_; ++dx) kernel_.push_back(std::exp(-(dx * dx + dy * dy) / (2 * sigma * sigma)));
    }
    void Add(int p, float sign) {
        const int px = p % n_, py = p / n_, w = 2 * r_ + 1;
        for (int dy = -r_; dy <= r_; ++dy) {
            const int y = (py + dy + n_) % n_;
            for (int dx = -r_; dx <= r_; ++dx)
                energy_[size_t(y) * n_ + size_t((px + dx + n_) % n_)] += sign * kernel_[size_t((dy + r_) * w + dx + r_)];
        }
    }
    // The set pixel with the highest energy (the tightest cluster) or the clear one with the
    // lowest (the largest void).
    // (Callers ask only when there is one.)
    int Extreme(const std::vector<uint8_t> &set, bool ofSet) const {
        size_t best = 0;
        bool found = false;
        for (size_t p = 0; p < energy_.size(); ++p) {
            if (bool(set[p]) != ofSet) continue;
            if (!found || (ofSet ? energy_[p] > energy_[best] : energy_[p] < energy_[best])) best = p;
            found = true;
        }
        return int(best);
    }

  private:
    int n_, r_;
    std::vector<float> energy_, kernel_;
};

}  // namespace

std::vector<uint32_t> VoidAndClusterRanks(int size, uint64_t seed, float sigma) {
    if (size < 4 || size > 1024) throw std::invalid_argument("blue noise: texture size " + std::to_string(size) + " outside [4, 1024]");
    const int N = size * size;
    RNG rng(seed);
    // An initial pattern of ~10 % set pixels, relaxed until moving the tightest cluster into the
    // largest void puts it back where it was.
    std::vector<uint8_t> initial(size_t(N), 0);
    const int ones = std::max(1, N / 10);
    for (int placed = 0; placed < ones;) {
        int p = int(rng.Uniform32() % uint32_t(N));
        if (!initial[size_t(p)]) initial[size_t(p)] = 1, ++placed;
    }
    EnergyField field(size, sigma);
    for (int p = 0; p < N; ++p)
        if (initial[size_t(p)]) field.Add(p, 1);
    for (int iteration = 0; iteration < 4 * N; ++iteration) {
        int cluster = field.Extreme(initial, true);
        initial[size_t(cluster)] = 0;
        field.Add(cluster, -1);
        int voidPixel = field.Extreme(initial, false);
        initial[size_t(voidPixel)] = 1;
        field.Add(voidPixel, 1);
        if (voidPixel == cluster) break;
    }
    std::vector<uint32_t> rank(size_t(N), 0);
    // Phase 1: the initial pattern's pixels, tightest cluster first removed, take the ranks below `ones`.
    {
        std::vector<uint8_t> set = initial;
        EnergyField f(size, sigma);
        for (int p = 0; p < N; ++p)
            if (set[size_t(p)]) f.Add(p, 1);
        for (int r = ones - 1; r >= 0; --r) {
            int cluster = f.Extreme(set, true);
            set[size_t(cluster)] = 0;
            f.Add(cluster, -1);
            rank[size_t(cluster)] = uint32_t(r);
        }
    }
    // Phases 2 and 3: from the initial pattern, the largest void is filled next, until every
    // pixel is set (past half, the voids are the isolated clear pixels: the same rule).
    std::vector<uint8_t> set = initial;
    EnergyField f(size, sigma);
    for (int p = 0; p < N; ++p)
        if (set[size_t(p)]) f.Add(p, 1);
    for (int r = ones; r < N; ++r) {
        int voidPixel = f.Extreme(set, false);
        set[size_t(voidPixel)] = 1;
        f.Add(voidPixel, 1);
        rank[size_t(voidPixel)] = uint32_t(r);
    }
    return rank;
}

}  // namespace bendrt
