// libbendrt_heavy.so: the functions of core/heavy_library.h and
// editops/masks/tile_mask_vision.h, implemented with the
// libraries that are slow to load (OpenImageIO, OpenCV optflow/shape/quality/video/videoio).
// The bendrt binary opens it with dlopen on first use. Every function catches everything and
// returns an error message: no exception crosses the library boundary.
#include <OpenImageIO/imageio.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/optflow.hpp>
#include <opencv2/quality/qualityssim.hpp>
#include <opencv2/shape.hpp>
#include <opencv2/video/tracking.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cstring>

#include "editops/masks/tile_mask.h"
#include "editops/masks/tile_mask_vision.h"
#include "core/heavy_library.h"

namespace bendrt {
namespace {

template <typename F> std::string Guard(F &&f) {
    try {
        return f();
    } catch (const std::exception &e) {
        return e.what();
    } catch (...) {
        return "unknown error";
    }
}

std::string ReadImage(const std::string &path, ImageFile *out) {
    return Guard([&]() -> std::string {
        auto in = OIIO::ImageInput::open(path);
        if (!in) return path + ": cannot read image: " + OIIO::geterror();
        const OIIO::ImageSpec &spec = in->spec();
        if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0) return path + ": cannot read image: no pixels";
        ImageFile img;
        img.width = spec.width;
        img.height = spec.height;
        img.channels = spec.nchannels;
        img.x = spec.x - spec.full_x;
        img.y = spec.y - spec.full_y;
        img.fullWidth = spec.full_width;
        img.fullHeight = spec.full_height;
        img.channelNames = spec.channelnames;
        const auto base = spec.format.basetype;
        img.stored = base == OIIO::TypeDesc::UINT8    ? StoredPixels::UInt8
                     : base == OIIO::TypeDesc::UINT16 ? StoredPixels::UInt16
                     : base == OIIO::TypeDesc::HALF   ? StoredPixels::Half
                     : base == OIIO::TypeDesc::FLOAT  ? StoredPixels::Float
                                                      : StoredPixels::Other;
        img.pixels.resize(size_t(img.width) * img.height * img.channels);
        if (!in->read_image(0, 0, 0, img.channels, OIIO::TypeDesc::FLOAT, img.pixels.data()))
            return path + ": cannot read image: " + in->geterror();
        for (const auto &p : spec.extra_attribs) {
            if (p.type() == OIIO::TypeDesc::STRING) img.strings[p.name().string()] = p.get_string();
            else if (p.type() == OIIO::TypeDesc::FLOAT || p.type() == OIIO::TypeDesc::INT || p.type() == OIIO::TypeDesc::DOUBLE)
                img.floats[p.name().string()] = p.get_float();
        }
        *out = std::move(img);
        return "";
    });
}

std::string WriteImage(const std::string &formatPath, const std::string &target, const ImageFile &img) {
    return Guard([&]() -> std::string {
        auto out = OIIO::ImageOutput::create(formatPath);
        if (!out) return formatPath + ": cannot write image: " + OIIO::geterror();
        const OIIO::TypeDesc type = img.stored == StoredPixels::UInt8    ? OIIO::TypeDesc::UINT8
                                    : img.stored == StoredPixels::UInt16 ? OIIO::TypeDesc::UINT16
                                                                         : OIIO::TypeDesc::FLOAT;
        OIIO::ImageSpec spec(img.width, img.height, img.channels, type);
        spec.x = img.x;
        spec.y = img.y;
        spec.full_width = img.fullWidth > 0 ? img.fullWidth : img.width;
        spec.full_height = img.fullHeight > 0 ? img.fullHeight : img.height;
        if (!img.channelNames.empty()) spec.channelnames = img.channelNames;
        spec.attribute("DateTime", "");  // the same data gives the same bytes
        for (const auto &[k, v] : img.strings) spec.attribute(k, v);
        for (const auto &[k, v] : img.floats) spec.attribute(k, v);
        if (!out->open(target, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, img.pixels.data()) || !out->close())
            return formatPath + ": cannot write image: " + out->geterror();
        return "";
    });
}

std::string OpticalFlow(const cv::Mat &A, const cv::Mat &B, int method, cv::Mat *flow) {
    return Guard([&]() -> std::string {
        switch (FlowMethod(method)) {
        case FlowMethod::DIS: {
            auto dis = cv::DISOpticalFlow::create(cv::DISOpticalFlow::PRESET_MEDIUM);
            dis->setPatchSize(std::clamp(A.cols / 8, 4, 8));
            dis->setPatchStride(std::max(1, dis->getPatchSize() / 2));
            dis->calc(A, B, *flow);
            break;
        }
        case FlowMethod::DeepFlow: cv::optflow::createOptFlow_DeepFlow()->calc(A, B, *flow); break;
        case FlowMethod::Farneback: cv::calcOpticalFlowFarneback(A, B, *flow, 0.5, 3, 9, 5, 5, 1.1, 0); break;
        case FlowMethod::DualTVL1: cv::optflow::DualTVL1OpticalFlow::create()->calc(A, B, *flow); break;
        }
        return "";
    });
}

std::string ThinPlateWarp(const std::vector<float> &from, const std::vector<float> &to, double regularisation,
                          const cv::Mat &image, cv::Mat *warped) {
    return Guard([&]() -> std::string {
        std::vector<cv::Point2f> a, b;
        std::vector<cv::DMatch> matches;
        for (size_t i = 0; i + 1 < from.size(); i += 2) {
            a.push_back({from[i], from[i + 1]});
            b.push_back({to[i], to[i + 1]});
            matches.emplace_back(int(matches.size()), int(matches.size()), 0.f);
        }
        auto tps = cv::createThinPlateSplineShapeTransformer(regularisation);
        // estimateTransformation(a, b) makes T(a) = b, and warpImage samples out(p) = in(T(p)).
        tps->estimateTransformation(a, b, matches);
        tps->warpImage(image, *warped, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
        return "";
    });
}

std::string Ssim(const cv::Mat &a, const cv::Mat &b, cv::Mat *map) {
    return Guard([&]() -> std::string {
        cv::quality::QualitySSIM::compute(a, b, *map);
        return "";
    });
}

std::string WriteVideo(const std::vector<std::string> &frames, double fps, const std::string &target, const std::string &name) {
    return Guard([&]() -> std::string {
        if (frames.empty()) return name + ": no frames for a video";
        auto read = [](const std::string &png, cv::Mat *m) {
            *m = cv::imread(png, cv::IMREAD_COLOR);
            return !m->empty();
        };
        cv::Mat first;
        if (!read(frames[0], &first)) return frames[0] + ": cannot read frame";
        const cv::Size size(first.cols + first.cols % 2, first.rows + first.rows % 2);
        cv::VideoWriter w(target, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps, size);
        if (!w.isOpened()) return name + ": cannot open an H.264 writer (OpenCV's FFmpeg backend)";
        for (const auto &p : frames) {
            cv::Mat f, padded;
            if (!read(p, &f)) return p + ": cannot read frame";
            if (f.size() != first.size()) return p + ": frame size differs from the first frame's";
            cv::copyMakeBorder(f, padded, 0, size.height - f.rows, 0, size.width - f.cols, cv::BORDER_REPLICATE);
            w.write(padded);
        }
        w.release();
        return "";
    });
}

std::string VideoFrameCount(const std::string &path, int *count) {
    return Guard([&]() -> std::string {
        cv::VideoCapture c(path, cv::CAP_FFMPEG);
        if (!c.isOpened()) {
            *count = -1;
            return "";
        }
        int n = 0;
        cv::Mat f;
        while (c.read(f)) ++n;
        *count = n;
        return "";
    });
}

const HeavyFunctions kFunctions = {kHeavyFunctionsVersion, ReadImage, WriteImage, Ssim, WriteVideo, VideoFrameCount};
const TileMaskVision kVision = {kTileMaskVisionVersion, OpticalFlow, ThinPlateWarp};

}  // namespace
}  // namespace bendrt

// Both return `const void *`: platform/on_demand_library calls them through that exact type.
extern "C" __attribute__((visibility("default"))) const void *bendrt_heavy_functions() {
    return &bendrt::kFunctions;
}

extern "C" __attribute__((visibility("default"))) const void *bendrt_tile_mask_vision() {
    return &bendrt::kVision;
}
