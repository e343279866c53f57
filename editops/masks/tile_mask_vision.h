// What the tile mask needs from OpenCV's video/optflow (dense optical flow) and shape
// (thin-plate splines) modules: they live in libbendrt_heavy.so (platform/on_demand_library),
// because their ~150 dependencies would otherwise load with every bendrt command. Every
// function returns "" or an error message (no exception crosses the library boundary).
#pragma once
#include <string>
#include <vector>

namespace cv {
class Mat;
}

namespace bendrt {

struct TileMaskVision {
    int version;
    // method: a FlowMethod (editops/masks/tile_mask.h); a, b 8-bit grey; flow CV_32FC2.
    std::string (*opticalFlow)(const cv::Mat &a, const cv::Mat &b, int method, cv::Mat *flow);
    // The thin-plate spline T with T(from) = to ((x, y) pairs), applied as out(p) = image(T(p)).
    std::string (*thinPlateWarp)(const std::vector<float> &from, const std::vector<float> &to, double regularisation,
                                 const cv::Mat &image, cv::Mat *warped);
};
constexpr int kTileMaskVisionVersion = 1;

}  // namespace bendrt
