#include "editops/masks/pushpin_filter.h"

#include <Eigen/Core>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

#include "editops/fourier_basis.h"

namespace bendrt {
class PushpinNormalOperator;
}

namespace Eigen::internal {
template <>
struct traits<bendrt::PushpinNormalOperator> : public traits<Eigen::SparseMatrix<double>> {};
}  // namespace Eigen::internal

namespace bendrt {

namespace {

int Reflect(int i, int n) {
    if (n == 1) return 0;
    while (i < 0 || i >= n) i = i < 0 ? -i - 1 : 2 * n - i - 1;
    return i;
}

int FastSize(int n) {  // the next 2^a 3^b 5^c >= n, FFTW's fast sizes
    for (int m = n;; ++m) {
        int r = m;
        for (int f : {2, 3, 5})
            while (r % f == 0) r /= f;
        if (r == 1) return m;
    }
}

}  // namespace

// A W (the nailhead outputs of W * T) and A^T r as FFT convolutions with the texture window
// Tw over [-2h, 2h]^2 about the puncture; M = A^T A + lambda L^T L, L the 5-point Laplacian on
// the n x n grid with W = 0 outside.
class PushpinNormalOperator : public Eigen::EigenBase<PushpinNormalOperator> {
  public:
    using Scalar = double;
    using RealScalar = double;
    using StorageIndex = int;
    enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic, IsRowMajor = false };

    PushpinNormalOperator(const std::vector<float> &plane, int w, int h, int px, int py, int half) : h_(half) {
        n_ = 2 * half + 1;
        const int tw = 4 * half + 1;
        size_ = FastSize(6 * half + 1);
        std::vector<float> t(size_t(size_) * size_, 0.f), tf(size_t(size_) * size_, 0.f);
        for (int v = 0; v < tw; ++v)
            for (int u = 0; u < tw; ++u) {
                float val = plane[size_t(Reflect(py + v - 2 * half, h)) * w + Reflect(px + u - 2 * half, w)];
                t[size_t(v) * size_ + u] = val;
                tf[size_t(tw - 1 - v) * size_ + (tw - 1 - u)] = val;  // Tw flipped: correlation
                diag_ += double(val) * val;
            }
        spec_ = HalfSpectrum(t, size_, size_);
        specFlipped_ = HalfSpectrum(tf, size_, size_);
        diag_ = diag_ / (double(tw) * tw) * n_ * n_;  // mean diagonal of A^T A
    }
    Eigen::Index rows() const { return Eigen::Index(n_) * n_; }
    Eigen::Index cols() const { return rows(); }
    double MeanDiagonal() const { return diag_; }
    void SetLambda(double l) { lambda_ = l; }

    // Convolution of an n x n array (placed at [0, n)) with Tw or its flip, read at [2h, 4h].
    Eigen::VectorXd Convolve(const Eigen::VectorXd &x, bool flipped) const {
        std::vector<float> a(size_t(size_) * size_, 0.f);
        for (int j = 0; j < n_; ++j)
            for (int i = 0; i < n_; ++i) a[size_t(j) * size_ + i] = float(x[j * n_ + i]);
        auto s = HalfSpectrum(a, size_, size_);
        const auto &k = flipped ? specFlipped_ : spec_;
        for (size_t i = 0; i < s.size(); ++i) s[i] *= k[i];
        auto c = RealFromHalfSpectrum(s, size_, size_);
        Eigen::VectorXd r(rows());
        for (int j = 0; j < n_; ++j)
            for (int i = 0; i < n_; ++i) r[j * n_ + i] = c[size_t(j + 2 * h_) * size_ + (i + 2 * h_)];
        return r;
    }
    Eigen::VectorXd A(const Eigen::VectorXd &x) const { return Convolve(x, false); }
    Eigen::VectorXd At(const Eigen::VectorXd &x) const { return Convolve(x, true); }
    Eigen::VectorXd Laplacian(const Eigen::VectorXd &x) const {
        Eigen::VectorXd r(rows());
        auto at = [&](int i, int j) { return i < 0 || j < 0 || i >= n_ || j >= n_ ? 0.0 : x[j * n_ + i]; };
        for (int j = 0; j < n_; ++j)
            for (int i = 0; i < n_; ++i)
                r[j * n_ + i] = at(i - 1, j) + at(i + 1, j) + at(i, j - 1) + at(i, j + 1) - 4 * at(i, j);
        return r;
    }
    Eigen::VectorXd Apply(const Eigen::VectorXd &x) const { return At(A(x)) + lambda_ * Laplacian(Laplacian(x)); }

    template <typename Rhs>
    Eigen::Product<PushpinNormalOperator, Rhs, Eigen::AliasFreeProduct> operator*(const Eigen::MatrixBase<Rhs> &x) const {
        return Eigen::Product<PushpinNormalOperator, Rhs, Eigen::AliasFreeProduct>(*this, x.derived());
    }

  private:
    int h_, n_, size_;
    double diag_ = 0, lambda_ = 0;
    std::vector<std::complex<float>> spec_, specFlipped_;
};

}  // namespace bendrt

namespace Eigen::internal {
template <typename Rhs>
struct generic_product_impl<bendrt::PushpinNormalOperator, Rhs, SparseShape, DenseShape, GemvProduct>
    : generic_product_impl_base<bendrt::PushpinNormalOperator, Rhs,
                                generic_product_impl<bendrt::PushpinNormalOperator, Rhs>> {
    using Scalar = typename Product<bendrt::PushpinNormalOperator, Rhs>::Scalar;
    template <typename Dest>
    static void scaleAndAddTo(Dest &dst, const bendrt::PushpinNormalOperator &lhs, const Rhs &rhs, const Scalar &alpha) {
        dst.noalias() += alpha * lhs.Apply(rhs);
    }
};
}  // namespace Eigen::internal

namespace bendrt {

Pushpin SolvePushpinAt(const std::vector<float> &plane, int w, int h, int px, int py, int half,
                       const PushpinOptions &o) {
    if (plane.size() != size_t(w) * h) throw std::invalid_argument("pushpin: plane size");
    PushpinNormalOperator op(plane, w, h, px, py, half);
    const int n = 2 * half + 1;
    // lambda makes the two terms' diagonals comparable: the Laplacian's L^T L has 20 on its diagonal.
    op.SetLambda(o.smoothness * op.MeanDiagonal() / 20);
    Eigen::VectorXd g(Eigen::Index(n) * n);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            g[j * n + i] = std::exp(-((i - half) * (i - half) + (j - half) * (j - half)) / (2 * o.sigma * o.sigma));
    Eigen::ConjugateGradient<PushpinNormalOperator, Eigen::Lower | Eigen::Upper, Eigen::IdentityPreconditioner> cg;
    cg.setMaxIterations(o.iterations);
    cg.setTolerance(1e-6);
    cg.compute(op);
    Eigen::VectorXd x = cg.solve(op.At(g));
    Pushpin pin{px, py, half, std::vector<float>(size_t(n) * n), int(cg.iterations()), 0};
    for (int i = 0; i < n * n; ++i) pin.weights[size_t(i)] = float(x[i]);
    pin.relativeResidual = (op.A(x) - g).norm() / g.norm();
    return pin;
}

Pushpin SolvePushpin(const std::vector<float> &plane, int w, int h, const StrokeLabels &s, int periodEdge,
                     const PushpinOptions &o) {
    double sx = 0, sy = 0;
    size_t count = 0;
    for (const auto *cls : {&s.foreground, &s.background})
        for (int t : *cls) {
            sx += t % w;
            sy += t / w;
            ++count;
        }
    int px = int(std::lround(sx / count)), py = int(std::lround(sy / count));
    int half = 0;
    for (const auto *cls : {&s.foreground, &s.background})
        for (int t : *cls) half = std::max({half, std::abs(t % w - px), std::abs(t / w - py)});
    half = std::clamp(std::min(half, periodEdge / 2), 4, std::max(4, (o.maxEdge - 1) / 2));
    return SolvePushpinAt(plane, w, h, px, py, half, o);
}

float ResponseAtPuncture(const std::vector<float> &response, int w, int h, int px, int py) {
    float r0 = 0;
    for (int y = std::max(0, py - 3); y <= std::min(h - 1, py + 3); ++y)
        for (int x = std::max(0, px - 3); x <= std::min(w - 1, px + 3); ++x) r0 = std::max(r0, response[size_t(y) * w + x]);
    return r0;
}

std::vector<float> PushpinResponse(const Pushpin &pin, const std::vector<float> &plane, int w, int h) {
    // Pad by half on every side (reflected), convolve circularly at a fast size, crop.
    const int hf = pin.half, n = 2 * hf + 1;
    const int rows = FastSize(h + 2 * n), cols = FastSize(w + 2 * n);
    std::vector<float> t(size_t(rows) * cols, 0.f), k(size_t(rows) * cols, 0.f);
    for (int y = 0; y < h + 2 * hf; ++y)
        for (int x = 0; x < w + 2 * hf; ++x)
            t[size_t(y) * cols + x] = plane[size_t(Reflect(y - hf, h)) * w + Reflect(x - hf, w)];
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) k[size_t(j) * cols + i] = pin.weights[size_t(j) * n + i];
    auto a = HalfSpectrum(t, rows, cols), b = HalfSpectrum(k, rows, cols);
    for (size_t i = 0; i < a.size(); ++i) a[i] *= b[i];
    auto c = RealFromHalfSpectrum(a, rows, cols);
    // Padded index of texel q is q + hf; the kernel index of offset d is d + hf; so
    // sum_d W(d) T(q - d) sits at (q + hf) + hf.
    std::vector<float> r(size_t(w) * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) r[size_t(y) * w + x] = c[size_t(y + 2 * hf) * cols + (x + 2 * hf)];
    return r;
}

}  // namespace bendrt
