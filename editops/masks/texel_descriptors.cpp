#include "editops/masks/texel_descriptors.h"

#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include <cmath>
#include <stdexcept>

namespace bendrt {

std::vector<std::vector<float>> GaborMagnitudes(const std::vector<float> &plane, int width, int height) {
    cv::Mat src(height, width, CV_32F, const_cast<float *>(plane.data()));
    // One octave of bandwidth: sigma = lambda / pi * sqrt(ln 2 / 2) * (2^b + 1) / (2^b - 1), b = 1.
    const double lambda = TexelDescriptors::kGaborWavelength;
    const double sigma = lambda / M_PI * std::sqrt(std::log(2.0) / 2) * 3.0;
    const int half = int(std::ceil(3 * sigma));
    std::vector<std::vector<float>> out(TexelDescriptors::kGaborOrientations);
    for (int o = 0; o < TexelDescriptors::kGaborOrientations; ++o) {
        double theta = o * M_PI / TexelDescriptors::kGaborOrientations;
        cv::Mat even = cv::getGaborKernel(cv::Size(2 * half + 1, 2 * half + 1), sigma, theta, lambda, 1.0, 0, CV_32F);
        cv::Mat odd = cv::getGaborKernel(cv::Size(2 * half + 1, 2 * half + 1), sigma, theta, lambda, 1.0, M_PI / 2, CV_32F);
        even -= cv::mean(even)[0];  // no response to constant lightness
        cv::Mat re, im, mag;
        cv::filter2D(src, re, CV_32F, even, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
        cv::filter2D(src, im, CV_32F, odd, cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
        cv::magnitude(re, im, mag);
        out[o].assign(mag.ptr<float>(), mag.ptr<float>() + size_t(width) * height);
    }
    return out;
}

Eigen::MatrixXf SquaredDistances(const Eigen::MatrixXf &a, const Eigen::MatrixXf &b) {
    Eigen::MatrixXf d = (-2.f * a * b.transpose()).colwise() + a.rowwise().squaredNorm();
    d.rowwise() += b.rowwise().squaredNorm().transpose();
    return d.cwiseMax(0.f);
}

void Standardise(std::vector<float> &c) {
    double sum = 0, sq = 0;
    for (float v : c) sum += v;
    const double mean = sum / c.size();
    for (float v : c) sq += (v - mean) * (v - mean);
    const double sd = std::sqrt(sq / c.size());
    const float scale = sd > 1e-6 * std::max(1.0, std::abs(mean)) ? float(1 / sd) : 0.f;
    for (float &v : c) v = float(v - mean) * scale;
}

TexelDescriptors::TexelDescriptors(const MaskMaterial &m) : w_(m.features.Width()), h_(m.features.Height()) {
    const size_t n = size_t(w_) * h_;
    if (n == 0 || m.lightness.size() != n) throw std::invalid_argument("descriptors: lightness does not match the features");
    for (int p = 0; p < m.features.NumPlanes(); ++p) {
        auto s = m.features.Plane(p);
        channels_.emplace_back(s.begin(), s.end());
    }
    for (auto &g : GaborMagnitudes(m.lightness, w_, h_)) channels_.push_back(std::move(g));
    for (auto &c : channels_) Standardise(c);
}

void TexelDescriptors::Fill(int texel, float *row) const {
    const int x = texel % w_, y = texel / w_, r = kPatch / 2;
    const int nc = Channels();
    for (int dy = -r; dy <= r; ++dy) {
        int yy = std::clamp(y + dy, 0, h_ - 1);
        for (int dx = -r; dx <= r; ++dx) {
            size_t j = size_t(yy) * w_ + std::clamp(x + dx, 0, w_ - 1);
            for (int c = 0; c < nc; ++c) *row++ = channels_[c][j];
        }
    }
}

Eigen::MatrixXf TexelDescriptors::Rows(const std::vector<int> &texels) const {
    // Row-major scratch, then one transpose into Eigen's column-major layout.
    Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m(Eigen::Index(texels.size()), Dimension());
    tbb::parallel_for(size_t(0), texels.size(), [&](size_t i) { Fill(texels[i], m.row(Eigen::Index(i)).data()); });
    return m;
}

Eigen::MatrixXf TexelDescriptors::RowRange(int begin, int end) const {
    Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m(end - begin, Dimension());
    tbb::parallel_for(begin, end, [&](int i) { Fill(i, m.row(i - begin).data()); });
    return m;
}

}  // namespace bendrt
