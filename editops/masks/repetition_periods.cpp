#include "editops/masks/repetition_periods.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include "editops/fourier_basis.h"

namespace bendrt {

namespace {
constexpr float kRelativeStrength = 0.7f;
}  // namespace

std::optional<RepetitionPeriods> EstimateRepetitionPeriods(const std::vector<float> &plane, int w, int h, float threshold) {
    const int rows = 2 * h, cols = 2 * w;
    double mean = 0;
    for (float v : plane) mean += v;
    mean /= plane.size();
    std::vector<float> a(size_t(rows) * cols, 0.f), ones(size_t(rows) * cols, 0.f);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            a[size_t(y) * cols + x] = float(plane[size_t(y) * w + x] - mean);
            ones[size_t(y) * cols + x] = 1;
        }
    auto power = [&](const std::vector<float> &v) {
        auto s = HalfSpectrum(v, rows, cols);
        for (auto &c : s) c = std::norm(c);
        return RealFromHalfSpectrum(s, rows, cols);
    };
    std::vector<float> ac = power(a), overlap = power(ones);
    // Lags (dx, dy) in [-w/2, w/2] x [-h/2, h/2]: at least half the map overlaps.
    auto at = [&](int dx, int dy) {
        size_t i = size_t((dy + rows) % rows) * cols + size_t((dx + cols) % cols);
        return overlap[i] > 0.5f ? ac[i] / overlap[i] : 0.f;
    };
    const float zero = at(0, 0);
    if (!(zero > 0)) return std::nullopt;
    struct Lag {
        int dx, dy;
        float v, len;
    };
    std::vector<Lag> peaks;
    for (int dy = 0; dy <= h / 2; ++dy)
        for (int dx = -w / 2; dx <= w / 2; ++dx) {
            if (dy == 0 && dx <= 0) continue;  // one of each +-lag pair
            float len = std::hypot(float(dx), float(dy)), v = at(dx, dy) / zero;
            if (len < 4 || v < threshold) continue;
            bool max = true;
            for (int ey = -3; ey <= 3 && max; ++ey)
                for (int ex = -3; ex <= 3 && max; ++ex)
                    if ((ex || ey) && at(dx + ex, dy + ey) / zero > v) max = false;
            if (max) peaks.push_back({dx, dy, v, len});
        }
    if (peaks.empty()) return std::nullopt;
    // Only peaks near the strongest are periods: a running bond shifted by one course matches
    // its courses (autocorrelation ~0.55) but not its joints, the true period scores ~0.85.
    float strongest = 0;
    for (const Lag &l : peaks) strongest = std::max(strongest, l.v);
    peaks.erase(std::remove_if(peaks.begin(), peaks.end(), [&](const Lag &l) { return l.v < kRelativeStrength * strongest; }),
                peaks.end());
    auto shortest = [&](auto accept) -> const Lag * {
        const Lag *best = nullptr;
        for (const Lag &l : peaks)
            if (accept(l) && (!best || l.len < best->len)) best = &l;
        return best;
    };
    const Lag *a1 = shortest([](const Lag &) { return true; });
    const Lag *a2 = shortest([&](const Lag &l) {
        return std::abs(float(a1->dx) * l.dy - float(a1->dy) * l.dx) > 0.5f * a1->len * l.len;
    });
    if (!a2) return std::nullopt;
    return RepetitionPeriods{{float(a1->dx), float(a1->dy)}, {float(a2->dx), float(a2->dy)}, a1->v, a2->v};
}

}  // namespace bendrt
