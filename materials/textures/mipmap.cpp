#include "materials/textures/mipmap.h"

#include <map>
#include <mutex>
#include <opencv2/imgproc.hpp>

namespace bendrt {

MIPMap::MIPMap(std::shared_ptr<const Image> image) {
    levels_.push_back(std::move(image));
    while (levels_.back()->Width() > 1 || levels_.back()->Height() > 1) {
        const Image &src = *levels_.back();
        const int w = std::max(1, (src.Width() + 1) / 2), h = std::max(1, (src.Height() + 1) / 2), c = src.Channels();
        auto next = std::make_shared<Image>(w, h, c);
        const cv::Mat from(src.Height(), src.Width(), CV_32FC(c), const_cast<float *>(src.Data()));
        cv::Mat to(h, w, CV_32FC(c), next->Data());
        cv::resize(from, to, cv::Size(w, h), 0, 0, cv::INTER_AREA);
        levels_.push_back(std::move(next));
    }
}

float MIPMap::LevelFor(float width) const { return float(Levels() - 1) + std::log2(std::max(width, 1e-8f)); }

RGB MIPMap::Lookup(int level, Point2f st, MIPFilter filter, WrapMode wrap) const {
    const Image &img = Level(level);
    const float x = st.x * float(img.Width()), y = st.y * float(img.Height());
    if (filter == MIPFilter::Point) return img.Texel(int(std::floor(x)), int(std::floor(y)), wrap);
    return img.Bilerp(x, y, wrap);
}

RGB MIPMap::Filter(Point2f st, const std::array<float, 4> &dst, MIPFilter filter, WrapMode wrap) const {
    const float width = 2 * std::max({std::abs(dst[0]), std::abs(dst[1]), std::abs(dst[2]), std::abs(dst[3])});
    if (width == 0) return Lookup(0, st, filter, wrap);
    const float level = LevelFor(width);
    if (level >= float(Levels() - 1)) return Level(Levels() - 1).GetRGB(0, 0);
    const int iLevel = std::max(0, int(std::floor(level)));
    if (filter != MIPFilter::Trilinear || level < 0) return Lookup(iLevel, st, filter, wrap);
    const float delta = level - float(iLevel);
    return (1 - delta) * Lookup(iLevel, st, filter, wrap) + delta * Lookup(iLevel + 1, st, filter, wrap);
}

std::shared_ptr<const MIPMap> MIPMapOf(const std::shared_ptr<const Image> &image) {
    static std::mutex mutex;
    static std::map<const Image *, std::weak_ptr<const MIPMap>> pyramids;
    std::lock_guard lock(mutex);
    auto &slot = pyramids[image.get()];
    if (auto m = slot.lock()) return m;
    auto m = std::make_shared<const MIPMap>(image);
    slot = m;
    return m;
}

}  // namespace bendrt
