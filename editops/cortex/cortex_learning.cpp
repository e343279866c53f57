#include "editops/cortex/cortex_learning.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

#include "editops/fourier_basis.h"

namespace bendrt {

namespace {

using Spectrum = std::vector<std::complex<double>>;

Spectrum Widened(const std::vector<std::complex<float>> &s) { return {s.begin(), s.end()}; }

// Bins of the r2c half spectrum stand for themselves and their mirror image, except the
// columns that are their own mirror.
double BinWeight(int kx, int cols) { return (kx == 0 || (cols % 2 == 0 && kx == cols / 2)) ? 1.0 : 2.0; }

struct PairSystem {
    Eigen::MatrixXd normal;  // lower triangle
    Eigen::VectorXd rhs, identityRhs;  // for E T and for T itself (the operator's own G_I)
    double targetEnergy = 0, editEnergy = 0;  // Σ w |Ŷ|², Σ w |Ŷ − T̂|²
};

PairSystem BuildNormalEquations(const Spectrum &spectra, const std::vector<int> &active, const Spectrum &t,
                                const Spectrum &y, int rows, int cols) {
    const int n = int(active.size()), wc = cols / 2 + 1;
    const size_t bins = size_t(rows) * wc, block = bins;
    PairSystem sys;
    sys.normal = Eigen::MatrixXd::Zero(n, n);
    sys.rhs = Eigen::VectorXd::Zero(n);
    sys.identityRhs = Eigen::VectorXd::Zero(n);
    constexpr int kChunk = 1024;
    Eigen::MatrixXd x(n, 2 * kChunk);
    Eigen::VectorXd yc(2 * kChunk), tc(2 * kChunk);
    for (size_t k0 = 0; k0 < bins; k0 += kChunk) {
        const int len = int(std::min<size_t>(kChunk, bins - k0));
        for (int j = 0; j < len; ++j) {
            size_t k = k0 + j;
            double sw = std::sqrt(BinWeight(int(k % wc), cols));
            std::complex<double> tw = t[k] * sw, yw = y[k] * sw;
            yc[j] = yw.real(), yc[len + j] = yw.imag();
            tc[j] = tw.real(), tc[len + j] = tw.imag();
            sys.targetEnergy += std::norm(yw);
            sys.editEnergy += std::norm(yw - tw);
            for (int a = 0; a < n; ++a) {
                std::complex<double> r = std::conj(spectra[block * active[a] + k]) * tw;
                x(a, j) = r.real(), x(a, len + j) = r.imag();
            }
        }
        // Real parts in columns [0, len), imaginary parts in [len, 2 len).
        auto xs = x.leftCols(2 * len);
        sys.normal.selfadjointView<Eigen::Lower>().rankUpdate(xs);
        sys.rhs.noalias() += xs * yc.head(2 * len);
        sys.identityRhs.noalias() += xs * tc.head(2 * len);
    }
    return sys;
}

Eigen::VectorXd Solve(const Eigen::MatrixXd &lower, const Eigen::VectorXd &rhs, double ridge) {
    Eigen::MatrixXd m = lower.selfadjointView<Eigen::Lower>();
    double lambda = ridge * m.diagonal().mean();
    m.diagonal().array() += lambda;
    return m.ldlt().solve(rhs);
}

void CheckFinite(const std::vector<float> &v, const std::string &what) {
    for (float x : v)
        if (!std::isfinite(x)) throw std::invalid_argument(what + " holds a value that is not finite");
}

}  // namespace

std::vector<std::complex<double>> CortexTransfer(const GaborBank &bank, std::span<const double> coefficients, int rows,
                                                 int cols, double tpd) {
    if (int(coefficients.size()) != bank.Size())
        throw std::invalid_argument("operator has " + std::to_string(coefficients.size()) + " coefficients, the bank " +
                                    std::to_string(bank.Size()) + " filters");
    // Filters in chunks: spectra in parallel, summed in filter order (the same result on every run).
    const size_t block = size_t(rows) * (cols / 2 + 1);
    constexpr int kChunk = 16;
    std::vector<Spectrum> one(kChunk, Spectrum(block));
    Spectrum total(block, 0.0);
    for (int i0 = 0; i0 < bank.Size(); i0 += kChunk) {
        const int len = std::min(kChunk, bank.Size() - i0);
        tbb::parallel_for(0, len, [&](int j) {
            if (coefficients[i0 + j] != 0 && bank.Resolvable(i0 + j, tpd)) bank.Spectrum(i0 + j, rows, cols, tpd, one[j].data());
        });
        for (int j = 0; j < len; ++j) {
            const double a = coefficients[i0 + j];
            if (a == 0 || !bank.Resolvable(i0 + j, tpd)) continue;
            for (size_t k = 0; k < block; ++k) total[k] += a * std::conj(one[j][k]);
        }
    }
    return total;
}

std::vector<float> ApplyCortexTransfer(std::span<const float> plane, int rows, int cols,
                                       const std::vector<std::complex<double>> &transfer) {
    std::vector<float> out(plane.begin(), plane.end());
    std::vector<std::complex<float>> delta(transfer.size());
    const double norm = 1.0 / (double(rows) * cols);
    for (size_t k = 0; k < delta.size(); ++k) delta[k] = std::complex<float>((transfer[k] - 1.0) * norm);
    ApplyTransferDelta(out, rows, cols, delta);
    return out;
}

std::vector<float> CortexKernelImage(const std::vector<std::complex<double>> &transfer, int rows, int cols) {
    std::vector<float> delta(size_t(rows) * cols, 0.f);
    delta[size_t(rows / 2) * cols + cols / 2] = 1.f;
    return ApplyCortexTransfer(delta, rows, cols, transfer);
}

namespace {

void CheckTrainingSet(const CortexTrainingSet &set) {
    if (set.pairs.empty()) throw std::invalid_argument("the training set is empty");
    const size_t texels = size_t(set.rows) * set.cols;
    if (set.rows < 8 || set.cols < 8) throw std::invalid_argument("training textures must be at least 8 x 8 texels");
    for (const auto &p : set.pairs) {
        if (p.source.size() != texels || p.target.size() != texels)
            throw std::invalid_argument("training pair \"" + p.label + "\" is not " + std::to_string(set.cols) + " x " +
                                        std::to_string(set.rows) + " like the first (all pairs must have one size)");
        CheckFinite(p.source, "training texture \"" + p.label + "\"");
        CheckFinite(p.target, "edited training texture \"" + p.label + "\"");
    }
}

// What one fit works on: the bank's resolvable filters, the pairs' half spectra and normal equations.
struct FitInputs {
    const GaborBank &bank;
    const CortexTrainingSet &set;
    const std::vector<int> &active;
    const std::vector<Spectrum> &tHat;
    const std::vector<PairSystem> &systems;
};

// One fit (Eq. 5.8–5.11, or the pooled Eq. 5.9) for the targets `y` with right-hand sides `rhs`:
// the coefficients of every filter of the bank (0 for those not resolvable).
std::vector<double> FitCoefficients(const FitInputs &in, const std::vector<Spectrum> &y, Eigen::VectorXd PairSystem::*rhs,
                                    const CortexLearnOptions &opt, std::vector<double> *singular) {
    const GaborBank &bank = in.bank;
    const CortexTrainingSet &set = in.set;
    const std::vector<int> &active = in.active;
    const std::vector<Spectrum> &tHat = in.tHat;
    const std::vector<PairSystem> &systems = in.systems;
    const int rows = set.rows, cols = set.cols, n = int(active.size()), m = int(set.pairs.size());
    Eigen::VectorXd a;
    if (opt.fit == CortexFit::Pooled) {
        Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(n, n);
        Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
        for (const PairSystem &sys : systems) normal += sys.normal, b += sys.*rhs;
        a = Solve(normal, b, opt.ridge);
    } else {
        Eigen::MatrixXd coeffs(m, n);
        tbb::parallel_for(0, m, [&](int i) { coeffs.row(i) = Solve(systems[i].normal, systems[i].*rhs, opt.ridge).transpose(); });
        Eigen::BDCSVD<Eigen::MatrixXd> svd(coeffs, Eigen::ComputeThinV);
        Eigen::VectorXd v = svd.matrixV().col(0);
        if (singular)
            for (int k = 0; k < std::min<int>(8, int(svd.singularValues().size())); ++k) singular->push_back(svd.singularValues()[k]);
        // Sign and scale: least squares of s·G_v T_i against the targets over all pairs.
        std::vector<double> full(bank.Size(), 0.0);
        for (int k = 0; k < n; ++k) full[active[k]] = v[k];
        Spectrum kv = CortexTransfer(bank, full, rows, cols, set.texelsPerDegree);
        double num = 0, den = 0;
        for (int i = 0; i < m; ++i)
            for (size_t k = 0; k < kv.size(); ++k) {
                double w = BinWeight(int(k % (cols / 2 + 1)), cols);
                std::complex<double> g = kv[k] * tHat[i][k];
                num += w * (y[i][k] * std::conj(g)).real();
                den += w * std::norm(g);
            }
        a = v * (den > 0 ? num / den : 0.0);
    }
    std::vector<double> c(bank.Size(), 0.0);
    for (int k = 0; k < n; ++k) c[active[k]] = a[k];
    return c;
}

}  // namespace

CortexLearned LearnCortexOperator(const GaborBank &bank, const CortexTrainingSet &set, const CortexLearnOptions &opt) {
    CheckTrainingSet(set);
    const int rows = set.rows, cols = set.cols;
    std::vector<int> active;
    for (int i = 0; i < bank.Size(); ++i)
        if (bank.Resolvable(i, set.texelsPerDegree)) active.push_back(i);
    const int m = int(set.pairs.size());
    auto spectra = bank.Spectra(rows, cols, set.texelsPerDegree);

    std::vector<Spectrum> tHat(m), yHat(m);
    std::vector<PairSystem> systems(m);
    std::atomic<int> done{0};
    tbb::parallel_for(0, m, [&](int i) {
        tHat[i] = Widened(HalfSpectrum(set.pairs[i].source, rows, cols));
        yHat[i] = Widened(HalfSpectrum(set.pairs[i].target, rows, cols));
        systems[i] = BuildNormalEquations(*spectra, active, tHat[i], yHat[i], rows, cols);
        if (opt.progress) opt.progress(++done, m);
    });
    // Sums in pair order, so that a training set gives the same operator on every run.
    double targetEnergy = 0, editEnergy = 0;
    for (const PairSystem &sys : systems) targetEnergy += sys.targetEnergy, editEnergy += sys.editEnergy;

    const FitInputs in{bank, set, active, tHat, systems};
    CortexLearned out;
    out.coefficients = FitCoefficients(in, yHat, &PairSystem::rhs, opt, &out.singularValues);
    out.identityCoefficients = FitCoefficients(in, tHat, &PairSystem::identityRhs, opt, nullptr);

    Spectrum g = CortexTransfer(bank, out.coefficients, rows, cols, set.texelsPerDegree);
    double err = 0;
    for (int i = 0; i < m; ++i) {
        double e = 0, y = 0;
        for (size_t k = 0; k < g.size(); ++k) {
            double w = BinWeight(int(k % (cols / 2 + 1)), cols);
            e += w * std::norm(yHat[i][k] - g[k] * tHat[i][k]);
            y += w * std::norm(yHat[i][k]);
        }
        err += e;
        out.pairResidual.push_back(y > 0 ? std::sqrt(e / y) : 0);
    }
    out.residual = targetEnergy > 0 ? std::sqrt(err / targetEnergy) : 0;
    out.editResidual = editEnergy > 1e-12 * targetEnergy ? std::sqrt(err / editEnergy) : 0;
    return out;
}

}  // namespace bendrt
