#include "renderer/render/frame_sequence.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/file_path.h"
#include "core/heavy_library.h"
#include "core/image_file.h"

namespace bendrt {

namespace {
// A frame's 8-bit RGB (the order is kept through to the sheet, so no BGR swap).
cv::Mat Read(const std::string &png) {
    const ImageFile img = ReadImageFile(png);
    cv::Mat m(img.height, img.width, CV_8UC3);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x)
            for (int c = 0; c < 3; ++c)
                m.at<cv::Vec3b>(y, x)[c] = uint8_t(std::lround(std::clamp(img.At(x, y, std::min(c, img.channels - 1)), 0.f, 1.f) * 255));
    return m;
}
}  // namespace

void WriteContactSheet(const std::vector<std::string> &pngs, const std::string &out, int thumbWidth) {
    if (pngs.empty()) throw UserError(out + ": no frames for a contact sheet");
    cv::Mat first = Read(pngs[0]);
    const int tw = std::min(thumbWidth, first.cols);
    const int th = std::max(1, int(std::lround(double(first.rows) * tw / first.cols)));
    const int cols = int(std::ceil(std::sqrt(double(pngs.size())))), rows = int((pngs.size() + cols - 1) / cols);
    const int gap = 4;
    cv::Mat sheet(rows * th + (rows + 1) * gap, cols * tw + (cols + 1) * gap, CV_8UC3, cv::Scalar(32, 32, 32));
    for (size_t i = 0; i < pngs.size(); ++i) {
        cv::Mat thumb;
        cv::resize(Read(pngs[i]), thumb, cv::Size(tw, th), 0, 0, cv::INTER_AREA);
        const int r = int(i) / cols, c = int(i) % cols;
        thumb.copyTo(sheet(cv::Rect(gap + c * (tw + gap), gap + r * (th + gap), tw, th)));
    }
    WriteImageFile(out, ImageFromBytes(sheet.cols, sheet.rows, 3, sheet.ptr<uint8_t>()));
}

void WriteVideo(const std::vector<std::string> &pngs, const std::string &out, double fps) {
    if (pngs.empty()) throw UserError(out + ": no frames for a video");
    WriteAtomically(out, [&](const std::string &tmp) { HeavyLibrary().WriteVideo(pngs, fps, tmp, out); });
}

int CountVideoFrames(const std::string &path) { return HeavyLibrary().VideoFrameCount(path); }

}  // namespace bendrt
