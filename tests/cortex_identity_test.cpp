// The identity operator (thesis Ch. 5.4.1): learned on photographs, it must reproduce held-out
// ones within 2e-3 (thesis: 6.9e-3 on Lena); Lee's tight-frame reconstruction beside it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "editops/cortex/cortex_learning.h"
#include "editops/cortex/cortex_operator_file.h"
#include "editops/cortex/lee_frame.h"
#include "renderer/edits/cortex_training.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

using namespace test;

std::string Skimage(const std::string &name) {
    return std::string(BENDRT_TESTDATA_DIR) + "/python3-skimage/usr/lib/python3/dist-packages/skimage/data/" + name;
}

double MaxErrorInside(const std::vector<float> &a, const std::vector<float> &b, int n, int border) {
    double m = 0;
    for (int y = border; y < n - border; ++y)
        for (int x = border; x < n - border; ++x) m = std::max(m, double(std::abs(a[size_t(y) * n + x] - b[size_t(y) * n + x])));
    return m;
}

TEST(CortexIdentity, LearnedOperatorReproducesHeldOutPhotographs) {
    auto bank = GaborBank::Create();
    // scenes/cortex/identity.json: learned by scripts/learn-cortex-operators.sh on 16 others.
    const CortexOperatorFile id = ReadCortexOperatorFile(SourceDir() + "/scenes/cortex/identity.json");
    auto k = CortexTransfer(*bank, id.coefficients, 256, 256, GaborBank::kRetinaTexelsPerDegree);
    // Lee's tight frame (Eq. 5.13) beside it: reported, not a target (the thesis' point is that it
    // is not good enough); it must still be a frame that roughly reconstructs.
    LeeFrame lee = MakeLeeFrame(256, 256);
    std::vector<std::complex<double>> leeTransfer(lee.transfer.begin(), lee.transfer.end());
    std::printf("Lee frame: %d wavelets x translations at stride 0.5, bounds A %.4g B %.4g, epsilon (B-A)/A %.3g\n",
                lee.wavelets, lee.lower, lee.upper, (lee.upper - lee.lower) / lee.lower);
    double lo = 1e9, hi = 0, leeLo = 1e9, leeHi = 0;
    for (const char *name : {"coins.png", "rocket.jpg", "hubble_deep_field.jpg", "motorcycle_left.png", "ihc.png", "cell.png"}) {
        auto t = ReadTrainingTexture(Skimage(name), 256);
        auto g = ApplyCortexTransfer(t, 256, 256, k);
        double err = MaxErrorInside(t, g, 256, 10);
        double leeErr = MaxErrorInside(t, ApplyCortexTransfer(t, 256, 256, leeTransfer), 256, 10);
        std::printf("%s: max |T - G_I T| = %.3g, Lee's tight-frame reconstruction %.3g\n", name, err, leeErr);
        EXPECT_LE(err, 2e-3) << name;
        EXPECT_LT(leeErr, 0.5) << name;
        EXPECT_GT(leeErr, err) << name;
        lo = std::min(lo, err), hi = std::max(hi, err), leeLo = std::min(leeLo, leeErr), leeHi = std::max(leeHi, leeErr);
    }
    // The README's table of cortex figures is what this measures.
    char cell[160];
    std::snprintf(cell, sizeof cell, "%.2g – %.3g", lo, hi);
    CheckReadmeRow("cortex-measured", "1", "identity, max \\|T − G_I T\\| on 6 held-out 256² photographs, 10-texel border cut (≤ 2e-3; thesis 6.9e-3)",
                   cell, 0.25, 5e-5);
    std::snprintf(cell, sizeof cell, "%.2f – %.2f (ε = (B − A)/A = %.2g)", leeLo, leeHi, (lee.upper - lee.lower) / lee.lower);
    CheckReadmeRow("cortex-measured", "2", "Lee's tight frame (16 orientations, 3 per octave, stride 0.5, 1.5 octaves), same images",
                   cell, 0.05, 0.01);
}

}  // namespace
}  // namespace bendrt
