// A regular grid of samples over the unit cube, reconstructed trilinearly (pbrt-v4's
// SampledGrid): sample (x, y, z) sits at the centre of its cell, ((x + 0.5) / nx, ...), and
// samples outside the grid are zero, so a grid fades to half its value at the boundary, as
// pbrt-v4's does.
#pragma once
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "core/vecmath.h"

namespace bendrt {

template <typename T>
class SampledGrid {
  public:
    SampledGrid() = default;
    SampledGrid(std::vector<T> values, int nx, int ny, int nz) : values_(std::move(values)), nx_(nx), ny_(ny), nz_(nz) {}

    bool Empty() const { return values_.empty(); }
    // The value at p in [0, 1]^3, with `convert` applied to each sample before interpolation
    // (an RGB spectrum is interpolated at the path's wavelengths, as pbrt-v4 does).
    template <typename F>
    auto Lookup(const Point3f &p, F convert) const {
        const float sx = p.x * float(nx_) - .5f, sy = p.y * float(ny_) - .5f, sz = p.z * float(nz_) - .5f;
        const int ix = int(std::floor(sx)), iy = int(std::floor(sy)), iz = int(std::floor(sz));
        const float dx = sx - float(ix), dy = sy - float(iy), dz = sz - float(iz);
        auto at = [&](int x, int y, int z) { return At(x, y, z, convert); };
        auto lerp = [](float t, const auto &a, const auto &b) { return a * (1 - t) + b * t; };
        auto d00 = lerp(dx, at(ix, iy, iz), at(ix + 1, iy, iz));
        auto d10 = lerp(dx, at(ix, iy + 1, iz), at(ix + 1, iy + 1, iz));
        auto d01 = lerp(dx, at(ix, iy, iz + 1), at(ix + 1, iy, iz + 1));
        auto d11 = lerp(dx, at(ix, iy + 1, iz + 1), at(ix + 1, iy + 1, iz + 1));
        return lerp(dz, lerp(dy, d00, d10), lerp(dy, d01, d11));
    }
    float Lookup(const Point3f &p) const {
        return Lookup(p, [](float v) { return v; });
    }
    // The largest of value(sample) over the samples that can influence points in `bounds`
    // (a sub-box of the unit cube): the majorant grid's bound.
    template <typename F>
    float MaxValue(const Bounds3f &bounds, F value) const {
        const int x0 = std::max(int(std::floor(bounds.pMin.x * float(nx_) - .5f)), 0),
                  y0 = std::max(int(std::floor(bounds.pMin.y * float(ny_) - .5f)), 0),
                  z0 = std::max(int(std::floor(bounds.pMin.z * float(nz_) - .5f)), 0);
        const int x1 = std::min(int(std::floor(bounds.pMax.x * float(nx_) - .5f)) + 1, nx_ - 1),
                  y1 = std::min(int(std::floor(bounds.pMax.y * float(ny_) - .5f)) + 1, ny_ - 1),
                  z1 = std::min(int(std::floor(bounds.pMax.z * float(nz_) - .5f)) + 1, nz_ - 1);
        float m = value(values_[Index(x0, y0, z0)]);
        for (int z = z0; z <= z1; ++z)
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x) m = std::max(m, value(values_[Index(x, y, z)]));
        return m;
    }
    float MaxValue(const Bounds3f &bounds) const {
        return MaxValue(bounds, [](float v) { return v; });
    }

  private:
    size_t Index(int x, int y, int z) const { return (size_t(z) * ny_ + y) * nx_ + x; }
    template <typename F>
    auto At(int x, int y, int z, F convert) const {
        if (x < 0 || y < 0 || z < 0 || x >= nx_ || y >= ny_ || z >= nz_) return convert(T{});
        return convert(values_[Index(x, y, z)]);
    }
    std::vector<T> values_;
    int nx_ = 0, ny_ = 0, nz_ = 0;
};

}  // namespace bendrt
