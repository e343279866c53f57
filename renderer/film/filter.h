// Pixel reconstruction filters, applied by filter importance sampling as in pbrt-v4: each
// camera sample's film offset is drawn from the filter and carries weight f/pdf (constant
// for positive filters), so a pixel only ever sees its own samples (no splatting).
#pragma once
#include <memory>
#include <string>

#include "core/distribution.h"
#include "core/paramdict.h"

namespace bendrt {

struct FilterSample {
    Point2f p;  // offset from the pixel centre
    float weight;
};

class Filter {
  public:
    virtual ~Filter() = default;
    virtual FilterSample Sample(const Point2f &u) const = 0;
    virtual float Evaluate(const Point2f &p) const = 0;
    virtual Vector2f Radius() const = 0;
    virtual std::string ToString() const = 0;
};

class BoxFilter final : public Filter {
  public:
    explicit BoxFilter(Vector2f r) : r_(r) {}
    FilterSample Sample(const Point2f &u) const override {
        return {Point2f(Lerp(u.x, -r_.x, r_.x), Lerp(u.y, -r_.y, r_.y)), 1.f};
    }
    float Evaluate(const Point2f &p) const override { return std::abs(p.x) <= r_.x && std::abs(p.y) <= r_.y; }
    Vector2f Radius() const override { return r_; }
    std::string ToString() const override;

  private:
    Vector2f r_;
};

class TriangleFilter final : public Filter {
  public:
    explicit TriangleFilter(Vector2f r) : r_(r) {}
    FilterSample Sample(const Point2f &u) const override;
    float Evaluate(const Point2f &p) const override {
        return std::max(0.f, r_.x - std::abs(p.x)) * std::max(0.f, r_.y - std::abs(p.y));
    }
    Vector2f Radius() const override { return r_; }
    std::string ToString() const override;

  private:
    Vector2f r_;
};

// Any filter sampled from a tabulation of |f| (gaussian, mitchell); the weight keeps f's sign.
class TabulatedFilter : public Filter {
  public:
    FilterSample Sample(const Point2f &u) const override;

  protected:
    void Tabulate();
    PiecewiseConstant2D distrib_;
    std::vector<float> f_;
    int nx_ = 0, ny_ = 0;
    float integral_ = 0;
};

class GaussianFilter final : public TabulatedFilter {
  public:
    GaussianFilter(Vector2f r, float sigma);
    float Evaluate(const Point2f &p) const override;
    Vector2f Radius() const override { return r_; }
    std::string ToString() const override;

  private:
    Vector2f r_;
    float sigma_, expX_, expY_;
};

class MitchellFilter final : public TabulatedFilter {
  public:
    MitchellFilter(Vector2f r, float b, float c);
    float Evaluate(const Point2f &p) const override;
    Vector2f Radius() const override { return r_; }
    std::string ToString() const override;

  private:
    float Mitchell1D(float x) const;
    Vector2f r_;
    float b_, c_;
};

// pbrt-v4's "sinc": a Lanczos-windowed sinc, sinc(x) sinc(x / tau) per axis.
class LanczosSincFilter final : public TabulatedFilter {
  public:
    LanczosSincFilter(Vector2f r, float tau) : r_(r), tau_(tau) { Tabulate(); }
    float Evaluate(const Point2f &p) const override;
    Vector2f Radius() const override { return r_; }
    std::string ToString() const override;

  private:
    Vector2f r_;
    float tau_;
};

std::unique_ptr<Filter> CreateFilter(const std::string &type, const ParameterDictionary &params, const FileLoc &loc);

}  // namespace bendrt
