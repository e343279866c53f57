// The four operators of thesis Ch. 5.4 learned from examples and judged on held-out data:
// edge against the mean example edit and the sign-inverted Laplacian (Fig. 5.8), bandpass
// against `bend`, spotlight against the true slice of a held-out baked BTF; and the CLI.
#include <gtest/gtest.h>

#include <map>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

#include "editops/cortex/cortex_learning.h"
#include "editops/cortex/cortex_operator_file.h"
#include "editops/cortex/edge_enhancement.h"
#include "materials/btf/ubo2014_file.h"
#include "renderer/edits/cortex_training.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

using namespace test;

std::string Skimage(const std::string &name) {
    return std::string(BENDRT_TESTDATA_DIR) + "/python3-skimage/usr/lib/python3/dist-packages/skimage/data/" + name;
}

std::vector<std::string> Images(std::initializer_list<const char *> names) {
    std::vector<std::string> v;
    for (const char *n : names) v.push_back(Skimage(n));
    return v;
}

const std::vector<std::string> &Train() {
    static const auto v = Images({"astronaut.png", "brick.png", "camera.png", "chelsea.png", "coffee.png", "grass.png",
                                  "gravel.png", "moon.png"});
    return v;
}
const std::vector<std::string> &HeldOut() {
    static const auto v = Images({"coins.png", "rocket.jpg", "motorcycle_left.png"});
    return v;
}

double Rms(const std::vector<float> &a, const std::vector<float> &b) {
    double s = 0;
    for (size_t i = 0; i < a.size(); ++i) s += double(a[i] - b[i]) * (a[i] - b[i]);
    return std::sqrt(s / a.size());
}

double Correlation(const std::vector<double> &a, const std::vector<double> &b) {
    double ma = 0, mb = 0, sab = 0, saa = 0, sbb = 0;
    for (size_t i = 0; i < a.size(); ++i) ma += a[i] / a.size(), mb += b[i] / b.size();
    for (size_t i = 0; i < a.size(); ++i) sab += (a[i] - ma) * (b[i] - mb), saa += (a[i] - ma) * (a[i] - ma), sbb += (b[i] - mb) * (b[i] - mb);
    return sab / std::sqrt(saa * sbb);
}

std::vector<double> Crop(const std::vector<float> &img, int n, int r) {
    std::vector<double> out;
    for (int y = n / 2 - r; y <= n / 2 + r; ++y)
        for (int x = n / 2 - r; x <= n / 2 + r; ++x) out.push_back(img[size_t(y) * n + x]);
    return out;
}

// Limits about 25 % above what is measured on this build (the printed figures): the edge
// operator on held-out images (0.345-0.429 of doing nothing), and the learned spotlight on the
// held-out leather relative to the identity baseline (0.33-0.37).
constexpr double kEdgeHeldOutLimit = 0.5, kSpotlightLimit = 0.46;

TEST(CortexOperators, EdgeKernelIsTheMeanEnhancementASignInvertedLaplacian) {
    const int n = 128;
    auto bank = GaborBank::Create();
    auto set = ImageTrainingSet(Train(), n, [](std::vector<float> &p, int size, int i) {
        ApplyEdgeEnhancement(p, size, size, EdgeEnhancementTransfer(DrawEdgeEnhancement(1, i), size, size));
    });
    CortexLearned g = LearnCortexOperator(*bank, set);
    std::vector<double> diff = g.coefficients;
    const auto &id = g.identityCoefficients;
    for (size_t i = 0; i < diff.size(); ++i) diff[i] -= id[i];
    auto learned = CortexKernelImage(CortexTransfer(*bank, diff, n, n, set.texelsPerDegree), n, n);
    std::vector<float> mean(size_t(n) * n, 0.f);
    mean[size_t(n / 2) * n + n / 2] = 1;
    ApplyEdgeEnhancement(mean, n, n, MeanEdgeEnhancementTransfer(1, int(set.pairs.size()), n, n));
    mean[size_t(n / 2) * n + n / 2] -= 1;
    const double vsMean = Correlation(Crop(learned, n, 3), Crop(mean, n, 3));
    const double vsLaplacian = Correlation(Crop(learned, n, 1), {-1, -1, -1, -1, 8, -1, -1, -1, -1});
    std::printf("edge: (G - G_I) delta vs mean example edit r = %.3f, vs sign-inverted Laplacian with diagonals r = %.3f, "
                "training residual %.3g of the edit\n", vsMean, vsLaplacian, g.editResidual);
    EXPECT_GT(vsMean, 0.95);
    EXPECT_GT(vsLaplacian, 0.7);
    char cell[160];
    std::snprintf(cell, sizeof cell, "r = %.3f / %.3f", vsMean, vsLaplacian);
    CheckReadmeRow("cortex-measured", "3",
                   "edge: (G − G_I)δ vs the mean example edit / vs the sign-inverted Laplacian with diagonals (8 photographs, 128²)",
                   cell, 0, 0.01);
    double lo = 1e9, hi = 0;
    // Held out: G reproduces a new random edge enhancement's average effect better than doing nothing.
    for (const auto &path : HeldOut()) {
        auto t = ReadTrainingTexture(path, n);
        auto want = t;
        ApplyEdgeEnhancement(want, n, n, MeanEdgeEnhancementTransfer(1, int(set.pairs.size()), n, n));
        auto got = ApplyCortexTransfer(t, n, n, CortexTransfer(*bank, g.coefficients, n, n, set.texelsPerDegree));
        const double rel = Rms(got, want) / Rms(t, want);
        std::printf("edge on %s: |G T - mean edit T| / |mean edit T - T| = %.3f\n", path.c_str(), rel);
        EXPECT_LT(rel, kEdgeHeldOutLimit) << path;
        lo = std::min(lo, rel), hi = std::max(hi, rel);
    }
    std::snprintf(cell, sizeof cell, "%.2f – %.2f", lo, hi);
    CheckReadmeRow("cortex-measured", "4", "edge on 3 held-out photographs: \\|G T − mean edit T\\| / \\|mean edit T − T\\|", cell, 0.05,
                   0.01);
}

TEST(CortexOperators, BandpassLearnsBendOnHeldOutTextures) {
    const int n = 128;
    auto bank = GaborBank::Create();
    // Limits about 25 % above what is measured (worst held-out image): roughen 0.277, undulate 0.065.
    const std::map<std::string, double> limit = {{"roughen", 0.35}, {"undulate", 0.085}};
    std::string cell;
    for (const char *band : {"roughen", "undulate"}) {
        const std::string params = std::string("\"string band\" \"") + band + "\" \"float gain\" 2";
        TextureEdit bend = OperatorEdit("bend", params);
        CortexLearned g = LearnCortexOperator(*bank, ImageTrainingSet(Train(), n, bend));
        auto k = CortexTransfer(*bank, g.coefficients, n, n, GaborBank::kRetinaTexelsPerDegree);
        double worst = 0, best = 1e9;
        for (const auto &path : HeldOut()) {
            auto t = ReadTrainingTexture(path, n);
            auto want = t;
            bend(want, n, 0);
            const double rel = Rms(ApplyCortexTransfer(t, n, n, k), want) / Rms(t, want);
            std::printf("bandpass %s gain 2 on %s: |G T - bend T| / |bend T - T| = %.3f\n", band, path.c_str(), rel);
            worst = std::max(worst, rel);
            best = std::min(best, rel);
        }
        EXPECT_LT(worst, limit.at(band)) << band;
        char part[64];
        std::snprintf(part, sizeof part, "%s%s %.2f – %.2f", cell.empty() ? "" : ", ", band, best, worst);
        cell += part;
    }
    CheckReadmeRow("cortex-measured", "5", "bandpass: \\|G T − bend T\\| / \\|bend T − T\\| on 3 held-out textures, gain 2 (retina sampling)",
                   cell, 0.05, 0.01);
}

// Leathers of four matgen seeds baked to 64² BTFs: three to learn from, one held out. Seed 1 is
// the build's scenes/assets/leather.btf (the same matgen and bake settings).
class CortexSpotlight : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new std::string(TempDir("cortex_spotlight"));
        // The three bakes run concurrently in one shell (RunBendrt is not for concurrent use).
        const std::string bin = std::string("'") + BENDRT_BINARY + "'";
        std::string cmd = "(";
        for (int seed = 2; seed <= 4; ++seed) {
            const std::string base = "'" + *dir_ + "/leather" + std::to_string(seed);
            cmd += "(" + bin + " matgen leather --quiet --size 256 --seed " + std::to_string(seed) + " -o " + base + ".exr' && " +
                   bin + " btf bake " + base + ".exr' -o " + base + ".btf' --size 64 --components 40,16,16 --quiet) & ";
        }
        cmd += "wait) >/dev/null 2>&1";
        EXPECT_EQ(std::system(cmd.c_str()), 0);
    }
    void SetUp() override {
        for (int seed = 2; seed <= 4; ++seed) ASSERT_TRUE(std::filesystem::exists(Btf(seed))) << Btf(seed);
    }
    static std::string Btf(int seed) {
        return seed == 1 ? Asset("leather.btf") : *dir_ + "/leather" + std::to_string(seed) + ".btf";
    }
    static std::string *dir_;
};
std::string *CortexSpotlight::dir_ = nullptr;

TEST_F(CortexSpotlight, MovesTheLightOnAHeldOutBtfBetterThanTheIdentity) {
    auto bank = GaborBank::Create();
    double below[2] = {1e9, -1e9}, editBelow[2] = {1e9, -1e9};  // min, max % below the baseline
    for (double degrees : {15.0, -15.0}) {
        CortexTrainingSet train = SpotlightTrainingSet({Btf(1), Btf(2), Btf(3)}, degrees);
        CortexLearned g = LearnCortexOperator(*bank, train);
        CortexTrainingSet held = SpotlightTrainingSet({Btf(4)}, degrees);
        const auto &p = held.pairs[0];
        auto k = CortexTransfer(*bank, g.coefficients, held.rows, held.cols, held.texelsPerDegree);
        const double baseline = Rms(p.source, p.target), err = Rms(ApplyCortexTransfer(p.source, held.rows, held.cols, k), p.target);
        EXPECT_LE(err, kSpotlightLimit * baseline) << degrees;
        // The Edit's form, x + (G − G_I)x with the identity learned alongside, does as well.
        std::vector<double> diff = g.coefficients;
        for (size_t i = 0; i < diff.size(); ++i) diff[i] -= g.identityCoefficients[i];
        auto d = ApplyCortexTransfer(p.source, held.rows, held.cols, CortexTransfer(*bank, diff, held.rows, held.cols, held.texelsPerDegree));
        std::vector<float> edit(p.source.size());
        for (size_t i = 0; i < edit.size(); ++i) edit[i] = p.source[i] + d[i];  // d = (G − G_I) x
        const double editErr = Rms(edit, p.target);
        std::printf("spotlight %+g deg on a held-out leather: |G T0 - T%+g| = %.4f, as the Edit |T0 + (G - G_I)T0 - T%+g| = "
                    "%.4f, identity baseline %.4f (%.0f%% / %.0f%% below)\n",
                    degrees, degrees, err, degrees, editErr, baseline, 100 * (1 - err / baseline), 100 * (1 - editErr / baseline));
        EXPECT_LE(editErr, kSpotlightLimit * baseline) << degrees;
        const double b = 100 * (1 - err / baseline), e = 100 * (1 - editErr / baseline);
        below[0] = std::min(below[0], b), below[1] = std::max(below[1], b);
        editBelow[0] = std::min(editBelow[0], e), editBelow[1] = std::max(editBelow[1], e);
    }
    char cell[160];
    std::snprintf(cell, sizeof cell, "%.0f – %.0f %% / %.0f – %.0f %% below", below[0], below[1], editBelow[0], editBelow[1]);
    CheckReadmeRow("cortex-measured", "6",
                   "spotlight ±15° on a held-out baked leather: error vs the identity baseline (≥ 30 % below), G and the Edit x + (G − G_I)x",
                   cell, 0, 1.5);
}

TEST(CortexCli, LearnBankEditAndErrors) {
    const std::string dir = TempDir("cortex_cli");
    auto r = RunBendrt("cortex learn identity --quiet --size 64 -o " + dir + "/id.json --kernel " + dir + "/k.png --train " +
                       Train()[0] + " " + Train()[1]);
    ASSERT_EQ(r.exitCode, 0) << (r.out + r.err);
    EXPECT_NE((r.out + r.err).find("identity operator, svd fit over 2 pairs"), std::string::npos) << (r.out + r.err);
    EXPECT_TRUE(std::filesystem::exists(dir + "/k.png"));
    auto op = ReadCortexOperatorFile(dir + "/id.json");
    EXPECT_EQ(op.operatorName, "identity");
    EXPECT_EQ(op.training["pairs"], 2);
    r = RunBendrt("cortex bank -o " + dir + "/bank.png");
    ASSERT_EQ(r.exitCode, 0) << (r.out + r.err);
    EXPECT_NE((r.out + r.err).find("| all | | 100 | 100 | 517 |"), std::string::npos) << (r.out + r.err);
    EXPECT_TRUE(std::filesystem::exists(dir + "/bank.png"));
    // Edit an image with the operator file.
    std::vector<float> px(64 * 64 * 3, 0.25f);
    WriteImagePixels(dir + "/in.exr", 64, 64, 3, px);
    r = RunBendrt("edit " + dir + "/in.exr " + dir + "/out.exr cortex '\"string operator\" \"" + dir + "/id.json\"' --explain");
    ASSERT_EQ(r.exitCode, 0) << (r.out + r.err);
    EXPECT_NE((r.out + r.err).find("cortex operator: identity"), std::string::npos) << (r.out + r.err);
    // Errors: one line, non-zero exit, no output file.
    for (const auto &[args, want] : std::vector<std::pair<std::string, std::string>>{
             {"cortex learn sharpen -o " + dir + "/x.json --train " + Train()[0], "operator \"sharpen\" unknown"},
             {"cortex learn identity -o " + dir + "/x.json", "--train"},
             {"cortex learn spotlight -o " + dir + "/x.json --btf " + dir + "/nothere.btf --degrees 15", "nothere.btf"},
             {"cortex learn identity -o " + dir + "/x.json --train " + dir + "/in.exr", "smaller than the 256x256"},
             {"cortex learn bandpass -o " + dir + "/x.json --train " + Train()[0], "--bend"},
         }) {
        r = RunBendrt(args);
        EXPECT_NE(r.exitCode, 0) << args;
        EXPECT_NE((r.out + r.err).find(want), std::string::npos) << args << "\n" << (r.out + r.err);
        EXPECT_FALSE(std::filesystem::exists(dir + "/x.json")) << args;
    }
}

}  // namespace
}  // namespace bendrt

namespace bendrt {
namespace {

// btf slice --light-dir/--view-dir at a measured pair's directions equals --light/--view.
TEST(CortexCli, SliceAtMeasuredDirectionsEqualsTheMeasuredSlice) {
    const std::string dir = TempDir("cortex_slice"), btf = Asset("leather.btf");
    BtfFile file = ReadBtfFile(btf);
    const int l = 37, v = 5;
    auto deg = [](float a) { return std::to_string(a * 180 / std::numbers::pi); };
    auto r = RunBendrt("btf slice " + btf + " --light " + std::to_string(l) + " --view " + std::to_string(v) + " -o " + dir + "/a.exr");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    r = RunBendrt("btf slice " + btf + " --light-dir " + deg(file.lights[l].theta) + " " + deg(file.lights[l].phi) +
                  " --view-dir " + deg(file.views[v].theta) + " " + deg(file.views[v].phi) + " -o " + dir + "/b.exr");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto a = ReadImagePixels(dir + "/a.exr"), b = ReadImagePixels(dir + "/b.exr");
    ASSERT_EQ(a.size(), b.size());
    for (size_t i = 0; i < a.size(); ++i) ASSERT_NEAR(a[i], b[i], 2e-3 * (1 + std::abs(a[i]))) << i;
    r = RunBendrt("btf slice " + btf + " --light 1 --view-dir 0 0 -o " + dir + "/c.exr");
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("give either --light L --view V"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace bendrt
