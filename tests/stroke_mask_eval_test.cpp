// The evaluation of the stroke-driven masks against ground truth (thesis 3.4): matgen materials
// of 512^2 with their exact masks and strokes drawn from them (never touching the other class),
// with the default bulge and fold and without. Pushpins must reach IoU >= 0.95 on mesh, knit,
// leather and tiles and beat both baselines (svm, appprop); steel, whose regions differ only in
// the anisotropy of the exponent noise, is the thesis' hard case: every method is reported, and
// pushpins falls back to the SVM mask with a warning (no repetition in R_s's lightness).
// The table these tests print is the one in the README.
#include <gtest/gtest.h>

#include <cstdio>

#include "editops/masks/stroke_mask.h"
#include "materials/procedural/near_regular_pattern.h"
#include "materials/procedural/stroke_scribbles.h"
#include "renderer/edits/stroke_mask_input.h"

namespace bendrt {
namespace {

struct Case {
    const char *pattern;
    bool deformed;
};

void PrintTo(const Case &c, std::ostream *os) { *os << c.pattern << (c.deformed ? " with bulge and fold" : " flat"); }

class StrokeMaskEvaluation : public ::testing::TestWithParam<Case> {};

TEST_P(StrokeMaskEvaluation, PushpinsBeatsTheBaselines) {
    const Case c = GetParam();
    MatgenOptions o;
    o.size = 512;
    if (!c.deformed) o.bulge = o.fold = 0;
    MatgenResult r = GenerateNearRegular(*CreatePattern(c.pattern), o);
    MaskMaterial m = MaskMaterialFromSvbrdf(*r.maps);
    auto rgb = DrawScribbles(r.mask, o.size, o.size, r.a1, r.a2, ScribbleOptions{});
    StrokeLabels s = LabelStrokes(std::vector<float>(rgb.begin(), rgb.end()), o.size, o.size, 3, o.size, o.size);
    // The strokes never touch the other class: every stroke texel's 3 x 3 neighbourhood is pure.
    for (const auto *cls : {&s.foreground, &s.background})
        for (int t : *cls)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    float a = r.mask[size_t(t + dy * o.size + dx)];
                    ASSERT_TRUE(cls == &s.foreground ? a == 1.f : a == 0.f) << "stroke texel " << t << " touches the other class";
                }
    double iou[3], mae[3];
    std::vector<std::string> warnings;
    bool fellBack = false;
    for (StrokeMaskMethod method : {StrokeMaskMethod::Svm, StrokeMaskMethod::AppProp, StrokeMaskMethod::Pushpins}) {
        StrokeMaskResult res = ComputeStrokeMask(method, m, s, StrokeMaskOptions{});
        iou[int(method)] = MaskIoU(res.alpha, r.mask);
        mae[int(method)] = MaskMeanAbsoluteError(res.alpha, r.mask);
        if (method == StrokeMaskMethod::Pushpins) {
            warnings = res.warnings;
            fellBack = res.fallback.has_value();
        }
    }
    const int P = int(StrokeMaskMethod::Pushpins), S = int(StrokeMaskMethod::Svm), A = int(StrokeMaskMethod::AppProp);
    std::printf("| %s | %s | %.4f / %.4f | %.4f / %.4f | %.4f / %.4f |\n", c.pattern, c.deformed ? "bulge + fold" : "flat",
                iou[P], mae[P], iou[S], mae[S], iou[A], mae[A]);
    if (std::string(c.pattern) == "steel") {
        ASSERT_EQ(warnings.size(), 1u);
        EXPECT_NE(warnings[0].find("no repetition"), std::string::npos) << warnings[0];
        EXPECT_TRUE(fellBack);
        EXPECT_EQ(iou[P], iou[S]);  // the fallback is the SVM mask
        return;
    }
    EXPECT_TRUE(warnings.empty()) << warnings[0];
    EXPECT_FALSE(fellBack);
    EXPECT_GE(iou[P], 0.95);
    EXPECT_GT(iou[P], iou[S]);
    EXPECT_GT(iou[P], iou[A]);
    EXPECT_LT(mae[P], mae[S]);
    EXPECT_LT(mae[P], mae[A]);
}

INSTANTIATE_TEST_SUITE_P(Matgen512, StrokeMaskEvaluation,
                         ::testing::Values(Case{"mesh", true}, Case{"mesh", false}, Case{"knit", true}, Case{"knit", false},
                                           Case{"leather", true}, Case{"leather", false}, Case{"tiles", true},
                                           Case{"tiles", false}, Case{"steel", true}),
                         [](const auto &info) { return std::string(info.param.pattern) + (info.param.deformed ? "Deformed" : "Flat"); });

}  // namespace
}  // namespace bendrt
