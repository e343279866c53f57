#include "renderer/render/frame_sequence.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cmath>

#include "renderer/core/error.h"
#include "renderer/core/file_path.h"

namespace bendrt {

namespace {
cv::Mat Read(const std::string &png) {
    cv::Mat m = cv::imread(png, cv::IMREAD_COLOR);
    if (m.empty()) throw UserError(png + ": cannot read frame");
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
    WriteAtomically(out, [&](const std::string &tmp) {
        if (!cv::imwrite(tmp, sheet)) throw UserError(out + ": cannot write");
    });
}

void WriteVideo(const std::vector<std::string> &pngs, const std::string &out, double fps) {
    if (pngs.empty()) throw UserError(out + ": no frames for a video");
    cv::Mat first = Read(pngs[0]);
    const cv::Size size(first.cols + first.cols % 2, first.rows + first.rows % 2);
    WriteAtomically(out, [&](const std::string &tmp) {
        cv::VideoWriter w(tmp, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps, size);
        if (!w.isOpened()) throw UserError(out + ": cannot open an H.264 writer (OpenCV's FFmpeg backend)");
        for (const auto &p : pngs) {
            cv::Mat f = Read(p), padded;
            if (f.size() != first.size()) throw UserError(p + ": frame size differs from the first frame's");
            cv::copyMakeBorder(f, padded, 0, size.height - f.rows, 0, size.width - f.cols, cv::BORDER_REPLICATE);
            w.write(padded);
        }
        w.release();
    });
}

int CountVideoFrames(const std::string &path) {
    cv::VideoCapture c(path, cv::CAP_FFMPEG);
    if (!c.isOpened()) return -1;
    int n = 0;
    cv::Mat f;
    while (c.read(f)) ++n;
    return n;
}

}  // namespace bendrt
