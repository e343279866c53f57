#include "renderer/film/film.h"


#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "core/file_path.h"
#include "core/image_file.h"

namespace bendrt {

Film::Film(Point2i resolution, const float c[4]) : resolution_(resolution) {
    bounds_.x0 = int(std::ceil(resolution.x * std::clamp(c[0], 0.f, 1.f)));
    bounds_.x1 = int(std::ceil(resolution.x * std::clamp(c[1], 0.f, 1.f)));
    bounds_.y0 = int(std::ceil(resolution.y * std::clamp(c[2], 0.f, 1.f)));
    bounds_.y1 = int(std::ceil(resolution.y * std::clamp(c[3], 0.f, 1.f)));
    if (bounds_.Width() <= 0 || bounds_.Height() <= 0) throw UserError("crop window selects no pixels");
    sum_.assign(bounds_.Area(), RGB(0.f));
    weightSum_.assign(bounds_.Area(), 0.f);
}

RGB Film::GetPixel(int x, int y) const {
    size_t i = size_t(y - bounds_.y0) * bounds_.Width() + (x - bounds_.x0);
    return weightSum_[i] != 0 ? sum_[i] / weightSum_[i] : RGB(0.f);
}

void Film::SetAovs(std::vector<std::string> names, std::vector<std::vector<float>> planes) {
    for (const auto &p : planes)
        if (p.size() != bounds_.Area()) throw std::invalid_argument("AOV plane of the wrong size");
    aovNames_ = std::move(names);
    aovPlanes_ = std::move(planes);
}

void Film::WriteEXR(const std::string &path, const std::map<std::string, std::string> &metadata) const {
    int w = bounds_.Width(), h = bounds_.Height();
    const int nc = 3 + int(aovNames_.size());
    std::vector<float> pixels(size_t(w) * h * nc);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            RGB c = GetPixel(x + bounds_.x0, y + bounds_.y0);
            const size_t i = size_t(y) * w + x;
            for (int k = 0; k < 3; ++k) pixels[i * nc + k] = c[k];
            for (size_t a = 0; a < aovPlanes_.size(); ++a) pixels[i * nc + 3 + a] = aovPlanes_[a][i];
        }
    ImageFile img;
    img.width = w;
    img.height = h;
    img.channels = nc;
    img.x = bounds_.x0;
    img.y = bounds_.y0;
    img.fullWidth = resolution_.x;
    img.fullHeight = resolution_.y;
    img.channelNames = {"R", "G", "B"};
    for (const auto &n : aovNames_) img.channelNames.push_back(n);
    img.pixels = std::move(pixels);
    img.strings = metadata;
    img.chromaticities = colorSpace_->Chromaticities();
    WriteImageFile(path, img);  // the format the name asks for
}

float DisplaySrgb(float v) { return std::isfinite(v) ? LinearToSRGB(std::clamp(v, 0.f, 1.f)) : 0.f; }

uint8_t SrgbByte(float v) { return uint8_t(std::clamp(int(DisplaySrgb(v) * 255 + 0.5f), 0, 255)); }

std::vector<RGB> Film::Pixels() const {
    std::vector<RGB> px(bounds_.Area());
    for (int y = 0; y < bounds_.Height(); ++y)
        for (int x = 0; x < bounds_.Width(); ++x) px[size_t(y) * bounds_.Width() + x] = GetPixel(x + bounds_.x0, y + bounds_.y0);
    return px;
}

ImageFile SrgbImage(int w, int h, const std::function<RGB(int, int)> &pixel) {
    std::vector<uint8_t> pixels(size_t(w) * h * 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            RGB c = pixel(x, y);
            for (int k = 0; k < 3; ++k) pixels[(size_t(y) * w + x) * 3 + k] = SrgbByte(c[k]);
        }
    return ImageFromBytes(w, h, 3, pixels.data());
}

void WriteSrgbPng(const std::string &path, int w, int h, const std::function<RGB(int, int)> &pixel) {
    WriteImageFile(path, SrgbImage(w, h, pixel));
}

void Film::WritePNG(const std::string &path) const {
    WriteSrgbPng(path, bounds_.Width(), bounds_.Height(),
                 [&](int x, int y) { return GetPixel(x + bounds_.x0, y + bounds_.y0); });
}

}  // namespace bendrt
