// The RGB film: per-pixel weighted sums over the pixel bounds (the crop window), written
// as a float EXR (with display/data windows and render metadata) plus an sRGB PNG preview.
// Files are written to a temporary name and renamed, so a finished name is never partial.
#pragma once
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/color.h"
#include "core/color_space.h"
#include "core/image_file.h"
#include "core/vecmath.h"

namespace bendrt {

struct PixelBounds {
    int x0, y0, x1, y1;  // [x0, x1) x [y0, y1)
    int Width() const { return x1 - x0; }
    int Height() const { return y1 - y0; }
    size_t Area() const { return size_t(Width()) * Height(); }
};

// A linear value as displayed: clamped to [0, 1] (non-finite values as 0), sRGB-encoded; and as
// the 8-bit value of the previews.
float DisplaySrgb(float linear);
uint8_t SrgbByte(float linear);

// An sRGB-encoded, clamped 8-bit PNG of w x h linear RGB values (the previews beside every EXR),
// and the same image in memory (EncodePngBytes of it: the studio's previews).
ImageFile SrgbImage(int w, int h, const std::function<RGB(int x, int y)> &pixel);
void WriteSrgbPng(const std::string &path, int w, int h, const std::function<RGB(int x, int y)> &pixel);

class Film {
  public:
    // Crop window in NDC [x0, x1, y0, y1] as pbrt: pixels from ceil(res*x0) to ceil(res*x1).
    Film(Point2i resolution, const float cropWindow[4]);
    Point2i FullResolution() const { return resolution_; }
    const PixelBounds &Bounds() const { return bounds_; }

    // Adds one weighted sample to pixel (x, y) (absolute coordinates inside Bounds()).
    void AddSample(int x, int y, const RGB &L, float weight) {
        size_t i = size_t(y - bounds_.y0) * bounds_.Width() + (x - bounds_.x0);
        sum_[i] += L * weight;
        weightSum_[i] += weight;
    }
    RGB GetPixel(int x, int y) const;
    // Every pixel of Bounds(), row-major.
    std::vector<RGB> Pixels() const;

    // Writes OUT.exr (float RGB) with string metadata, and if pngPath is non-empty an
    // sRGB-encoded, clamped 8-bit preview. Throws UserError naming the file on failure.
    void WriteEXR(const std::string &path, const std::map<std::string, std::string> &metadata) const;
    // Extra float channels written after R G B (the G-buffer's AOVs), one plane per name over Bounds().
    void SetAovs(std::vector<std::string> names, std::vector<std::vector<float>> planes);
    void WritePNG(const std::string &path) const;
    // The colour space of the pixels (the sensor's output), written into the EXR header.
    void SetColorSpace(const RGBColorSpace &cs) { colorSpace_ = &cs; }

  private:
    const RGBColorSpace *colorSpace_ = &RGBColorSpace::SRGB();
    Point2i resolution_;
    PixelBounds bounds_;
    std::vector<RGB> sum_;
    std::vector<float> weightSum_;
    std::vector<std::string> aovNames_;
    std::vector<std::vector<float>> aovPlanes_;
};


}  // namespace bendrt
