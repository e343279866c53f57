#include "materials/textures/image.h"

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <mutex>

#include "renderer/core/error.h"
#include "renderer/core/file_path.h"

namespace bendrt {

static std::shared_ptr<Image> ReadImage(const std::string &path, ColorEncoding encoding, float gamma) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) throw UserError(path + ": cannot read image: " + OIIO::geterror());
    const OIIO::ImageSpec &spec = in->spec();
    if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0)
        throw UserError(path + ": image has no pixels");
    int channels = std::min(spec.nchannels, 4);
    auto img = std::make_shared<Image>(spec.width, spec.height, channels);
    if (!in->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, img->Data()))
        throw UserError(path + ": cannot read image: " + in->geterror());
    bool eightBit = spec.format.basetype == OIIO::TypeDesc::UINT8 ||
                    spec.format.basetype == OIIO::TypeDesc::UINT16;
    if (eightBit && encoding != ColorEncoding::Linear) {
        size_t n = size_t(spec.width) * spec.height;
        int colorChannels = std::min(channels, 3);
        for (size_t i = 0; i < n; ++i)
            for (int c = 0; c < colorChannels; ++c) {
                float &v = img->Data()[i * channels + c];
                v = encoding == ColorEncoding::SRGB ? SRGBToLinear(v) : std::pow(v, gamma);
            }
    }
    const float *d = img->Data();
    for (size_t i = 0; i < size_t(spec.width) * spec.height * channels; ++i)
        if (!std::isfinite(d[i]))
            throw UserError(path + ": image contains non-finite values (pixel " +
                            std::to_string(i / channels % spec.width) + ", " +
                            std::to_string(i / channels / spec.width) + ")");
    return img;
}

void WriteFloatImage(const std::string &path, int width, int height, int channels, const float *pixels,
                     const std::vector<std::string> &channelNames, float mmPerTexel) {
    std::filesystem::path dir = std::filesystem::path(path).parent_path();
    if (!dir.empty()) std::filesystem::create_directories(dir);
    WriteAtomically(path, [&](const std::string &tmp) {
        auto out = OIIO::ImageOutput::create(path);
        if (!out) throw UserError(path + ": cannot write image: " + OIIO::geterror());
        OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::FLOAT);
        if (!channelNames.empty()) spec.channelnames = channelNames;
        spec.attribute("DateTime", "");
        if (mmPerTexel > 0) spec.attribute("mmPerTexel", mmPerTexel);
        if (!out->open(tmp, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, pixels) || !out->close())
            throw UserError(path + ": cannot write image: " + out->geterror());
    });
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
