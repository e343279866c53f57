#include "editops/masks/boundary_area_share.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace bendrt {

namespace {
constexpr int kBand = 1;     // texels within this distance of the Eq. 3.11 boundary are unmixed
constexpr int kCore = 0;     // pure texels lie at least this far beyond the boundary
constexpr int kWindow = 7;   // radius of the window the pure colours are averaged over
}  // namespace

AreaShareResult BoundaryAreaShare(const std::vector<float> &alpha, const std::vector<float> &mixture, int nc, int w,
                                  int h) {
    AreaShareResult r;
    r.alpha.resize(alpha.size());
    cv::Mat fg(h, w, CV_8U);
    for (size_t i = 0; i < alpha.size(); ++i) fg.data[i] = alpha[i] >= 0.5f;
    // Boundary (Eq. 3.11): a corner neighbour of the other class, i.e. the 3 x 3 max and min differ.
    cv::Mat hi, lo;
    cv::dilate(fg, hi, cv::Mat::ones(3, 3, CV_8U));
    cv::erode(fg, lo, cv::Mat::ones(3, 3, CV_8U));
    cv::Mat boundary = hi != lo;  // 255 on the boundary
    auto grow = [&](int radius) {
        cv::Mat out;
        cv::dilate(boundary, out, cv::Mat::ones(2 * radius + 1, 2 * radius + 1, CV_8U));
        return out;
    };
    cv::Mat band = grow(kBand), impure = grow(kBand + kCore);
    const bool have = nc > 0 && mixture.size() == alpha.size() * size_t(nc);
    // Window sums of the pure texels' values and counts, per class: box filters (OpenCV).
    std::vector<cv::Mat> sumF(static_cast<size_t>(nc)), sumB(static_cast<size_t>(nc));
    cv::Mat countF, countB;
    if (have) {
        cv::Mat pureF(h, w, CV_32F), pureB(h, w, CV_32F);
        for (size_t i = 0; i < alpha.size(); ++i) {
            bool pure = !impure.data[i];
            pureF.ptr<float>()[i] = pure && fg.data[i];
            pureB.ptr<float>()[i] = pure && !fg.data[i];
        }
        const cv::Size win(2 * kWindow + 1, 2 * kWindow + 1);
        auto box = [&](const cv::Mat &m) {
            cv::Mat out;
            cv::boxFilter(m, out, -1, win, cv::Point(-1, -1), false, cv::BORDER_CONSTANT);
            return out;
        };
        countF = box(pureF), countB = box(pureB);
        cv::Mat channel(h, w, CV_32F);
        for (int c = 0; c < nc; ++c) {
            for (size_t i = 0; i < alpha.size(); ++i) channel.ptr<float>()[i] = mixture[i * nc + c];
            sumF[size_t(c)] = box(channel.mul(pureF));
            sumB[size_t(c)] = box(channel.mul(pureB));
        }
    }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            size_t i = size_t(y) * w + x;
            const bool onBoundary = boundary.data[i];
            r.alpha[i] = onBoundary ? alpha[i] : float(fg.data[i]);
            if (!band.data[i]) continue;
            float nf = have ? countF.at<float>(y, x) : 0, nb = have ? countB.at<float>(y, x) : 0;
            bool unmixed = false;
            if (nf >= 1 && nb >= 1) {
                // alpha = argmin |v - (alpha F + (1 - alpha) B)|^2 = (v - B).(F - B) / |F - B|^2.
                double num = 0, dd = 0, scale = 0;
                for (int c = 0; c < nc; ++c) {
                    double F = sumF[size_t(c)].at<float>(y, x) / nf, B = sumB[size_t(c)].at<float>(y, x) / nb;
                    num += (mixture[i * nc + c] - B) * (F - B);
                    dd += (F - B) * (F - B);
                    scale += std::max(F * F, B * B);
                }
                if (dd > 1e-4 * scale && dd > 1e-12) {
                    r.alpha[i] = float(std::clamp(num / dd, 0.0, 1.0));
                    unmixed = true;
                }
            }
            if (onBoundary) ++(unmixed ? r.unmixed : r.kept);
        }
    return r;
}

}  // namespace bendrt
