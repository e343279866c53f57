#include "core/catmull_rom.h"

#include <algorithm>
#include <cmath>

namespace bendrt {

namespace {

// The last index i in [0, size - 2] with pred(i) true (0 when none): pbrt's FindInterval.
template <typename P>
int FindInterval(int size, const P &pred) {
    int first = 0, len = size;
    while (len > 0) {
        const int half = len >> 1, middle = first + half;
        if (pred(middle)) {
            first = middle + 1;
            len -= half + 1;
        } else {
            len = half;
        }
    }
    return std::clamp(first - 1, 0, size - 2);
}

// One-sided or central finite-difference slopes at the ends of segment i, scaled to its width.
void SegmentSlopes(std::span<const float> nodes, int i, float f0, float f1, float fPrev, float fNext, float *d0,
                   float *d1) {
    const float x0 = nodes[size_t(i)], x1 = nodes[size_t(i) + 1], width = x1 - x0;
    *d0 = i > 0 ? width * (f1 - fPrev) / (x1 - nodes[size_t(i) - 1]) : f1 - f0;
    *d1 = size_t(i) + 2 < nodes.size() ? width * (fNext - f0) / (nodes[size_t(i) + 2] - x0) : f1 - f0;
}

}  // namespace

bool CatmullRomWeights(std::span<const float> nodes, float x, int *offset, float weights[4]) {
    if (!(x >= nodes.front() && x <= nodes.back())) return false;
    const int idx = FindInterval(int(nodes.size()), [&](int i) { return nodes[size_t(i)] <= x; });
    *offset = idx - 1;
    const float x0 = nodes[size_t(idx)], x1 = nodes[size_t(idx) + 1];
    const float t = (x - x0) / (x1 - x0), t2 = t * t, t3 = t2 * t;
    weights[1] = 2 * t3 - 3 * t2 + 1;
    weights[2] = -2 * t3 + 3 * t2;
    if (idx > 0) {
        const float w0 = (t3 - 2 * t2 + t) * (x1 - x0) / (x1 - nodes[size_t(idx) - 1]);
        weights[0] = -w0;
        weights[2] += w0;
    } else {
        const float w0 = t3 - 2 * t2 + t;
        weights[0] = 0;
        weights[1] -= w0;
        weights[2] += w0;
    }
    if (size_t(idx) + 2 < nodes.size()) {
        const float w3 = (t3 - t2) * (x1 - x0) / (nodes[size_t(idx) + 2] - x0);
        weights[1] -= w3;
        weights[3] = w3;
    } else {
        const float w3 = t3 - t2;
        weights[1] -= w3;
        weights[2] += w3;
        weights[3] = 0;
    }
    return true;
}

float IntegrateCatmullRom(std::span<const float> nodes, std::span<const float> f, std::span<float> cdf) {
    float sum = 0;
    cdf[0] = 0;
    const int n = int(nodes.size());
    for (int i = 0; i < n - 1; ++i) {
        const float f0 = f[size_t(i)], f1 = f[size_t(i) + 1];
        float d0, d1;
        SegmentSlopes(nodes, i, f0, f1, i > 0 ? f[size_t(i) - 1] : 0, i + 2 < n ? f[size_t(i) + 2] : 0, &d0, &d1);
        sum += ((d0 - d1) * (1.f / 12.f) + (f0 + f1) * .5f) * (nodes[size_t(i) + 1] - nodes[size_t(i)]);
        cdf[size_t(i) + 1] = sum;
    }
    return sum;
}

float InvertCatmullRom(std::span<const float> nodes, std::span<const float> f, float u) {
    if (!(u > f.front())) return nodes.front();
    if (!(u < f.back())) return nodes.back();
    const int n = int(f.size());
    const int i = FindInterval(n, [&](int k) { return f[size_t(k)] <= u; });
    const float x0 = nodes[size_t(i)], x1 = nodes[size_t(i) + 1], f0 = f[size_t(i)], f1 = f[size_t(i) + 1];
    float d0, d1;
    SegmentSlopes(nodes, i, f0, f1, i > 0 ? f[size_t(i) - 1] : 0, i + 2 < n ? f[size_t(i) + 2] : 0, &d0, &d1);
    // Newton's method on the cubic Hermite segment, safeguarded by bisection.
    float a = 0, b = 1, t = .5f;
    for (int iteration = 0; iteration < 100; ++iteration) {
        if (!(t > a && t < b)) t = 0.5f * (a + b);
        const float t2 = t * t, t3 = t2 * t;
        const float Fhat = (2 * t3 - 3 * t2 + 1) * f0 + (-2 * t3 + 3 * t2) * f1 + (t3 - 2 * t2 + t) * d0 + (t3 - t2) * d1;
        const float fhat = (6 * t2 - 6 * t) * f0 + (-6 * t2 + 6 * t) * f1 + (3 * t2 - 4 * t + 1) * d0 + (3 * t2 - 2 * t) * d1;
        if (std::abs(Fhat - u) < 1e-6f || b - a < 1e-6f) break;
        if (Fhat - u < 0) a = t;
        else b = t;
        t -= (Fhat - u) / fhat;
    }
    return x0 + t * (x1 - x0);
}

float SampleCatmullRom2D(std::span<const float> nodes1, std::span<const float> nodes2, std::span<const float> values,
                         std::span<const float> cdf, float alpha, float u, float *fval, float *pdf) {
    int offset;
    float weights[4];
    if (!CatmullRomWeights(nodes1, alpha, &offset, weights)) return 0;
    const size_t n2 = nodes2.size();
    auto interpolate = [&](std::span<const float> array, int idx) {
        float value = 0;
        for (int i = 0; i < 4; ++i)
            if (weights[i] != 0) value += array[size_t(offset + i) * n2 + size_t(idx)] * weights[i];
        return value;
    };
    const float maximum = interpolate(cdf, int(n2) - 1);
    if (!(maximum > 0)) return 0;
    u *= maximum;
    const int idx = FindInterval(int(n2), [&](int i) { return interpolate(cdf, i) <= u; });
    const float f0 = interpolate(values, idx), f1 = interpolate(values, idx + 1);
    const float x0 = nodes2[size_t(idx)], x1 = nodes2[size_t(idx) + 1], width = x1 - x0;
    float d0, d1;
    SegmentSlopes(nodes2, idx, f0, f1, idx > 0 ? interpolate(values, idx - 1) : 0,
                  size_t(idx) + 2 < n2 ? interpolate(values, idx + 2) : 0, &d0, &d1);
    u = (u - interpolate(cdf, idx)) / width;
    // Start from the linear interpolant's inverse, then Newton-bisection on the antiderivative.
    float t = f0 != f1 ? (f0 - std::sqrt(std::max(0.f, f0 * f0 + 2 * u * (f1 - f0)))) / (f0 - f1) : u / f0;
    float a = 0, b = 1, Fhat = 0, fhat = 0;
    for (int iteration = 0; iteration < 100; ++iteration) {
        if (!(t >= a && t <= b)) t = 0.5f * (a + b);
        Fhat = t * (f0 + t * (.5f * d0 + t * ((1.f / 3.f) * (-2 * d0 - d1) + f1 - f0 + t * (.25f * (d0 + d1) + .5f * (f0 - f1)))));
        fhat = f0 + t * (d0 + t * (-2 * d0 - d1 + 3 * (f1 - f0) + t * (d0 + d1 + 2 * (f0 - f1))));
        if (std::abs(Fhat - u) < 1e-6f || b - a < 1e-6f) break;
        if (Fhat - u < 0) a = t;
        else b = t;
        t -= (Fhat - u) / fhat;
    }
    if (fval) *fval = fhat;
    if (pdf) *pdf = fhat / maximum;
    return x0 + width * t;
}

}  // namespace bendrt
