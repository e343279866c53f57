// Stroke masks on BTFs: matgen knit and leather (80^2, cells of 20 texels) baked to DFMF BTFs by
// bendrt btf bake, masked from the matgen strokes through the BTF path (eigen-texture
// descriptors, frontal-slice lightness, no boundary unmixing) and scored against the matgen
// mask. The baked relief shades the slopes of raised regions like the creases beside them, so
// what the BTF shows as "leather cell" is the flat top and no method reaches the SVBRDF's
// figures — the shaded-boundary case of the SVBRDF evaluation, with 6 complete cells on the
// map. Pushpins' mean error is below both baselines' (asserted); its IoU is within ~0.01 of
// the SVM's, below it (reported). The README's rows (scripts/readme-tables.sh) are checked.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "editops/masks/stroke_mask.h"
#include "renderer/edits/mask_registry.h"
#include "renderer/edits/stroke_mask_input.h"
#include "tests/mask_evaluation.h"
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
    double iou[3], mae[3];
    for (StrokeMaskMethod method : {StrokeMaskMethod::Svm, StrokeMaskMethod::AppProp, StrokeMaskMethod::Pushpins}) {
        StrokeMaskResult r = ComputeStrokeMask(method, m, s, StrokeMaskOptions{});
        if (method == StrokeMaskMethod::Pushpins) {
            EXPECT_TRUE(r.warnings.empty()) << r.warnings[0];
        }
        iou[int(method)] = MaskIoU(r.alpha, truth);
        mae[int(method)] = MaskMeanAbsoluteError(r.alpha, truth);
    }
    const int P = int(StrokeMaskMethod::Pushpins), S = int(StrokeMaskMethod::Svm), A = int(StrokeMaskMethod::AppProp);
    char row[256];
    std::snprintf(row, sizeof row, "| %s BTF 80² | %.4f / %.4f | %.4f / %.4f | %.4f / %.4f |", p.c_str(), iou[P], mae[P],
                  iou[S], mae[S], iou[A], mae[A]);
    std::printf("%s\n", row);
    if (const char *out = std::getenv("BENDRT_README_TABLE_DIR"))
        std::ofstream(std::string(out) + "/btf-" + (p == "knit" ? "0" : "1") + ".md") << row << "\n";
    EXPECT_GE(iou[P], 0.7);  // the BTF path works: a broken one (flipped rows, wrong planes) scores far lower
    EXPECT_LT(mae[P], mae[S]);
    EXPECT_LT(mae[P], mae[A]);
    // The README's row is what this measures.
    bool found = false;
    for (const auto &cells : test::ReadmeTable("mask-btf"))
        if (cells.size() == 4 && cells[0] == p + " BTF 80²") {
            found = true;
            for (int k = 0; k < 3; ++k) {
                auto [i, e] = test::IouMaePair(cells[size_t(k) + 1]);
                const int method = k == 0 ? P : k == 1 ? S : A;
                EXPECT_NEAR(i, iou[method], 3e-3) << "README: " << cells[size_t(k) + 1] << "\n  measured: " << row;
                EXPECT_NEAR(e, mae[method], 3e-3) << "README: " << cells[size_t(k) + 1] << "\n  measured: " << row;
            }
        }
    EXPECT_TRUE(found) << "README.md has no row for the " << p << " BTF: run scripts/readme-tables.sh\n  measured: " << row;
}

INSTANTIATE_TEST_SUITE_P(Baked, StrokeMaskBtf, ::testing::Values("knit", "leather"));

}  // namespace
}  // namespace bendrt
