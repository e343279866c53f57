#include "renderer/core/heavy_library.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>

#include "renderer/core/error.h"

namespace bendrt {

namespace {

std::string ExecutableDirectory() {
    std::error_code ec;
    std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::string() : exe.parent_path().string();
}

HeavyLibraryHandle Open() {
    std::vector<std::string> candidates;
    if (const char *env = std::getenv("BENDRT_HEAVY_LIBRARY"); env && *env) candidates.push_back(env);
    const std::string dir = ExecutableDirectory();
    if (!dir.empty()) {
        candidates.push_back(dir + "/libbendrt_heavy.so");
        candidates.push_back(dir + "/../lib/bendrt/libbendrt_heavy.so");
    }
    std::string tried;
    for (const std::string &path : candidates) {
        if (!std::filesystem::exists(path)) {
            tried += (tried.empty() ? "" : ", ") + path;
            continue;
        }
        void *handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) throw UserError(path + ": cannot load the OpenImageIO/OpenCV library: " + dlerror());
        auto get = reinterpret_cast<const HeavyFunctions *(*)()>(dlsym(handle, "bendrt_heavy_functions"));
        const HeavyFunctions *f = get ? get() : nullptr;
        if (!f || f->version != kHeavyFunctionsVersion)
            throw UserError(path + ": not the libbendrt_heavy.so of this bendrt (rebuild it)");
        HeavyLibraryHandle h;
        h.functions = f;
        return h;  // never closed: the process keeps it to exit
    }
    throw UserError("this needs libbendrt_heavy.so (OpenImageIO for image formats other than EXR and PNG, "
                    "OpenCV's flow/shape/quality/video modules), which was not found: tried " + tried);
}

std::once_flag once;
HeavyLibraryHandle library;
std::string loadError;
bool loaded = false;

void Check(const std::string &error) {
    if (!error.empty()) throw UserError(error);
}

}  // namespace

const HeavyLibraryHandle &HeavyLibrary() {
    std::call_once(once, [] {
        try {
            library = Open();
            loaded = true;
        } catch (const UserError &e) {
            loadError = e.what();
        }
    });
    if (!loaded) throw UserError(loadError);
    return library;
}

bool HeavyLibraryLoaded() { return loaded; }

ImageFile HeavyLibraryHandle::ReadImage(const std::string &path) const {
    ImageFile img;
    Check(functions->readImage(path, &img));
    return img;
}

void HeavyLibraryHandle::WriteImage(const std::string &formatPath, const std::string &target, const ImageFile &image) const {
    Check(functions->writeImage(formatPath, target, image));
}

void HeavyLibraryHandle::OpticalFlow(const cv::Mat &a, const cv::Mat &b, HeavyFlowMethod method, cv::Mat *flow) const {
    Check(functions->opticalFlow(a, b, int(method), flow));
}

void HeavyLibraryHandle::ThinPlateWarp(const std::vector<float> &from, const std::vector<float> &to, double regularisation,
                                       const cv::Mat &image, cv::Mat *warped) const {
    Check(functions->thinPlateWarp(from, to, regularisation, image, warped));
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
