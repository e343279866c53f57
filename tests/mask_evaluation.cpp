#include "tests/mask_evaluation.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "core/image_file.h"
#include "editops/masks/stroke_mask.h"
#include "materials/procedural/stroke_scribbles.h"
#include "materials/svbrdf_maps.h"
#include "renderer/edits/stroke_mask_input.h"

namespace bendrt::test {

namespace {

MaskEvalCase Matgen(const char *set, const char *pattern, const char *variant, int size, MaskClaim claim,
                    void (*adjust)(MatgenOptions &) = nullptr) {
    MaskEvalCase c{set, pattern, variant, {}, false, claim};
    c.options.size = size;
    if (adjust) adjust(c.options);
    return c;
}

void Flat(MatgenOptions &o) { o.bulge = o.fold = 0; }
void TexelNoise(MatgenOptions &o) { o.texelNoise = 0.1f; }
void Shaded(MatgenOptions &o) { o.boundary = MatgenOptions::Boundary::Shaded; }
void Strong(MatgenOptions &o) { o.bulge = o.size / 16.f, o.fold = o.size / 24.f; }
void Everything(MatgenOptions &o) { TexelNoise(o), Shaded(o), Strong(o); }
void Roughness(MatgenOptions &o) { o.contrastOnly = "roughness"; }
void Specular(MatgenOptions &o) { o.contrastOnly = "specular"; }
void Height(MatgenOptions &o) { o.contrastOnly = "height"; }

}  // namespace

std::vector<MaskEvalCase> MaskEvaluationCases() {
    using C = MaskClaim;
    std::vector<MaskEvalCase> v;
    // The thesis-like set: matgen's own model (linear boundary, smooth noise), 512^2.
    for (const char *p : {"mesh", "knit", "leather", "tiles"}) {
        v.push_back(Matgen("linear", p, "bulge + fold", 512, C::Beats));
        v.push_back(Matgen("linear", p, "flat", 512, C::Beats, Flat));
    }
    v.push_back(Matgen("linear", "steel", "bulge + fold", 512, C::FallsBack));
    // Sets the pipeline was not designed on, 256^2, every pattern with a lattice.
    // Where the claim is Reported pushpins loses (the README says why): a shaded boundary breaks
    // the area-share model of its last step; there it also runs with --boundary recombined.
    for (const char *p : {"mesh", "knit", "leather", "tiles", "bricks"}) {
        v.push_back(Matgen("texel noise 0.1", p, "bulge + fold", 256, C::Beats, TexelNoise));
        v.push_back(Matgen("shaded boundary", p, "bulge + fold", 256, C::Reported, Shaded));
        MaskEvalCase recombined = Matgen("shaded boundary", p, "--boundary recombined", 256, C::Reported, Shaded);
        recombined.areaShare = false;
        v.push_back(recombined);
        v.push_back(Matgen("strong deformation", p, "bulge 16, fold 10.7", 256, C::Beats, Strong));
        v.push_back(Matgen("all three", p, "noise + shaded + strong", 256, C::Reported, Everything));
    }
    v.push_back(Matgen("one channel", "bricks", "roughness only", 256, C::Beats, Roughness));
    v.push_back(Matgen("one channel", "bricks", "specular only", 256, C::Beats, Specular));
    v.push_back(Matgen("one channel", "bricks", "height only", 256, C::Beats, Height));
    v.push_back(Matgen("one channel", "tiles", "height only", 256, C::Beats, Height));
    v.push_back(Matgen("one channel", "mesh", "roughness only", 256, C::Beats, Roughness));
    v.push_back(Matgen("one channel", "leather", "specular only", 256, C::Beats, Specular));
    MaskEvalCase photo{"photograph", "skimage brick", "512², R_d only", {}, true, C::Reported};
    v.push_back(photo);
    return v;
}

std::string CaseLabel(const MaskEvalCase &c) { return c.set + " / " + c.pattern + " / " + c.variant; }

std::string BrickPhotoPath() {
    return std::string(BENDRT_TESTDATA_DIR) + "/python3-skimage/usr/lib/python3/dist-packages/skimage/data/brick.png";
}

// Bricks are the dark regions between the bright mortar joints. The joints are thin bright
// ridges: the white top-hat of the photograph with an ellipse wider than a joint and narrower
// than a brick (15 texels) keeps them and removes the shading of the wall; Otsu's threshold
// on it separates them; a 3 x 3 closing joins their breaks, and joint fragments under 40 texels
// are dropped (grain inside a brick). The bricks are the rest, opened by 3 x 3, with pieces
// under 80 texels given to the mortar. Checked by eye: docs/images/brick-truth.png
// (scripts/readme-tables.sh writes it).
std::vector<float> BrickPhotoTruth(const std::vector<float> &linear, int w, int h) {
    cv::Mat grey(h, w, CV_32F, const_cast<float *>(linear.data())), g8, top, joints;
    cv::Mat srgb = grey.clone();
    for (int i = 0; i < w * h; ++i) {
        float v = srgb.ptr<float>()[i];
        srgb.ptr<float>()[i] = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1 / 2.4f) - 0.055f;
    }
    srgb.convertTo(g8, CV_8U, 255);
    cv::GaussianBlur(g8, g8, cv::Size(3, 3), 0.8);
    cv::morphologyEx(g8, top, cv::MORPH_TOPHAT, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(15, 15)));
    cv::threshold(top, joints, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
    cv::morphologyEx(joints, joints, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
    auto dropSmall = [](cv::Mat &bin, int minArea) {
        cv::Mat labels, stats, centroids;
        int n = cv::connectedComponentsWithStats(bin, labels, stats, centroids, 8);
        for (int y = 0; y < bin.rows; ++y)
            for (int x = 0; x < bin.cols; ++x) {
                int l = labels.at<int>(y, x);
                if (l > 0 && l < n && stats.at<int>(l, cv::CC_STAT_AREA) < minArea) bin.at<uint8_t>(y, x) = 0;
            }
    };
    dropSmall(joints, 40);
    cv::Mat bricks = 255 - joints;
    cv::morphologyEx(bricks, bricks, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(3, 3)));
    dropSmall(bricks, 80);
    std::vector<float> t(size_t(w) * h);
    for (int i = 0; i < w * h; ++i) t[i] = bricks.ptr<uint8_t>()[i] ? 1.f : 0.f;
    return t;
}

SvbrdfMaps BrickPhotoSvbrdf() {
    ImageFile img = ReadImageFileAs(BrickPhotoPath(), "the skimage brick photograph");
    const int w = img.width, h = img.height;
    std::vector<float> grey(size_t(w) * h);
    for (size_t i = 0; i < grey.size(); ++i) {
        float v = img.pixels[i * img.channels];  // 8-bit sRGB code values on [0, 1]
        grey[i] = v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
    }
    TextureStack s(w, h, 0.1f);
    for (const char *p : {"Rd.R", "Rd.G", "Rd.B"}) {
        std::vector<float> rd = grey;
        for (float &x : rd) x *= 0.8f;
        s.AddPlane(p, std::move(rd));
    }
    for (const char *p : {"Rs.R", "Rs.G", "Rs.B"}) s.AddPlane(p, std::vector<float>(grey.size(), 0.04f));
    for (const char *p : {"nu", "nv"}) s.AddPlane(p, std::vector<float>(grey.size(), 20.f));
    return SvbrdfMaps(std::move(s));
}

MaskEvalMaterial MakeEvalMaterial(const MaskEvalCase &c) {
    MaskEvalMaterial r;
    int w = 0, h = 0;
    Vector2f a1, a2;
    if (c.photo) {
        SvbrdfMaps maps = BrickPhotoSvbrdf();
        w = maps.Stack().Width(), h = maps.Stack().Height();
        auto rd = maps.Stack().Plane(maps.Stack().FindPlane("Rd.R"));
        std::vector<float> grey(rd.begin(), rd.end());
        for (float &x : grey) x /= 0.8f;
        r.truth = BrickPhotoTruth(grey, w, h);
        r.material = MaskMaterialFromSvbrdf(maps);
        a1 = Vector2f(34, 0), a2 = Vector2f(0, 60);  // a brick's width and height near the centre, by eye
    } else {
        MatgenResult g = GenerateNearRegular(*CreatePattern(c.pattern), c.options);
        w = h = c.options.size;
        r.truth = g.mask;
        r.material = MaskMaterialFromSvbrdf(*g.maps);
        a1 = g.a1, a2 = g.a2;
    }
    auto rgb = DrawScribbles(r.truth, w, h, a1, a2, ScribbleOptions{});
    r.strokes = LabelStrokes(std::vector<float>(rgb.begin(), rgb.end()), w, h, 3, w, h);
    return r;
}

MaskEvalRow EvaluateMasks(const MaskEvalMaterial &m, bool areaShare) {
    MaskEvalRow row;
    StrokeMaskOptions o;
    o.areaShare = areaShare;
    for (StrokeMaskMethod method : {StrokeMaskMethod::Svm, StrokeMaskMethod::AppProp, StrokeMaskMethod::Pushpins}) {
        StrokeMaskResult res = ComputeStrokeMask(method, m.material, m.strokes, o);
        row.iou[int(method)] = MaskIoU(res.alpha, m.truth);
        row.mae[int(method)] = MaskMeanAbsoluteError(res.alpha, m.truth);
        if (method == StrokeMaskMethod::Pushpins) {
            row.fellBack = res.fallback.has_value();
            row.patternPlane = res.stages.patternPlane;
        }
    }
    return row;
}

std::string MarkdownRow(const MaskEvalCase &c, const MaskEvalRow &r) {
    const int P = int(StrokeMaskMethod::Pushpins), S = int(StrokeMaskMethod::Svm), A = int(StrokeMaskMethod::AppProp);
    char buf[512];
    std::snprintf(buf, sizeof buf, "| %s | %s | %s | %.4f / %.4f | %s | %.4f / %.4f | %.4f / %.4f |", c.set.c_str(),
                  c.pattern.c_str(), c.variant.c_str(), r.iou[P], r.mae[P], r.fellBack ? "(SVM fallback)" : r.patternPlane.c_str(),
                  r.iou[S], r.mae[S], r.iou[A], r.mae[A]);
    return buf;
}

std::pair<double, double> IouMaePair(const std::string &cell) {
    double a = -1, b = -1;
    std::sscanf(cell.c_str(), "%lf / %lf", &a, &b);
    return {a, b};
}

}  // namespace bendrt::test
