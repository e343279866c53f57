// bendrt mask METHOD MATERIAL --strokes STROKES.png -o MASK.png [--stages DIR] [--seed S]
//             [--flow deepflow|dis|farneback|dualtvl1] [--pattern auto|lightness|pca|svm|PLANE]
//             [--boundary area-share|recombined] [--truth TRUE.png]
//             [--fallback svm] [--quiet]
// A mask from a few strokes (thesis Ch. 3): METHOD pushpins (the pipeline), svm (the raw
// classification) or appprop (An & Pellacini 2008); MATERIAL an SVBRDF EXR or a .btf.
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "materials/textures/image.h"
#include "cli/commands.h"
#include "core/error.h"
#include "core/image_file.h"
#include "core/file_path.h"
#include "renderer/edits/mask_registry.h"
#include "renderer/edits/stroke_mask_input.h"

namespace bendrt {

namespace {

struct MaskArgs {
    std::string method, material, strokes, output, stages, flow = "deepflow", truth, fallback, pattern = "auto", boundary = "area-share";
    uint64_t seed = 1;
    bool quiet = false;
};

// 16-bit grey PNG (or whatever the extension names; .exr gets float), atomically.
void WriteAlpha(const std::string &path, int w, int h, const std::vector<float> &a) {
    std::string ext = std::filesystem::path(path).extension().string();
    if (ext == ".exr" || ext == ".EXR") return WriteFloatImage(path, w, h, 1, a.data(), {"A"});
    ImageFile img;
    img.width = w;
    img.height = h;
    img.channels = 1;
    img.pixels = a;
    img.stored = StoredPixels::UInt16;
    WriteImageFile(path, img);
}

// The lattice over the material's colour (sRGB, normalised to its 99th percentile): cells in
// white, vertices matched on the map green, extrapolated ones yellow, the seed red.
void WriteLatticeImage(const std::string &path, const MaskMaterial &m, const Lattice *lat) {
    const int w = m.features.Width(), h = m.features.Height(), up = std::max(1, 512 / std::max(w, h));
    std::vector<float> sorted = m.colour;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() * 99 / 100, sorted.end());
    float top = std::max(1e-6f, sorted[sorted.size() * 99 / 100]);
    cv::Mat img(h, w, CV_8UC3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c) {
                float v = std::clamp(m.colour[(size_t(y) * w + x) * 3 + c] / top, 0.f, 1.f);
                v = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1 / 2.4f) - 0.055f;
                img.at<cv::Vec3b>(y, x)[c] = uint8_t(std::lround(v * 255));
            }
    cv::resize(img, img, cv::Size(w * up, h * up), 0, 0, cv::INTER_NEAREST);
    if (lat) {
        auto pt = [&](int i, int j) { auto p = lat->At(i, j); return cv::Point2f((p.x + 0.5f) * up, (p.y + 0.5f) * up); };
        for (int j = lat->j0; j < lat->j0 + lat->nj; ++j)
            for (int i = lat->i0; i < lat->i0 + lat->ni; ++i) {
                if (i + 1 < lat->i0 + lat->ni) cv::line(img, pt(i, j), pt(i + 1, j), cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
                if (j + 1 < lat->j0 + lat->nj) cv::line(img, pt(i, j), pt(i, j + 1), cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
            }
        for (int j = lat->j0; j < lat->j0 + lat->nj; ++j)
            for (int i = lat->i0; i < lat->i0 + lat->ni; ++i) {
                cv::Scalar c = i == 0 && j == 0 ? cv::Scalar(255, 0, 0) : lat->Matched(i, j) ? cv::Scalar(0, 255, 0) : cv::Scalar(255, 255, 0);
                cv::circle(img, pt(i, j), 2 + up / 2, c, -1, cv::LINE_AA);
            }
    }
    std::vector<float> px(size_t(img.total()) * 3);
    for (size_t i = 0; i < px.size(); ++i) px[i] = img.ptr<uint8_t>()[i] / 255.f;
    WriteFloatImage(path, img.cols, img.rows, 3, px.data());
}

void WriteGrey(const std::string &path, int w, int h, std::vector<float> v, float lo, float hi) {
    for (float &x : v) x = std::clamp((x - lo) / (hi - lo), 0.f, 1.f);
    WriteAlpha(path, w, h, v);
}

int RunMask(const MaskArgs &a) {
    const MaskType *type = MaskTypeRegistry().Find(a.method);
    if (!type || !type->strokeMethod)
        throw UserError("mask: unknown method \"" + a.method + "\" (methods: " + StrokeMaskTypeList() + ")");
    const StrokeMaskMethod method = *type->strokeMethod;
    StrokeMaskOptions o;
    o.seed = a.seed;
    o.pattern = a.pattern;
    o.areaShare = a.boundary != "recombined";
    bool flowOk = false;
    for (FlowMethod f : {FlowMethod::DIS, FlowMethod::DeepFlow, FlowMethod::Farneback, FlowMethod::DualTVL1})
        if (a.flow == FlowMethodName(f)) o.tiles.flow = f, flowOk = true;
    if (!flowOk) throw UserError("mask: unknown --flow \"" + a.flow + "\" (dis, deepflow, farneback, dualtvl1)");
    std::string ext = std::filesystem::path(a.output).extension().string();
    if (ext != ".png" && ext != ".exr") throw UserError("mask: -o must name a .png (16-bit grey) or .exr (float) file");
    auto t0 = std::chrono::steady_clock::now();
    MaskMaterial m = LoadMaskMaterial(a.material);
    const int w = m.features.Width(), h = m.features.Height();
    StrokeLabels s = ReadStrokes(a.strokes, w, h);
    std::vector<float> truth;
    if (!a.truth.empty()) {
        MaskImage t = ReadMaskFile(a.truth);
        CheckMaskSize(t, w, h, a.truth);
        truth = std::move(t.alpha);
    }
    if (!a.quiet)
        std::fprintf(stderr, "bendrt mask %s: %s %dx%d (lightness of %s), %zu foreground and %zu background stroke texels\n",
                     a.method.c_str(), a.material.c_str(), w, h, m.lightnessSource.c_str(), s.foreground.size(),
                     s.background.size());
    o.progress = [&](const std::string &stage, double sec, const std::string &summary) {
        if (!a.quiet) std::fprintf(stderr, "  %-14s %7.2f s  %s\n", stage.c_str(), sec, summary.c_str());
    };
    if (method == StrokeMaskMethod::Pushpins)
        if (auto e = PatternSourceError(m, o.pattern)) throw UserError("mask: pushpins: " + *e);
    StrokeMaskResult r = ComputeStrokeMask(method, m, s, o);
    if (r.fallback && a.fallback != "svm")
        throw UserError("mask: pushpins could not build a tile mask: " + *r.fallback + "; nothing written (--fallback svm writes the SVM mask instead)");
    for (const auto &wmsg : r.warnings) Warning(wmsg);
    WriteAlpha(a.output, w, h, r.alpha);
    if (!a.stages.empty()) {
        namespace fs = std::filesystem;
        fs::create_directories(a.stages);
        auto at = [&](const char *name) { return (fs::path(a.stages) / name).string(); };
        const StrokeMaskStages &st = r.stages;
        if (!st.svmAlpha.empty()) WriteAlpha(at("svm-alpha.png"), w, h, st.svmAlpha);
        if (!st.response.empty()) WriteGrey(at("pushpin-response.png"), w, h, st.response, 0.f, 1.f);
        if (!st.combined.empty()) {
            auto [lo, hi] = std::minmax_element(st.combined.begin(), st.combined.end());
            WriteGrey(at("lattice-input.png"), w, h, st.combined, *lo, *hi);
        }
        WriteLatticeImage(at("lattice.png"), m, st.lattice ? &*st.lattice : nullptr);
        if (st.tileSize) {
            auto [lo, hi] = std::minmax_element(st.modelTile.begin(), st.modelTile.end());
            WriteGrey(at("model-tile.png"), st.tileSize, st.tileSize, st.modelTile, *lo, std::max(*hi, *lo + 1e-6f));
            WriteAlpha(at("average-tile-mask.png"), st.tileSize, st.tileSize, st.averageMask);
        }
        WriteAlpha(at("alpha.png"), w, h, r.alpha);
        if (!truth.empty()) {
            // Against the truth at 0.5: white agrees foreground, red false foreground, blue missed foreground.
            std::vector<float> e(size_t(w) * h * 3);
            for (size_t i = 0; i < truth.size(); ++i) {
                bool p = r.alpha[i] >= 0.5f, t = truth[i] >= 0.5f;
                e[3 * i] = p ? 1.f : 0.f;
                e[3 * i + 1] = p && t ? 1.f : 0.f;
                e[3 * i + 2] = t ? 1.f : 0.f;
            }
            WriteFloatImage(at("error.png"), w, h, 3, e.data());
        }
    }
    double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!a.quiet) {
        std::fprintf(stderr, "bendrt: wrote %s (%.2f s in all)", a.output.c_str(), secs);
        if (!truth.empty())
            std::fprintf(stderr, "; against %s: IoU %.4f, mean |alpha - truth| %.4f", a.truth.c_str(),
                         MaskIoU(r.alpha, truth), MaskMeanAbsoluteError(r.alpha, truth));
        std::fprintf(stderr, "\n");
    }
    return 0;
}

}  // namespace

void AddMaskCommand(CLI::App &app, int *exitCode) {
    auto a = std::make_shared<MaskArgs>();
    CLI::App *cmd = app.add_subcommand("mask", "A mask from a few foreground/background strokes (" + StrokeMaskTypeList() + ")");
    cmd->add_option("method", a->method, StrokeMaskTypeList())->required();
    cmd->add_option("material", a->material, "SVBRDF .exr or .btf")->required();
    cmd->add_option("--strokes", a->strokes, "RGB(A) image of the material's size: red = foreground, blue = background")
        ->required();
    cmd->add_option("-o,--output", a->output, "mask: .png (16-bit grey) or .exr (float)")->required();
    cmd->add_option("--stages", a->stages, "directory for the intermediate images");
    cmd->add_option("--seed", a->seed, "seed of the SVM folds and sample choice, AppProp landmarks (default 1)");
    cmd->add_option("--flow", a->flow, "optical flow of pushpins: deepflow (default), dis, farneback, dualtvl1");
    cmd->add_option("--pattern", a->pattern,
                    "the plane pushpins finds the repetition on: auto (default: the strongest periods), lightness, pca, "
                    "svm or a plane (Rd.R, Rs.G, ln1p.nu, N.X, H, Y.0, ...)");
    cmd->add_option("--boundary", a->boundary,
                    "pushpins' boundary texels: area-share (default: unmixed from R_d and R_s, Eq. 3.8) or recombined "
                    "(the tile mask's alpha, for materials whose parameters do not mix linearly with coverage)")
        ->check(CLI::IsMember({"area-share", "recombined"}));
    cmd->add_option("--truth", a->truth, "ground-truth mask: print IoU and mean |alpha - truth|");
    cmd->add_option("--fallback", a->fallback,
                    "svm: where pushpins finds no lattice, write the SVM mask with a warning (default: an error)")
        ->check(CLI::IsMember({"svm"}));
    cmd->add_flag("--quiet", a->quiet, "no progress");
    cmd->callback(GuardedCallback(exitCode, [a] { return RunMask(*a); }));
}

}  // namespace bendrt
