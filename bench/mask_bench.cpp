// Masks from strokes (thesis Ch. 3; thesis: 8-12 min per material, 7 of them optical flow):
//   BM_FlowAccuracy/<method>  optical flow between two lattice cells of a matgen mesh, one warped
//                             by a known smooth deformation; counter epe = mean end-point error
//                             (texels) over the cell's interior — how we chose the flow method
//   BM_StrokeMask/<method>/N  the whole method on an N x N matgen mesh with its strokes, per-stage
//                             seconds as counters (target: pushpins <= 20 s at 512^2 on 2 cores)
#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>

#include <cmath>

#include "editops/masks/stroke_mask.h"
#include "materials/procedural/near_regular_pattern.h"
#include "materials/procedural/stroke_scribbles.h"
#include "renderer/edits/stroke_mask_input.h"

namespace bendrt {
namespace {

struct Generated {
    MaskMaterial material;
    StrokeLabels strokes;
    std::vector<float> truth;
};

Generated Mesh(int n) {
    MatgenOptions o;
    o.size = n;
    auto pattern = CreatePattern("mesh");
    MatgenResult r = GenerateNearRegular(*pattern, o);
    Generated g{MaskMaterialFromSvbrdf(*r.maps), {}, r.mask};
    auto rgb = DrawScribbles(r.mask, n, n, r.a1, r.a2, ScribbleOptions{});
    std::vector<float> px(rgb.begin(), rgb.end());
    g.strokes = LabelStrokes(px, n, n, 3, n, n);
    return g;
}

void BM_FlowAccuracy(benchmark::State &state) {
    const FlowMethod method = FlowMethod(state.range(0));
    state.SetLabel(FlowMethodName(method));
    const int n = 256, s = 40;
    static const Generated g = Mesh(n);
    cv::Mat L(n, n, CV_32F, const_cast<float *>(g.material.lightness.data()));
    cv::Mat a = L(cv::Rect(100, 100, s, s)).clone();
    // b(p) = a(p + d(p)): a shift plus a smooth wave, the kind of deformation a bulge makes.
    cv::Mat mx(s, s, CV_32F), my(s, s, CV_32F);
    std::vector<float> truth(size_t(s) * s * 2);
    for (int y = 0; y < s; ++y)
        for (int x = 0; x < s; ++x) {
            float dx = 2.5f + 1.5f * std::sin(2 * 3.14159f * y / s), dy = -1.5f + 1.f * std::cos(2 * 3.14159f * x / s);
            mx.at<float>(y, x) = x + dx, my.at<float>(y, x) = y + dy;
            truth[(size_t(y) * s + x) * 2] = dx, truth[(size_t(y) * s + x) * 2 + 1] = dy;
        }
    cv::Mat big = L(cv::Rect(90, 90, s + 20, s + 20)), b;
    cv::Mat mx2 = mx + 10, my2 = my + 10;
    cv::remap(big, b, mx2, my2, cv::INTER_CUBIC);
    // The flow from b to a: a(p + f(p)) = b(p) means f = d.
    auto to8 = [](const cv::Mat &m) {
        cv::Mat o;
        m.convertTo(o, CV_8U, 255.0 / 100.0);
        return std::vector<uint8_t>(o.ptr<uint8_t>(), o.ptr<uint8_t>() + o.total());
    };
    auto A8 = to8(b), B8 = to8(a);
    double epe = 0;
    for (auto _ : state) {
        auto f = OpticalFlow(A8, B8, s, method);
        epe = 0;
        int count = 0;
        for (int y = 4; y < s - 4; ++y)
            for (int x = 4; x < s - 4; ++x, ++count) {
                size_t k = (size_t(y) * s + x) * 2;
                epe += std::hypot(f[k] - truth[k], f[k + 1] - truth[k + 1]);
            }
        epe /= count;
    }
    state.counters["epe"] = epe;
}
BENCHMARK(BM_FlowAccuracy)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

void BM_StrokeMask(benchmark::State &state) {
    const StrokeMaskMethod method = StrokeMaskMethod(state.range(0));
    const int n = int(state.range(1));
    state.SetLabel(StrokeMaskMethodName(method));
    const Generated g = Mesh(n);
    std::map<std::string, double> stages;
    StrokeMaskOptions o;
    o.progress = [&](const std::string &stage, double sec, const std::string &) { stages[stage] = sec; };
    StrokeMaskResult r;
    for (auto _ : state) r = ComputeStrokeMask(method, g.material, g.strokes, o);
    for (auto &[k, v] : stages) state.counters[k + "_s"] = v;
    state.counters["IoU"] = MaskIoU(r.alpha, g.truth);
}
BENCHMARK(BM_StrokeMask)->Args({0, 512})->Args({1, 512})->Args({2, 512})->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace bendrt
