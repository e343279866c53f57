// Stroke masks on BTFs: matgen knit and leather (80^2, cells of 20 texels) baked to DFMF BTFs by
// bendrt btf bake, masked from the matgen strokes through the BTF path (eigen-texture
// descriptors, frontal-slice lightness, no boundary unmixing) and scored against the matgen
// mask. The baked relief shades the slopes of raised regions like the creases beside them, so
// what the BTF shows as "leather cell" is the flat top and no method reaches the SVBRDF's
// figures; on the knit pushpins still improves on the SVM. The printed rows are the README's.
#include <gtest/gtest.h>

#include <cstdio>

#include "editops/masks/stroke_mask.h"
#include "renderer/edits/mask_registry.h"
#include "renderer/edits/stroke_mask_input.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

class StrokeMaskBtf : public ::testing::TestWithParam<const char *> {};

TEST_P(StrokeMaskBtf, BakedMaterialAgainstTheMatgenMask) {
    const std::string p = GetParam(), dir = test::TempDir(std::string("mask-btf-") + GetParam());
    const std::string lattice = p == "knit" ? "20 0 0 28" : "20 0 6 22";
    auto g = test::RunBendrt("matgen " + p + " --size 80 --lattice " + lattice + " -o " + dir + "/m.exr --quiet");
    ASSERT_EQ(g.exitCode, 0) << g.err;
    auto b = test::RunBendrt("btf bake " + dir + "/m.exr -o " + dir + "/m.btf --size 80 --components 20,8,8 --quiet");
    ASSERT_EQ(b.exitCode, 0) << b.err;
    MaskMaterial m = LoadMaskMaterial(dir + "/m.btf");
    EXPECT_EQ(m.features.NumPlanes(), 10);
    EXPECT_TRUE(m.areaMixture.empty());
    StrokeLabels s = ReadStrokes(dir + "/m.strokes.png", 80, 80);
    std::vector<float> truth = ReadMaskFile(dir + "/m.mask.png").alpha;
    double iou[3];
    for (StrokeMaskMethod method : {StrokeMaskMethod::Svm, StrokeMaskMethod::AppProp, StrokeMaskMethod::Pushpins}) {
        StrokeMaskResult r = ComputeStrokeMask(method, m, s, StrokeMaskOptions{});
        if (method == StrokeMaskMethod::Pushpins) {
            EXPECT_TRUE(r.warnings.empty()) << r.warnings[0];
        }
        iou[int(method)] = MaskIoU(r.alpha, truth);
    }
    const int P = int(StrokeMaskMethod::Pushpins), S = int(StrokeMaskMethod::Svm), A = int(StrokeMaskMethod::AppProp);
    std::printf("| %s BTF 80² | %.4f | %.4f | %.4f |\n", p.c_str(), iou[P], iou[S], iou[A]);
    EXPECT_GE(iou[P], 0.7);  // the BTF path works: a broken one (flipped rows, wrong planes) scores far lower
    if (p == "knit") {
        EXPECT_GT(iou[P], iou[S]);
    }
}

INSTANTIATE_TEST_SUITE_P(Baked, StrokeMaskBtf, ::testing::Values("knit", "leather"));

}  // namespace
}  // namespace bendrt
