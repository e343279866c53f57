#include "materials/textures/image.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>

#include "renderer/core/error.h"
#include "renderer/core/file_path.h"
#include "renderer/core/image_file.h"

namespace bendrt {

static std::shared_ptr<Image> ReadImage(const std::string &path, ColorEncoding encoding, float gamma) {
    const ImageFile file = ReadImageFile(path);
    const int channels = std::min(file.channels, 4);
    auto img = std::make_shared<Image>(file.width, file.height, channels);
    const size_t n = size_t(file.width) * file.height;
    for (size_t i = 0; i < n; ++i)
        for (int c = 0; c < channels; ++c) img->Data()[i * channels + c] = file.pixels[i * file.channels + c];
    if (file.EightOrSixteenBit() && encoding != ColorEncoding::Linear) {
        int colorChannels = std::min(channels, 3);
        for (size_t i = 0; i < n; ++i)
            for (int c = 0; c < colorChannels; ++c) {
                float &v = img->Data()[i * channels + c];
                v = encoding == ColorEncoding::SRGB ? SRGBToLinear(v) : std::pow(v, gamma);
            }
    }
    const float *d = img->Data();
    for (size_t i = 0; i < n * channels; ++i)
        if (!std::isfinite(d[i]))
            throw UserError(path + ": image contains non-finite values (pixel " +
                            std::to_string(i / channels % file.width) + ", " +
                            std::to_string(i / channels / file.width) + ")");
    return img;
}

void WriteFloatImage(const std::string &path, int width, int height, int channels, const float *pixels,
                     const std::vector<std::string> &channelNames, float mmPerTexel) {
    ImageFile img;
    img.width = width;
    img.height = height;
    img.channels = channels;
    img.channelNames = channelNames;
    img.pixels.assign(pixels, pixels + size_t(width) * height * channels);
    if (mmPerTexel > 0) img.floats["mmPerTexel"] = mmPerTexel;
    WriteImageFile(path, img);
}

std::shared_ptr<const Image> ReadImageCached(const std::string &path, ColorEncoding encoding, float gamma) {
    static std::mutex mutex;
    static std::map<std::tuple<std::string, int, float>, std::shared_ptr<const Image>> cache;
    auto key = std::make_tuple(path, int(encoding), gamma);
    {
        std::lock_guard<std::mutex> lock(mutex);
        auto it = cache.find(key);
        if (it != cache.end()) return it->second;
    }
    auto img = ReadImage(path, encoding, gamma);
    std::lock_guard<std::mutex> lock(mutex);
    cache[key] = img;
    return img;
}

}  // namespace bendrt
