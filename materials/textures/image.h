// A float RGB(A) image in memory, read through ReadImageFile, with pixel (0,0) at the top
// left. Shared by image textures and environment lights; loads are cached by path+encoding.
#pragma once
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/color.h"

namespace bendrt {

enum class ColorEncoding { Linear, SRGB, Gamma };

// What a lookup outside [0, w) x [0, h) reads.
enum class WrapMode { Repeat, Clamp, Black };

class Image {
  public:
    Image(int width, int height, int channels) : w_(width), h_(height), c_(channels),
        data_(size_t(width) * height * channels, 0.f) {}
    int Width() const { return w_; }
    int Height() const { return h_; }
    int Channels() const { return c_; }
    float *Data() { return data_.data(); }
    const float *Data() const { return data_.data(); }
    float GetChannel(int x, int y, int c) const { return data_[(size_t(y) * w_ + x) * c_ + c]; }
    // RGB of a texel; 1- and 2-channel images are grey.
    RGB GetRGB(int x, int y) const {
        const float *p = &data_[(size_t(y) * w_ + x) * c_];
        return c_ >= 3 ? RGB(p[0], p[1], p[2]) : RGB(p[0]);
    }
    RGB Texel(int x, int y, WrapMode wrap) const {
        switch (wrap) {
        case WrapMode::Repeat:
            x = ((x % w_) + w_) % w_;
            y = ((y % h_) + h_) % h_;
            break;
        case WrapMode::Clamp:
            x = std::clamp(x, 0, w_ - 1);
            y = std::clamp(y, 0, h_ - 1);
            break;
        case WrapMode::Black:
            if (x < 0 || y < 0 || x >= w_ || y >= h_) return RGB(0.f);
        }
        return GetRGB(x, y);
    }
    // Bilinear interpolation at continuous pixel coordinates (texel centres at +0.5).
    RGB Bilerp(float x, float y, WrapMode wrap) const {
        x -= 0.5f;
        y -= 0.5f;
        int x0 = int(std::floor(x)), y0 = int(std::floor(y));
        float fx = x - x0, fy = y - y0;
        return (1 - fx) * (1 - fy) * Texel(x0, y0, wrap) + fx * (1 - fy) * Texel(x0 + 1, y0, wrap) +
               (1 - fx) * fy * Texel(x0, y0 + 1, wrap) + fx * fy * Texel(x0 + 1, y0 + 1, wrap);
    }

  private:
    int w_, h_, c_;
    std::vector<float> data_;
};

// Reads an image and converts it to linear values: 8-bit files decode with `encoding`
// (sRGB or gamma), float files are taken as stored. Throws UserError naming the file.
std::shared_ptr<const Image> ReadImageCached(const std::string &path, ColorEncoding encoding,
                                             float gamma = 2.2f);

// Writes a float image (row-major, interleaved channels) through WriteImageFile, atomically
// (temporary file + rename), creating missing directories. Stores the file type the name's
// extension asks for (8-bit formats get the values clamped to [0,1], unencoded), no DateTime
// stamp (so the same data gives the same bytes), named channels when `channelNames` is given and
// the mmPerTexel attribute when positive. Throws UserError naming the file.
void WriteFloatImage(const std::string &path, int width, int height, int channels, const float *pixels,
                     const std::vector<std::string> &channelNames = {}, float mmPerTexel = 0);

}  // namespace bendrt
