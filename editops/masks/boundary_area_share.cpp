#include "editops/masks/boundary_area_share.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace bendrt {

namespace {
constexpr int kBand = 1;     // texels within this distance of the Eq. 3.11 boundary are unmixed
constexpr int kCore = 0;     // pure texels lie at least this far beyond the boundary
constexpr int kWindow = 7;   // radius of the window the pure colours are averaged over
constexpr double kOffLine = 0.3, kBeyond = 0.2;  // when a texel is not a mix of the two (below)
constexpr double kModelError = 0.1;  // mean share error on pure texels beyond which the model is rejected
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
    // alpha = argmin |v - (alpha F + (1 - alpha) B)|^2 = (v - B).(F - B) / |F - B|^2 between the
    // window means of the pure texels; false where that is undefined or Eq. 3.8 does not
    // describe the texel: its distance from the segment F-B over kOffLine |F - B| or its share
    // beyond [-kBeyond, 1 + kBeyond] (shading, a cavity, noise larger than the contrast).
    auto unmix = [&](int x, int y, double *share) {
        const size_t i = size_t(y) * w + x;
        float nf = have ? countF.at<float>(y, x) : 0, nb = have ? countB.at<float>(y, x) : 0;
        if (nf < 1 || nb < 1) return false;
        double num = 0, dd = 0, vv = 0, scale = 0;
        for (int c = 0; c < nc; ++c) {
            double F = sumF[size_t(c)].at<float>(y, x) / nf, B = sumB[size_t(c)].at<float>(y, x) / nb;
            double v = mixture[i * nc + c] - B;
            num += v * (F - B);
            dd += (F - B) * (F - B);
            vv += v * v;
            scale += std::max(F * F, B * B);
        }
        if (!(dd > 1e-4 * scale && dd > 1e-12)) return false;
        const double a = num / dd, residual = std::max(0.0, vv - a * a * dd);
        *share = a;
        return residual <= kOffLine * kOffLine * dd && a >= -kBeyond && a <= 1 + kBeyond;
    };
    // The model checked where the answer is known: the pure texels just beyond the band must
    // unmix to their own class. Where they miss it by more than kModelError on average, the
    // material does not mix by area at this contrast (noise above it, shading across whole
    // regions) and no texel is unmixed. (A shaded edge within the band passes this check: where
    // the background is a darker foreground, darkening and mixing are the same direction.)
    if (have) {
        cv::Mat ring = grow(kBand + 2) & ~band;
        double err = 0;
        size_t n = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                double a;
                if (ring.at<uint8_t>(y, x) && unmix(x, y, &a)) err += std::abs(std::clamp(a, 0.0, 1.0) - fg.at<uint8_t>(y, x)), ++n;
            }
        r.modelError = n ? err / n : 0;
        r.modelHolds = n > 0 && r.modelError <= kModelError;
    }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            size_t i = size_t(y) * w + x;
            const bool onBoundary = boundary.data[i];
            r.alpha[i] = onBoundary ? alpha[i] : float(fg.data[i]);
            if (!band.data[i]) continue;
            double a;
            bool unmixed = r.modelHolds && unmix(x, y, &a);
            if (unmixed) r.alpha[i] = float(std::clamp(a, 0.0, 1.0));
            if (onBoundary) ++(unmixed ? r.unmixed : r.kept);
        }
    return r;
}

}  // namespace bendrt
