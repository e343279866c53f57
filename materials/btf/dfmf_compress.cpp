#include "materials/btf/dfmf_compress.h"

#include <Eigen/Dense>

#include <random>
#include <stdexcept>

namespace bendrt {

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
    BtfFactors &f = r.factors;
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

}  // namespace bendrt
