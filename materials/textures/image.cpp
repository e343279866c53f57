#include "materials/textures/image.h"

#include <cmath>
#include <filesystem>

#include "core/color_space.h"
#include "core/file_cache.h"
#include "core/error.h"
#include "core/file_path.h"
#include "core/image_file.h"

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
    // An EXR in another named colour space (pbrt-v4 writes its film's): its colours as linear
    // sRGB, which textures evaluate to.
    if (const RGBColorSpace *cs = file.chromaticities ? RGBColorSpace::WithChromaticities(*file.chromaticities) : nullptr;
        cs && cs != &RGBColorSpace::SRGB() && channels >= 3)
        for (size_t i = 0; i < n; ++i) {
            float *p = img->Data() + i * channels;
            const RGB c = cs->Convert(RGB(p[0], p[1], p[2]), RGBColorSpace::SRGB());
            for (int k = 0; k < 3; ++k) p[k] = c[k];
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
    static FileCache<Image> cache;
    const std::string variant = std::to_string(int(encoding)) + "/" + std::to_string(gamma);
    return cache.Get(path, variant, [&] { return ReadImage(path, encoding, gamma); });
}

}  // namespace bendrt
