#include "editops/masks/boundary_area_share.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace bendrt {

namespace {
constexpr int kBand = 1;     // texels within this distance of the Eq. 3.11 boundary are unmixed
constexpr int kCore = 0;     // pure texels lie at least this far beyond the boundary
constexpr int kWindow = 7;   // radius of the window the pure colours are averaged over
}  // namespace

AreaShareResult BoundaryAreaShare(const std::vector<float> &alpha, const std::vector<float> &colour, int w, int h) {
    AreaShareResult r;
    r.alpha.resize(alpha.size());
    cv::Mat fg(h, w, CV_8U);
    for (size_t i = 0; i < alpha.size(); ++i) fg.data[i] = alpha[i] >= 0.5f;
    // Boundary (Eq. 3.11): a corner neighbour of the other class, i.e. the 3 x 3 max and min differ.
    cv::Mat hi, lo, boundary;
    cv::dilate(fg, hi, cv::Mat::ones(3, 3, CV_8U));
    cv::erode(fg, lo, cv::Mat::ones(3, 3, CV_8U));
    boundary = hi != lo;  // 255 on the boundary
    auto grow = [&](int radius) {
        cv::Mat out;
        cv::dilate(boundary, out, cv::Mat::ones(2 * radius + 1, 2 * radius + 1, CV_8U));
        return out;
    };
    cv::Mat band = grow(kBand), impure = grow(kBand + kCore);
    const bool haveColour = colour.size() == alpha.size() * 3;
    cv::Mat meanF, meanB, countF, countB;
    if (haveColour) {
        cv::Mat c(h, w, CV_32FC3, const_cast<float *>(colour.data()));
        cv::Mat pureF(h, w, CV_32F), pureB(h, w, CV_32F);
        for (size_t i = 0; i < alpha.size(); ++i) {
            bool pure = !impure.data[i];
            pureF.ptr<float>()[i] = pure && fg.data[i];
            pureB.ptr<float>()[i] = pure && !fg.data[i];
        }
        const cv::Size win(2 * kWindow + 1, 2 * kWindow + 1);
        auto masked = [&](const cv::Mat &m) {
            cv::Mat m3, prod, sum;
            cv::merge(std::vector<cv::Mat>{m, m, m}, m3);
            cv::multiply(c, m3, prod);
            cv::boxFilter(prod, sum, -1, win, cv::Point(-1, -1), false, cv::BORDER_CONSTANT);
            return sum;
        };
        meanF = masked(pureF), meanB = masked(pureB);
        cv::boxFilter(pureF, countF, -1, win, cv::Point(-1, -1), false, cv::BORDER_CONSTANT);
        cv::boxFilter(pureB, countB, -1, win, cv::Point(-1, -1), false, cv::BORDER_CONSTANT);
    }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            size_t i = size_t(y) * w + x;
            const bool onBoundary = boundary.data[i];
            r.alpha[i] = onBoundary ? alpha[i] : float(fg.data[i]);
            if (!band.data[i]) continue;
            float nf = haveColour ? countF.at<float>(y, x) : 0, nb = haveColour ? countB.at<float>(y, x) : 0;
            bool unmixed = false;
            if (nf >= 1 && nb >= 1) {
                cv::Vec3f F = meanF.at<cv::Vec3f>(y, x) / nf, B = meanB.at<cv::Vec3f>(y, x) / nb;
                cv::Vec3f d = F - B, c(&colour[3 * i]);
                float dd = d.dot(d), scale = std::max(F.dot(F), B.dot(B));
                if (dd > 1e-4f * scale && dd > 1e-12f) {
                    r.alpha[i] = std::clamp((c - B).dot(d) / dd, 0.f, 1.f);
                    unmixed = true;
                }
            }
            if (onBoundary) ++(unmixed ? r.unmixed : r.kept);
        }
    return r;
}

}  // namespace bendrt
