#include "core/distribution.h"

#include <algorithm>
#include <cmath>

namespace bendrt {

PiecewiseConstant1D::PiecewiseConstant1D(std::span<const float> f)
    : func_(f.begin(), f.end()), cdf_(f.size() + 1) {
    for (float &v : func_) v = std::abs(v);
    size_t n = func_.size();
    cdf_[0] = 0;
    for (size_t i = 1; i <= n; ++i) cdf_[i] = cdf_[i - 1] + func_[i - 1] / n;
    funcInt_ = cdf_[n];
    if (funcInt_ == 0 || !std::isfinite(funcInt_)) {
        for (size_t i = 1; i <= n; ++i) cdf_[i] = float(i) / float(n);
    } else {
        for (size_t i = 1; i <= n; ++i) cdf_[i] /= funcInt_;
    }
}

static int FindInterval(const std::vector<float> &cdf, float u) {
    // Largest index i with cdf[i] <= u, clamped to a valid cell.
    auto it = std::upper_bound(cdf.begin(), cdf.end(), u);
    int i = int(it - cdf.begin()) - 1;
    return std::clamp(i, 0, int(cdf.size()) - 2);
}

float PiecewiseConstant1D::Sample(float u, float *pdf, int *offset) const {
    int o = FindInterval(cdf_, u);
    if (offset) *offset = o;
    float du = u - cdf_[o];
    float width = cdf_[o + 1] - cdf_[o];
    if (width > 0) du /= width;
    if (pdf) *pdf = funcInt_ > 0 ? func_[o] / funcInt_ : 1.f;
    return std::min((o + du) / Size(), OneMinusEpsilon);
}

int PiecewiseConstant1D::SampleDiscrete(float u, float *pmf, float *uRemapped) const {
    int o = FindInterval(cdf_, u);
    if (pmf) *pmf = DiscretePMF(o);
    if (uRemapped) {
        float w = cdf_[o + 1] - cdf_[o];
        *uRemapped = w > 0 ? std::min((u - cdf_[o]) / w, OneMinusEpsilon) : 0.f;
    }
    return o;
}

float PiecewiseConstant1D::DiscretePMF(int i) const { return cdf_[i + 1] - cdf_[i]; }

float PiecewiseConstant1D::PDF(float x) const {
    int o = std::clamp(int(x * Size()), 0, int(Size()) - 1);
    return funcInt_ > 0 ? func_[o] / funcInt_ : 1.f;
}

PiecewiseConstant2D::PiecewiseConstant2D(std::span<const float> f, int nu, int nv) {
    conditional_.reserve(nv);
    for (int v = 0; v < nv; ++v) conditional_.emplace_back(f.subspan(size_t(v) * nu, nu));
    std::vector<float> marg(nv);
    for (int v = 0; v < nv; ++v) marg[v] = conditional_[v].Integral();
    marginal_ = PiecewiseConstant1D(marg);
}

Point2f PiecewiseConstant2D::Sample(Point2f u, float *pdf) const {
    float pdfs[2];
    int v;
    float d1 = marginal_.Sample(u.y, pdf ? &pdfs[1] : nullptr, &v);
    float d0 = conditional_[v].Sample(u.x, pdf ? &pdfs[0] : nullptr);
    if (pdf) *pdf = pdfs[0] * pdfs[1];
    return {d0, d1};
}

float PiecewiseConstant2D::PDF(Point2f p) const {
    int nu = int(conditional_[0].Size()), nv = int(marginal_.Size());
    int iu = std::clamp(int(p.x * nu), 0, nu - 1);
    int iv = std::clamp(int(p.y * nv), 0, nv - 1);
    return marginal_.PDF(p.y) * conditional_[iv].PDF((iu + 0.5f) / nu);
}

}  // namespace bendrt
