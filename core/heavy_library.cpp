#include "core/heavy_library.h"

#include <mutex>
#include <stdexcept>

#include "platform/on_demand_library.h"
#include "core/error.h"

namespace bendrt {

namespace {
void Check(const std::string &error) {
    if (!error.empty()) throw UserError(error);
}
}  // namespace

const HeavyLibraryHandle &HeavyLibrary() {
    static HeavyLibraryHandle handle;
    static std::once_flag once;
    // call_once: racing first calls wait for one load; a load that throws leaves the flag unset, so
    // a later call tries again (and reports again) instead of finding a half-set handle.
    std::call_once(once, [] {
        try {
            handle.functions = static_cast<const HeavyFunctions *>(OnDemandTable("bendrt_heavy_functions", kHeavyFunctionsVersion));
        } catch (const std::runtime_error &e) {
            throw UserError(e.what());
        }
    });
    return handle;
}

ImageFile HeavyLibraryHandle::ReadImage(const std::string &path) const {
    ImageFile img;
    Check(functions->readImage(path, &img));
    return img;
}

void HeavyLibraryHandle::WriteImage(const std::string &formatPath, const std::string &target, const ImageFile &image) const {
    Check(functions->writeImage(formatPath, target, image));
}

void HeavyLibraryHandle::Ssim(const cv::Mat &a, const cv::Mat &b, cv::Mat *map) const { Check(functions->ssim(a, b, map)); }

void HeavyLibraryHandle::WriteVideo(const std::vector<std::string> &frames, double fps, const std::string &target,
                                    const std::string &name) const {
    Check(functions->writeVideo(frames, fps, target, name));
}

int HeavyLibraryHandle::VideoFrameCount(const std::string &path) const {
    int n = 0;
    Check(functions->videoFrameCount(path, &n));
    return n;
}

}  // namespace bendrt
