// PiecewiseLinear2D: a density on [0,1]^2 that bilinearly interpolates a grid of nx x ny values,
// optionally conditioned on up to three parameters (one grid per parameter combination,
// linearly interpolated between them) -- the warp of Dupuy & Jakob's adaptive BRDF
// parameterisation (SIGGRAPH Asia 2018), which the RGL measured-BSDF files are built on.
//
// Sampling inverts the marginal CDF over rows (y) and then the conditional CDF over columns (x);
// inside a bilinear patch both CDFs are quadratics, solved in closed form, so Sample and Invert
// are exact inverses and Sample's density is exactly Evaluate's.
#pragma once
#include <array>
#include <span>
#include <vector>

#include "core/vecmath.h"

namespace bendrt {

class PiecewiseLinear2D {
  public:
    struct Result {
        Point2f p;
        float pdf;
    };
    // `data`: for each parameter combination (the last parameter varying fastest) ny rows of nx
    // values, row-major; paramValues[d] are the increasing positions of parameter d's grid.
    // normalize: scale each grid to integrate to 1 over [0,1]^2 (else Evaluate returns the
    // interpolated raw values); buildCdf: also build the CDFs Sample/Invert need (implies
    // normalize). Throws std::invalid_argument for inconsistent sizes.
    PiecewiseLinear2D() = default;
    PiecewiseLinear2D(std::span<const float> data, int nx, int ny, std::vector<std::vector<float>> paramValues = {},
                      bool normalize = true, bool buildCdf = true);

    // `param` holds one value per parameter (clamped to its grid).
    Result Sample(Point2f u, std::span<const float> param = {}) const;
    Result Invert(Point2f p, std::span<const float> param = {}) const;
    float Evaluate(Point2f p, std::span<const float> param = {}) const;

    int Nx() const { return nx_; }
    int Ny() const { return ny_; }
    size_t ParameterCount() const { return params_.size(); }

  private:
    // The grids to blend for a parameter value: up to 2^3 corners with their weights.
    struct Blend {
        std::array<uint32_t, 8> slice{};
        std::array<float, 8> weight{};
        int count = 1;
    };
    Blend BlendFor(std::span<const float> param) const;
    static float Lookup(const std::vector<float> &v, const Blend &b, size_t sliceSize, size_t index) {
        float s = 0;
        for (int k = 0; k < b.count; ++k) s += b.weight[k] * v[b.slice[k] * sliceSize + index];
        return s;
    }

    int nx_ = 0, ny_ = 0;
    std::vector<std::vector<float>> params_;
    std::vector<uint32_t> strides_;  // slice stride of each parameter
    // Density values (already scaled so that bilinear interpolation gives the density on the
    // unit square); CDFs in patch units (a patch has area 1), each grid's total = 1.
    std::vector<float> data_, marginalCdf_, conditionalCdf_;
};

}  // namespace bendrt
