#include "core/piecewise_linear_2d.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

namespace bendrt {

namespace {
// The largest i in [0, n-2] with pred(i) true (pred monotone: true then false); 0 if none.
template <typename Pred> int LastTrue(int n, Pred pred) {
    int lo = 0, hi = n - 2;
    while (lo < hi) {
        int mid = (lo + hi + 1) / 2;
        if (pred(mid)) lo = mid;
        else hi = mid - 1;
    }
    return lo;
}

// v clamped to [lo, hi], NaN to lo: the coordinates come from tables a file supplies, where extreme
// finite values can overflow to inf - inf, and a NaN cell index would be an undefined conversion.
float ClampOrLow(float v, float lo, float hi) { return v > lo ? (v < hi ? v : hi) : lo; }

// t in [0,1] with a t + (b - a) t^2 / 2 = u: the inverse CDF of the density (1-t) a + t b.
float SolveLinearDensityCdf(float a, float b, float u) {
    float t;
    if (std::abs(a - b) < 1e-4f * (a + b)) t = a + b > 0 ? 2 * u / (a + b) : u;
    else t = (a - SafeSqrt(a * a - 2 * u * (a - b))) / (a - b);
    return ClampOrLow(t, 0.f, 1.f);
}
}  // namespace

PiecewiseLinear2D::PiecewiseLinear2D(std::span<const float> data, int nx, int ny,
                                     std::vector<std::vector<float>> paramValues, bool normalize, bool buildCdf)
    : nx_(nx), ny_(ny), params_(std::move(paramValues)) {
    if (nx < 2 || ny < 2) throw std::invalid_argument("PiecewiseLinear2D needs at least 2 x 2 values");
    if (params_.size() > 3) throw std::invalid_argument("PiecewiseLinear2D takes at most 3 parameters");
    size_t slices = 1;
    strides_.assign(params_.size(), 0);
    for (int d = int(params_.size()) - 1; d >= 0; --d) {
        if (params_[d].empty()) throw std::invalid_argument("a parameter grid is empty");
        for (size_t i = 1; i < params_[d].size(); ++i)
            if (!(params_[d][i] > params_[d][i - 1])) throw std::invalid_argument("parameter values must increase");
        strides_[d] = uint32_t(slices);
        slices *= params_[d].size();
    }
    const size_t n = size_t(nx) * ny;
    if (data.size() != slices * n) throw std::invalid_argument("PiecewiseLinear2D: data size does not match its grids");
    data_.assign(data.begin(), data.end());
    const float patches = float(nx - 1) * float(ny - 1);
    if (!buildCdf) {
        if (!normalize) return;
        for (size_t s = 0; s < slices; ++s) {
            float *v = data_.data() + s * n;
            double sum = 0;
            for (int y = 0; y + 1 < ny; ++y)
                for (int x = 0; x + 1 < nx; ++x)
                    sum += 0.25 * (double(v[y * nx + x]) + v[y * nx + x + 1] + v[(y + 1) * nx + x] + v[(y + 1) * nx + x + 1]);
            float scale = sum > 0 ? float(patches / sum) : 0.f;
            for (size_t i = 0; i < n; ++i) v[i] *= scale;
        }
        return;
    }
    marginalCdf_.resize(slices * ny);
    conditionalCdf_.resize(slices * n);
    for (size_t s = 0; s < slices; ++s) {
        float *v = data_.data() + s * n, *cond = conditionalCdf_.data() + s * n, *marg = marginalCdf_.data() + s * ny;
        auto build = [&] {
            for (int y = 0; y < ny; ++y) {
                double sum = 0;
                cond[y * nx] = 0;
                for (int x = 0; x + 1 < nx; ++x) {
                    sum += 0.5 * (double(v[y * nx + x]) + v[y * nx + x + 1]);
                    cond[y * nx + x + 1] = float(sum);
                }
            }
            double sum = 0;
            marg[0] = 0;
            for (int y = 0; y + 1 < ny; ++y) {
                sum += 0.5 * (double(cond[y * nx + nx - 1]) + cond[(y + 1) * nx + nx - 1]);
                marg[y + 1] = float(sum);
            }
            return sum;
        };
        double total = build();
        if (!(total > 0) || !std::isfinite(total)) {
            // An all-zero grid (e.g. a measured slice entirely below the horizon) becomes uniform
            // so that sampling stays defined; its samples then carry zero value.
            std::fill(v, v + n, 1.f);
            total = build();
        }
        const float inv = float(1 / total);
        for (size_t i = 0; i < n; ++i) cond[i] *= inv;
        for (int y = 0; y < ny; ++y) marg[y] *= inv;
        for (size_t i = 0; i < n; ++i) v[i] *= inv * patches;
    }
}

PiecewiseLinear2D::Blend PiecewiseLinear2D::BlendFor(std::span<const float> param) const {
    assert(param.size() >= params_.size());
    Blend b;
    b.slice[0] = 0;
    b.weight[0] = 1;
    for (size_t d = 0; d < params_.size(); ++d) {
        const std::vector<float> &g = params_[d];
        if (g.size() == 1) continue;
        float x = param[d];
        int i = LastTrue(int(g.size()), [&](int k) { return g[k] <= x; });
        float w1 = ClampOrLow((x - g[i]) / (g[i + 1] - g[i]), 0.f, 1.f);
        for (int k = b.count - 1; k >= 0; --k) {
            uint32_t s = b.slice[k];
            float w = b.weight[k];
            b.slice[2 * k] = s + uint32_t(i) * strides_[d];
            b.weight[2 * k] = w * (1 - w1);
            b.slice[2 * k + 1] = s + uint32_t(i + 1) * strides_[d];
            b.weight[2 * k + 1] = w * w1;
        }
        b.count *= 2;
    }
    return b;
}

PiecewiseLinear2D::Result PiecewiseLinear2D::Sample(Point2f u, std::span<const float> param) const {
    assert(!marginalCdf_.empty());
    u.x = ClampOrLow(u.x, 1 - OneMinusEpsilon, OneMinusEpsilon);
    u.y = ClampOrLow(u.y, 1 - OneMinusEpsilon, OneMinusEpsilon);
    const Blend b = BlendFor(param);
    const size_t n = size_t(nx_) * ny_;
    const float k = 1 / (float(nx_ - 1) * float(ny_ - 1));  // density -> CDF (patch) units

    // The row: the marginal CDF is quadratic inside a row of patches.
    auto marginal = [&](int y) { return Lookup(marginalCdf_, b, ny_, y); };
    int row = LastTrue(ny_, [&](int y) { return marginal(y) < u.y; });
    u.y -= marginal(row);
    float r0 = Lookup(conditionalCdf_, b, n, size_t(row) * nx_ + nx_ - 1);
    float r1 = Lookup(conditionalCdf_, b, n, size_t(row + 1) * nx_ + nx_ - 1);
    float t = SolveLinearDensityCdf(r0, r1, u.y);

    // The column, conditioned on that position within the row.
    u.x *= (1 - t) * r0 + t * r1;
    auto conditional = [&](int x) {
        return (1 - t) * Lookup(conditionalCdf_, b, n, size_t(row) * nx_ + x) +
               t * Lookup(conditionalCdf_, b, n, size_t(row + 1) * nx_ + x);
    };
    int col = LastTrue(nx_, [&](int x) { return conditional(x) < u.x; });
    u.x -= conditional(col);
    size_t i = size_t(row) * nx_ + col;
    float c0 = (1 - t) * Lookup(data_, b, n, i) + t * Lookup(data_, b, n, i + nx_);
    float c1 = (1 - t) * Lookup(data_, b, n, i + 1) + t * Lookup(data_, b, n, i + nx_ + 1);
    float s = SolveLinearDensityCdf(c0 * k, c1 * k, u.x);
    return {Point2f((col + s) / float(nx_ - 1), (row + t) / float(ny_ - 1)), (1 - s) * c0 + s * c1};
}

PiecewiseLinear2D::Result PiecewiseLinear2D::Invert(Point2f p, std::span<const float> param) const {
    assert(!marginalCdf_.empty());
    const Blend b = BlendFor(param);
    const size_t n = size_t(nx_) * ny_;
    const float k = 1 / (float(nx_ - 1) * float(ny_ - 1));
    float x = ClampOrLow(p.x, 0.f, 1.f) * (nx_ - 1), y = ClampOrLow(p.y, 0.f, 1.f) * (ny_ - 1);
    int col = std::min(int(x), nx_ - 2), row = std::min(int(y), ny_ - 2);
    float sx = x - col, sy = y - row;
    size_t i = size_t(row) * nx_ + col;
    float c0 = (1 - sy) * Lookup(data_, b, n, i) + sy * Lookup(data_, b, n, i + nx_);
    float c1 = (1 - sy) * Lookup(data_, b, n, i + 1) + sy * Lookup(data_, b, n, i + nx_ + 1);
    float pdf = (1 - sx) * c0 + sx * c1;

    float ux = sx * (c0 + 0.5f * sx * (c1 - c0)) * k + (1 - sy) * Lookup(conditionalCdf_, b, n, i) +
               sy * Lookup(conditionalCdf_, b, n, i + nx_);
    float r0 = Lookup(conditionalCdf_, b, n, size_t(row) * nx_ + nx_ - 1);
    float r1 = Lookup(conditionalCdf_, b, n, size_t(row + 1) * nx_ + nx_ - 1);
    float rowMass = (1 - sy) * r0 + sy * r1;
    ux = rowMass > 0 ? ux / rowMass : 0.f;
    float uy = sy * (r0 + 0.5f * sy * (r1 - r0)) + Lookup(marginalCdf_, b, ny_, row);
    return {Point2f(ux, uy), pdf};
}

float PiecewiseLinear2D::Evaluate(Point2f p, std::span<const float> param) const {
    const Blend b = BlendFor(param);
    const size_t n = size_t(nx_) * ny_;
    float x = ClampOrLow(p.x, 0.f, 1.f) * (nx_ - 1), y = ClampOrLow(p.y, 0.f, 1.f) * (ny_ - 1);
    int col = std::min(int(x), nx_ - 2), row = std::min(int(y), ny_ - 2);
    float sx = x - col, sy = y - row;
    size_t i = size_t(row) * nx_ + col;
    float v0 = (1 - sx) * Lookup(data_, b, n, i) + sx * Lookup(data_, b, n, i + 1);
    float v1 = (1 - sx) * Lookup(data_, b, n, i + nx_) + sx * Lookup(data_, b, n, i + nx_ + 1);
    return (1 - sy) * v0 + sy * v1;
}

}  // namespace bendrt
