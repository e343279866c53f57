#include "editops/masks/appprop.h"

#include <Eigen/Dense>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <random>
#include <stdexcept>

namespace bendrt {

AppPropResult AppPropMask(const TexelDescriptors &desc, const StrokeLabels &s, const AppPropOptions &o) {
    const int n = desc.Width() * desc.Height();
    const int m = std::min(o.landmarks, n);
    std::mt19937_64 rng(o.seed);
    std::vector<int> all(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) all[size_t(i)] = i;
    for (int i = 0; i < m; ++i) std::swap(all[size_t(i)], all[std::uniform_int_distribution<size_t>(size_t(i), size_t(n) - 1)(rng)]);
    std::vector<int> land(all.begin(), all.begin() + m);
    std::sort(land.begin(), land.end());
    Eigen::MatrixXf F = desc.Rows(land);
    AppPropResult r;
    Eigen::MatrixXf Dl = SquaredDistances(F, F);
    std::vector<float> off;
    for (int j = 0; j < m; ++j)
        for (int i = j + 1; i < m; ++i) off.push_back(Dl(i, j));
    std::nth_element(off.begin(), off.begin() + off.size() / 2, off.end());
    r.sigmaA = std::max(1e-6f, off[off.size() / 2]);
    const float inv = float(1 / r.sigmaA);

    // W^-1/2 on the numerically significant eigenvalues of the landmark block.
    Eigen::MatrixXd W = (-(Dl.array() * inv)).exp().matrix().cast<double>();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(W);
    const double top = eig.eigenvalues().maxCoeff();
    std::vector<int> keep;
    for (int k = 0; k < m; ++k)
        if (eig.eigenvalues()[k] > 1e-6 * top) keep.push_back(k);
    r.rank = int(keep.size());
    Eigen::MatrixXf Q(m, r.rank);
    for (int c = 0; c < r.rank; ++c)
        Q.col(c) = (eig.eigenvectors().col(keep[size_t(c)]) / std::sqrt(eig.eigenvalues()[keep[size_t(c)]])).cast<float>();

    // P = C Q, C the kernel between every texel and the landmarks, in chunks.
    Eigen::MatrixXf P(n, r.rank);
    const int chunk = 4096;
    tbb::parallel_for(0, (n + chunk - 1) / chunk, [&](int c) {
        int b = c * chunk, e = std::min(n, b + chunk);
        Eigen::MatrixXf K = (-(SquaredDistances(desc.RowRange(b, e), F).array() * inv)).exp().matrix();
        P.middleRows(b, e - b) = K * Q;
    });
    Eigen::VectorXd w = Eigen::VectorXd::Zero(n), wg = Eigen::VectorXd::Zero(n), one = Eigen::VectorXd::Ones(n);
    for (int t : s.foreground) w[t] = 1, wg[t] = 1;
    for (int t : s.background) w[t] = 1;
    Eigen::MatrixXd Pd = P.cast<double>();
    auto Z = [&](const Eigen::VectorXd &v) -> Eigen::VectorXd { return Pd * (Pd.transpose() * v); };
    // An & Pellacini balance the terms by lambda = sum_j w_j / n (all-pairs smoothness has n^2
    // weights, the data term n |strokes|); o.lambda scales that.
    const double c = 2 * o.lambda * w.sum() / n;
    Eigen::VectorXd a = Z(w), b = Z(wg), d = Z(one);
    Eigen::VectorXd Dg = (a + c * d).cwiseMax(1e-12);
    // (diag(Dg) - c P P^T)^-1 b = Dg^-1 b + Dg^-1 P (I / c - P^T Dg^-1 P)^-1 P^T Dg^-1 b.
    Eigen::VectorXd y = b.cwiseQuotient(Dg);
    Eigen::MatrixXd DinvP = Pd.array().colwise() / Dg.array();
    Eigen::MatrixXd mid = Eigen::MatrixXd::Identity(r.rank, r.rank) / c - Pd.transpose() * DinvP;
    Eigen::VectorXd e = y + DinvP * mid.completeOrthogonalDecomposition().solve(Pd.transpose() * y);
    // The thesis thresholded by hand; here e is rescaled so that its mean over the foreground
    // strokes is 1 and over the background strokes 0 (the 0.5 threshold halfway between).
    double ef = 0, eb = 0;
    for (int t : s.foreground) ef += e[t];
    for (int t : s.background) eb += e[t];
    ef /= s.foreground.size(), eb /= s.background.size();
    r.strokeMeans[0] = ef, r.strokeMeans[1] = eb;
    const double span = std::abs(ef - eb) > 1e-12 ? ef - eb : 1.0;
    r.alpha.resize(size_t(n));
    for (int i = 0; i < n; ++i) r.alpha[size_t(i)] = float(std::clamp((e[i] - eb) / span, 0.0, 1.0));
    return r;
}

}  // namespace bendrt
