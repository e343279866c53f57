// Piecewise-constant 1D and 2D distributions over [0,1) and [0,1)^2, for
// importance-sampling environment maps, pixel filters and light selection.
#pragma once
#include <span>
#include <vector>

#include "core/vecmath.h"

namespace bendrt {

class PiecewiseConstant1D {
  public:
    PiecewiseConstant1D() = default;
    // Negative values are treated as their absolute value; an all-zero function
    // becomes uniform so that sampling stays defined.
    explicit PiecewiseConstant1D(std::span<const float> f);

    size_t Size() const { return func_.size(); }
    float Integral() const { return funcInt_; }
    // Returns x in [0,1); *pdf is the density at x, *offset the cell index.
    float Sample(float u, float *pdf = nullptr, int *offset = nullptr) const;
    // Samples a cell with probability f_i / sum f; *pmf receives that probability.
    int SampleDiscrete(float u, float *pmf = nullptr, float *uRemapped = nullptr) const;
    float DiscretePMF(int i) const;
    float PDF(float x) const;

  private:
    std::vector<float> func_, cdf_;
    float funcInt_ = 0;
};

class PiecewiseConstant2D {
  public:
    PiecewiseConstant2D() = default;
    // f holds nv rows of nu values; row v covers [v/nv, (v+1)/nv) in the second coordinate.
    PiecewiseConstant2D(std::span<const float> f, int nu, int nv);
    Point2f Sample(Point2f u, float *pdf = nullptr) const;
    float PDF(Point2f p) const;
    float Integral() const { return marginal_.Integral(); }

  private:
    std::vector<PiecewiseConstant1D> conditional_;
    PiecewiseConstant1D marginal_;
};

}  // namespace bendrt
