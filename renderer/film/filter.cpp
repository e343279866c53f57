#include "renderer/film/filter.h"

#include <sstream>

#include "core/sampling.h"

namespace bendrt {

static std::string RadiusString(const char *name, Vector2f r) {
    std::ostringstream s;
    s << name << " radius=(" << r.x << "," << r.y << ")";
    return s.str();
}

std::string BoxFilter::ToString() const { return RadiusString("box", r_); }

FilterSample TriangleFilter::Sample(const Point2f &u) const {
    return {Point2f(SampleTent(u.x, r_.x), SampleTent(u.y, r_.y)), 1.f};
}
std::string TriangleFilter::ToString() const { return RadiusString("triangle", r_); }

void TabulatedFilter::Tabulate() {
    Vector2f r = Radius();
    nx_ = std::max(8, int(32 * r.x));
    ny_ = std::max(8, int(32 * r.y));
    f_.resize(size_t(nx_) * ny_);
    double sum = 0;
    for (int y = 0; y < ny_; ++y)
        for (int x = 0; x < nx_; ++x) {
            Point2f p(Lerp((x + 0.5f) / nx_, -r.x, r.x), Lerp((y + 0.5f) / ny_, -r.y, r.y));
            f_[size_t(y) * nx_ + x] = Evaluate(p);
            sum += std::abs(f_[size_t(y) * nx_ + x]);
        }
    integral_ = float(sum / (double(nx_) * ny_) * 4 * r.x * r.y);
    distrib_ = PiecewiseConstant2D(f_, nx_, ny_);
}

FilterSample TabulatedFilter::Sample(const Point2f &u) const {
    Vector2f r = Radius();
    Point2f s = distrib_.Sample(u);  // the density is not needed: the weight is the integral
    int x = std::clamp(int(s.x * nx_), 0, nx_ - 1), y = std::clamp(int(s.y * ny_), 0, ny_ - 1);
    float f = f_[size_t(y) * nx_ + x];
    // pdf is over [0,1)^2; the sign carries negative lobes, the magnitude is the integral.
    return {Point2f(Lerp(s.x, -r.x, r.x), Lerp(s.y, -r.y, r.y)), f < 0 ? -integral_ : integral_};
}

static float Gaussian(float x, float sigma) {
    return 1 / std::sqrt(2 * Pi * sigma * sigma) * std::exp(-Sqr(x) / (2 * sigma * sigma));
}

GaussianFilter::GaussianFilter(Vector2f r, float sigma)
    : r_(r), sigma_(sigma), expX_(Gaussian(r.x, sigma)), expY_(Gaussian(r.y, sigma)) {
    Tabulate();
}
float GaussianFilter::Evaluate(const Point2f &p) const {
    return std::max(0.f, Gaussian(p.x, sigma_) - expX_) * std::max(0.f, Gaussian(p.y, sigma_) - expY_);
}
std::string GaussianFilter::ToString() const { return RadiusString("gaussian", r_) + " sigma=" + std::to_string(sigma_); }

MitchellFilter::MitchellFilter(Vector2f r, float b, float c) : r_(r), b_(b), c_(c) { Tabulate(); }
float MitchellFilter::Mitchell1D(float x) const {
    x = std::abs(x);
    float B = b_, C = c_;
    if (x <= 1) return ((12 - 9 * B - 6 * C) * x * x * x + (-18 + 12 * B + 6 * C) * x * x + (6 - 2 * B)) / 6;
    if (x <= 2)
        return ((-B - 6 * C) * x * x * x + (6 * B + 30 * C) * x * x + (-12 * B - 48 * C) * x + (8 * B + 24 * C)) / 6;
    return 0;
}
float MitchellFilter::Evaluate(const Point2f &p) const {
    return Mitchell1D(2 * p.x / r_.x) * Mitchell1D(2 * p.y / r_.y);
}
std::string MitchellFilter::ToString() const { return RadiusString("mitchell", r_); }

static float Sinc(float x) { return std::abs(x) < 1e-5f ? 1.f : std::sin(Pi * x) / (Pi * x); }
static float WindowedSinc(float x, float radius, float tau) {
    return std::abs(x) > radius ? 0.f : Sinc(x) * Sinc(x / tau);
}
float LanczosSincFilter::Evaluate(const Point2f &p) const {
    return WindowedSinc(p.x, r_.x, tau_) * WindowedSinc(p.y, r_.y, tau_);
}
std::string LanczosSincFilter::ToString() const { return RadiusString("sinc", r_) + " tau=" + std::to_string(tau_); }

std::unique_ptr<Filter> CreateFilter(const std::string &type, const ParameterDictionary &params, const FileLoc &loc) {
    auto radius = [&](float def) {
        float x = params.GetOneFloat("xradius", def), y = params.GetOneFloat("yradius", def);
        if (!(x > 0 && y > 0)) throw UserError(loc, "filter radii must be positive");
        return Vector2f(x, y);
    };
    std::unique_ptr<Filter> f;
    if (type == "box") f = std::make_unique<BoxFilter>(radius(0.5f));
    else if (type == "triangle") f = std::make_unique<TriangleFilter>(radius(2.f));
    else if (type == "gaussian") {
        Vector2f r = radius(1.5f);
        f = std::make_unique<GaussianFilter>(r, params.GetOneFloat("sigma", 0.5f));
    } else if (type == "mitchell") {
        Vector2f r = radius(2.f);
        f = std::make_unique<MitchellFilter>(r, params.GetOneFloat("B", 1.f / 3), params.GetOneFloat("C", 1.f / 3));
    } else if (type == "sinc") {
        Vector2f r = radius(4.f);
        f = std::make_unique<LanczosSincFilter>(r, params.GetOneFloat("tau", 3));
    } else {
        throw UnknownType(loc, "filter type", type, ".");
    }
    params.ReportUnused();
    return f;
}

}  // namespace bendrt
