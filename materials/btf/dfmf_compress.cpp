#include "materials/btf/dfmf_compress.h"

#include <Eigen/Dense>

#include <random>
#include <stdexcept>

namespace bendrt {

namespace {

// U (rows x k), S, V (cols x k) as stored: U row-major, SxV = V S row-major.
BtfFactors PackFactors(const Eigen::MatrixXf &U, const Eigen::VectorXf &S, const Eigen::MatrixXf &V, int scalarSize) {
    BtfFactors f;
    f.scalarSize = scalarSize;
    f.k = uint32_t(S.size());
    f.rows = uint32_t(U.rows());
    f.cols = uint32_t(V.rows());
    const uint32_t k = f.k;
    f.S.assign(S.data(), S.data() + k);
    f.U.resize(size_t(f.rows) * k);
    f.SxV.resize(size_t(f.cols) * k);
    for (uint32_t i = 0; i < f.rows; ++i)
        for (uint32_t j = 0; j < k; ++j) f.U[size_t(i) * k + j] = U(i, j);
    for (uint32_t i = 0; i < f.cols; ++i)
        for (uint32_t j = 0; j < k; ++j) f.SxV[size_t(i) * k + j] = V(i, j) * S(j);
    return f;
}

}  // namespace

FactorisationResult FactoriseTruncatedSvd(const std::vector<float> &data, uint32_t rows, uint32_t cols, uint32_t k,
                                          int scalarSize, uint64_t seed) {
    if (k == 0 || k > std::min(rows, cols)) throw std::invalid_argument("SVD rank must lie in [1, min(rows, cols)]");
    if (data.size() != size_t(rows) * cols) throw std::invalid_argument("SVD input has the wrong size");
    Eigen::Map<const Eigen::MatrixXf> A(data.data(), rows, cols);
    Eigen::MatrixXf U, V;
    Eigen::VectorXf S;
    const uint32_t l = std::min<uint32_t>(k + 10, std::min(rows, cols));
    if (l == std::min(rows, cols) || std::min(rows, cols) <= 512) {
        Eigen::BDCSVD<Eigen::MatrixXf> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
        U = svd.matrixU().leftCols(k);
        S = svd.singularValues().head(k);
        V = svd.matrixV().leftCols(k);
    } else {
        std::mt19937_64 rng(seed);
        std::normal_distribution<float> gauss;
        Eigen::MatrixXf omega(cols, l);
        for (Eigen::Index i = 0; i < omega.size(); ++i) omega.data()[i] = gauss(rng);
        Eigen::MatrixXf Y = A * omega;
        for (int q = 0; q < 2; ++q) {  // power iterations sharpen the spectrum's decay
            Eigen::HouseholderQR<Eigen::MatrixXf> qr(Y);
            Eigen::MatrixXf Q = qr.householderQ() * Eigen::MatrixXf::Identity(rows, l);
            Eigen::MatrixXf Z = A.transpose() * Q;
            Eigen::HouseholderQR<Eigen::MatrixXf> qz(Z);
            Eigen::MatrixXf Qz = qz.householderQ() * Eigen::MatrixXf::Identity(cols, l);
            Y = A * Qz;
        }
        Eigen::HouseholderQR<Eigen::MatrixXf> qr(Y);
        Eigen::MatrixXf Q = qr.householderQ() * Eigen::MatrixXf::Identity(rows, l);
        Eigen::MatrixXf B = Q.transpose() * A;  // l x cols
        Eigen::BDCSVD<Eigen::MatrixXf> svd(B, Eigen::ComputeThinU | Eigen::ComputeThinV);
        U = Q * svd.matrixU().leftCols(k);
        S = svd.singularValues().head(k);
        V = svd.matrixV().leftCols(k);
    }
    FactorisationResult r;
    r.factors = PackFactors(U, S, V, scalarSize);
    // The residual measured directly, a block of columns at a time (||A||^2 - sum sigma^2 would
    // cancel catastrophically in single precision).
    const Eigen::MatrixXf SV = V * S.asDiagonal();  // cols x k
    double res2 = 0, a2 = 0;
    for (uint32_t c0 = 0; c0 < cols; c0 += 256) {
        uint32_t nc = std::min<uint32_t>(256, cols - c0);
        Eigen::MatrixXf R = A.middleCols(c0, nc) - U * SV.middleRows(c0, nc).transpose();
        res2 += R.cast<double>().squaredNorm();
        a2 += A.middleCols(c0, nc).cast<double>().squaredNorm();
    }
    r.relativeError = a2 > 0 ? std::sqrt(res2 / a2) : 0.0;
    return r;
}

namespace {

Eigen::MatrixXf Orthonormal(const Eigen::MatrixXf &Y) {
    Eigen::HouseholderQR<Eigen::MatrixXf> qr(Y);
    return qr.householderQ() * Eigen::MatrixXf::Identity(Y.rows(), Y.cols());
}

}  // namespace

std::vector<FactorisationResult> FactoriseStreamingSvd(const MatrixRows &source, uint32_t rows, uint32_t cols,
                                                       const std::vector<uint32_t> &ks, int scalarSize, uint64_t seed) {
    const size_t m = ks.size();
    std::vector<uint32_t> l(m);
    for (size_t c = 0; c < m; ++c) {
        if (ks[c] == 0 || ks[c] > std::min(rows, cols)) throw std::invalid_argument("SVD rank must lie in [1, min(rows, cols)]");
        l[c] = std::min<uint32_t>(ks[c] + 10, std::min(rows, cols));
    }
    std::vector<std::vector<float>> row(m, std::vector<float>(cols));
    auto pass = [&](const std::function<void(uint32_t, size_t, const Eigen::Map<const Eigen::RowVectorXf> &)> &use) {
        for (uint32_t i = 0; i < rows; ++i) {
            source(i, row);
            for (size_t c = 0; c < m; ++c) {
                if (row[c].size() != cols) throw std::invalid_argument("a matrix row has the wrong length");
                use(i, c, Eigen::Map<const Eigen::RowVectorXf>(row[c].data(), cols));
            }
        }
    };
    std::vector<Eigen::MatrixXf> omega(m), Y(m), Q(m);
    std::vector<double> normA(m, 0.0);
    std::mt19937_64 rng(seed);
    std::normal_distribution<float> gauss;
    for (size_t c = 0; c < m; ++c) {
        omega[c].resize(cols, l[c]);
        for (Eigen::Index i = 0; i < omega[c].size(); ++i) omega[c].data()[i] = gauss(rng);
        Y[c].setZero(rows, l[c]);
    }
    pass([&](uint32_t i, size_t c, const auto &a) {  // Y = A Ω, ||A||²
        Y[c].row(i).noalias() = a * omega[c];
        normA[c] += a.template cast<double>().squaredNorm();
    });
    std::vector<Eigen::MatrixXf> Z(m);
    for (size_t c = 0; c < m; ++c) {
        omega[c].resize(0, 0);
        Q[c] = Orthonormal(Y[c]);
        Z[c].setZero(cols, l[c]);
    }
    pass([&](uint32_t i, size_t c, const auto &a) { Z[c].noalias() += a.transpose() * Q[c].row(i); });  // Z = Aᵀ Q
    for (size_t c = 0; c < m; ++c) Z[c] = Orthonormal(Z[c]);
    pass([&](uint32_t i, size_t c, const auto &a) { Y[c].row(i).noalias() = a * Z[c]; });  // Y = A Z
    std::vector<Eigen::MatrixXf> B(m);
    for (size_t c = 0; c < m; ++c) {
        Z[c].resize(0, 0);
        Q[c] = Orthonormal(Y[c]);
        B[c].setZero(l[c], cols);
    }
    pass([&](uint32_t i, size_t c, const auto &a) { B[c].noalias() += Q[c].row(i).transpose() * a; });  // B = Qᵀ A
    std::vector<FactorisationResult> out(m);
    for (size_t c = 0; c < m; ++c) {
        const uint32_t k = ks[c];
        Eigen::BDCSVD<Eigen::MatrixXf> svd(B[c], Eigen::ComputeThinU | Eigen::ComputeThinV);
        Eigen::MatrixXf U = Q[c] * svd.matrixU().leftCols(k);
        Eigen::VectorXf S = svd.singularValues().head(k);
        Eigen::MatrixXf V = svd.matrixV().leftCols(k);
        double normB = B[c].cast<double>().squaredNorm(), tail = 0;
        for (Eigen::Index j = k; j < svd.singularValues().size(); ++j) tail += double(svd.singularValues()[j]) * svd.singularValues()[j];
        BtfFactors &f = out[c].factors;
        f.scalarSize = scalarSize;
        f.k = k;
        f.rows = rows;
        f.cols = cols;
        f.S.assign(S.data(), S.data() + k);
        f.U.resize(size_t(rows) * k);
        f.SxV.resize(size_t(cols) * k);
        for (uint32_t i = 0; i < rows; ++i)
            for (uint32_t j = 0; j < k; ++j) f.U[size_t(i) * k + j] = U(i, j);
        for (uint32_t i = 0; i < cols; ++i)
            for (uint32_t j = 0; j < k; ++j) f.SxV[size_t(i) * k + j] = V(i, j) * S(j);
        out[c].relativeError = normA[c] > 0 ? std::sqrt(std::max(0.0, normA[c] - normB + tail) / normA[c]) : 0;
    }
    return out;
}

}  // namespace bendrt
