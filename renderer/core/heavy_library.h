// The functions whose libraries are slow to load — OpenImageIO (formats other than EXR and PNG)
// and OpenCV's contrib and video modules (optical flow, thin-plate splines, SSIM, video files),
// about 300 shared libraries together — live in a library of ours, libbendrt_heavy.so, that
// the binary opens with dlopen the first time one is needed. Commands that need none start in
// tens of milliseconds instead of half a second. The library is looked for next to the running
// executable, then in $BENDRT_HEAVY_LIBRARY (a path). Errors come back as messages (no C++
// exception crosses the boundary) and are thrown here as UserError.
#pragma once
#include <string>
#include <vector>

#include "renderer/core/image_file.h"

namespace cv {
class Mat;
}

namespace bendrt {

// Flow methods of the tile mask (editops/masks/tile_mask).
enum class HeavyFlowMethod { Dis, DeepFlow, Farneback, DualTvl1 };

// The table the library exports (bendrt_heavy_functions); every function returns "" or an error.
struct HeavyFunctions {
    int version;
    std::string (*readImage)(const std::string &path, ImageFile *out);
    std::string (*writeImage)(const std::string &formatPath, const std::string &target, const ImageFile &image);
    std::string (*opticalFlow)(const cv::Mat &a, const cv::Mat &b, int method, cv::Mat *flow);
    // Thin-plate spline through `from` -> `to` (point pairs), applied to `image` (warpImage).
    std::string (*thinPlateWarp)(const std::vector<float> &from, const std::vector<float> &to, double regularisation,
                                 const cv::Mat &image, cv::Mat *warped);
    std::string (*ssim)(const cv::Mat &a, const cv::Mat &b, cv::Mat *map);
    // H.264 of PNG frames (odd sizes padded by one pixel); `name` is the output's name for messages.
    std::string (*writeVideo)(const std::vector<std::string> &frames, double fps, const std::string &target,
                              const std::string &name);
    std::string (*videoFrameCount)(const std::string &path, int *count);
};
constexpr int kHeavyFunctionsVersion = 1;

class HeavyLibraryHandle {
  public:
    ImageFile ReadImage(const std::string &path) const;
    void WriteImage(const std::string &formatPath, const std::string &target, const ImageFile &image) const;
    void OpticalFlow(const cv::Mat &a, const cv::Mat &b, HeavyFlowMethod method, cv::Mat *flow) const;
    void ThinPlateWarp(const std::vector<float> &from, const std::vector<float> &to, double regularisation,
                       const cv::Mat &image, cv::Mat *warped) const;
    void Ssim(const cv::Mat &a, const cv::Mat &b, cv::Mat *map) const;
    void WriteVideo(const std::vector<std::string> &frames, double fps, const std::string &target,
                    const std::string &name) const;
    int VideoFrameCount(const std::string &path) const;
    const HeavyFunctions *functions = nullptr;
};

// Opens the library on first use; throws UserError saying where it looked when it cannot.
const HeavyLibraryHandle &HeavyLibrary();
// Whether it is loaded in this process (for the start-up test).
bool HeavyLibraryLoaded();

}  // namespace bendrt
