// The files of `bendrt compare`: A, B, C as EXR + PNG, |B - A| and |C - B| in false colour, the
// SSIM map, zoomed crops of a frontal and a grazing region, metrics.json and a static
// index.html that shows them side by side (no server, nothing fetched from the network).
#pragma once
#include <string>

#include "renderer/render/compare.h"

namespace bendrt {

struct CompareReportInfo {
    std::string sceneName, sceneText, edit, texture;
    std::string video;  // a turntable video to embed (copied into DIR), or ""
    int spp = 0;
};

void WriteCompareReport(const CompareResult &r, const std::string &dir, const CompareReportInfo &info);

}  // namespace bendrt
