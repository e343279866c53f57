// The image, SSIM and video functions of libbendrt_heavy.so (OpenImageIO and OpenCV's quality,
// imgcodecs and videoio modules), opened on first use (platform/on_demand_library): commands that
// need none start in tens of milliseconds instead of half a second. Errors come back as messages
// (no C++ exception crosses the boundary) and are thrown here as UserError.
#pragma once
#include <string>
#include <vector>

#include "core/image_file.h"

namespace cv {
class Mat;
}

namespace bendrt {

// The table the library exports (bendrt_heavy_functions); every function returns "" or an error.
struct HeavyFunctions {
    int version;
    std::string (*readImage)(const std::string &path, ImageFile *out);
    std::string (*writeImage)(const std::string &formatPath, const std::string &target, const ImageFile &image);
    std::string (*ssim)(const cv::Mat &a, const cv::Mat &b, cv::Mat *map);
    // H.264 of PNG frames (odd sizes padded by one pixel); `name` is the output's name for messages.
    std::string (*writeVideo)(const std::vector<std::string> &frames, double fps, const std::string &target,
                              const std::string &name);
    std::string (*videoFrameCount)(const std::string &path, int *count);
};
constexpr int kHeavyFunctionsVersion = 2;

class HeavyLibraryHandle {
  public:
    ImageFile ReadImage(const std::string &path) const;
    void WriteImage(const std::string &formatPath, const std::string &target, const ImageFile &image) const;
    void Ssim(const cv::Mat &a, const cv::Mat &b, cv::Mat *map) const;
    void WriteVideo(const std::vector<std::string> &frames, double fps, const std::string &target,
                    const std::string &name) const;
    int VideoFrameCount(const std::string &path) const;
    const HeavyFunctions *functions = nullptr;
};

// Opens the library on first use; throws UserError saying where it looked when it cannot.
const HeavyLibraryHandle &HeavyLibrary();

}  // namespace bendrt
