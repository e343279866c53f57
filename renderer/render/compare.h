// Material space vs image space (thesis Ch. 4.3.2, Fig. 4.12): the scene rendered unedited (A),
// with the edit applied to the material at load time (B), and A edited in image space (C) by the
// same operator — its band in cycles/mm becomes cycles/pixel through the texture's projected
// footprint (the median G-buffer footprint.mm over the pixels that show the texture), applied to
// the image's luminance and composited back only where the texture is seen (material ids).
// Metrics: SSIM and PSNR of C against B over the texture's pixels, over its frontal pixels
// (|n·v| > 0.9) and its grazing ones (|n·v| < 0.5), on the displayed image (sRGB-encoded
// luminance of the clamped linear RGB, 0..255; SSIM by OpenCV's quality module).
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "renderer/film/film.h"
#include "renderer/render/gbuffer.h"
#include "renderer/scene/scene_description.h"

namespace bendrt {

struct CompareOptions {
    std::string texture;   // the Texture directive's name
    std::string edit;      // "OPERATOR PARAMS" in scene syntax
    RenderOptions render;
};

struct RegionMetrics {
    size_t pixels = 0;
    double ssim = 0;                // mean of the SSIM map over the region
    std::optional<double> psnr;     // dB; nullopt when C equals B there
};

struct CompareResult {
    std::unique_ptr<Film> a, b;     // unedited, edited in material space
    std::vector<RGB> c;             // A edited in image space, over a's bounds
    GBuffer gbuffer;                // of A
    std::vector<uint8_t> textureMask;  // 1 where the texture is seen
    double mmPerPixel = 0;          // the median footprint
    std::string imageEdit;          // the parameters the image-space edit ran with
    std::string operatorName;
    int spp = 0;
    RegionMetrics all, frontal, grazing;
    std::vector<float> ssimMap;     // per pixel, over a's bounds
};

// Throws UserError: unknown or unmeasured texture, a texture not in view, edit errors at
// "<--edit>:1:col" exactly as the same Edit in a scene file reports them.
CompareResult RunComparison(const SceneDescription &desc, const CompareOptions &options);

// The sRGB-encoded luminance (0..255) of a linear RGB value, as the metrics see it.
float DisplayLuminance(const RGB &c);

}  // namespace bendrt
