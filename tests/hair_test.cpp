// The hair BSDF (pbrt-v4's HairBxDF): without absorption a fibre neither gains nor loses light
// (white furnace, by f over the sphere and by its own samples, over random offsets h and
// directions), and absorption darkens it; through `curve` a hair material renders, and its
// profile across the fibre under two lights is pbrt-v4's (a golden rendered by pbrt-v4 itself:
// tests/golden/make_hair_golden.sh).
#include <gtest/gtest.h>

#include "materials/bxdfs/hair_bxdf.h"
#include "core/rng.h"
#include "core/sampling.h"
#include "tests/test_util.h"

#include <fstream>
#include <sstream>

namespace bendrt {
namespace {

TEST(Hair, WhiteFurnaceConservesEnergy) {
    RNG rng(17);
    for (float beta_m : {0.2f, 0.5f, 0.8f})
        for (float beta_n : {0.2f, 0.5f, 0.8f}) {
            double byF = 0, bySamples = 0;
            const int n = 60000;
            for (int i = 0; i < n; ++i) {
                float h = -1 + 2 * rng.Uniform();
                HairBxDF hair(h, 1.55f, FromRGB(RGB(0.f)), beta_m, beta_n, 0.f);
                Vector3f wo = SampleUniformSphere({rng.Uniform(), rng.Uniform()});
                Vector3f wi = SampleUniformSphere({rng.Uniform(), rng.Uniform()});
                byF += hair.f(wo, wi)[1] * std::abs(wi.z) / UniformSpherePDF();
                auto s = hair.Sample_f(wo, rng.Uniform(), {rng.Uniform(), rng.Uniform()});
                if (s && s->pdf > 0) bySamples += s->f[1] * std::abs(s->wi.z) / s->pdf;
            }
            EXPECT_NEAR(byF / n, 1, 0.05) << "beta_m " << beta_m << " beta_n " << beta_n;
            EXPECT_NEAR(bySamples / n, 1, 0.01) << "beta_m " << beta_m << " beta_n " << beta_n;
        }
}

TEST(Hair, AbsorptionDarkensAndColours) {
    RNG rng(5);
    RGB sum(0.f);
    const RGB sigma = HairBxDF::SigmaAFromConcentration(1.3f, 0);  // brown: blue absorbed most
    const int n = 100000;
    for (int i = 0; i < n; ++i) {
        HairBxDF hair(-1 + 2 * rng.Uniform(), 1.55f, FromRGB(sigma), 0.3f, 0.3f, 2.f);
        Vector3f wo = SampleUniformSphere({rng.Uniform(), rng.Uniform()});
        auto s = hair.Sample_f(wo, rng.Uniform(), {rng.Uniform(), rng.Uniform()});
        if (s && s->pdf > 0) sum += ToRGB(s->f) * (std::abs(s->wi.z) / s->pdf);
    }
    RGB albedo = sum / float(n);
    EXPECT_LT(albedo.MaxComponent(), 0.9f);
    EXPECT_GT(albedo.r, albedo.g);
    EXPECT_GT(albedo.g, albedo.b);
    // The reflection lobe is colourless Fresnel: even black hair keeps a few percent.
    EXPECT_GT(albedo.b, 0.02f);
}

TEST(Hair, RendersOnCurves) {
    test::CaptureDiagnostics quiet;
    auto img = test::RenderSceneText(R"(LookAt 0 0 -4  0 0 0  0 1 0
Camera "perspective" "float fov" 30
Sampler "zsobol" "integer pixelsamples" 16
Film "rgb" "integer xresolution" 32 "integer yresolution" 32
WorldBegin
LightSource "distant" "point3 from" [0 2 -4] "point3 to" [0 0 0] "rgb L" [3 3 3]
Material "hair" "float eumelanin" 0.8
Shape "curve" "point3 P" [-1 -0.3 0  -0.3 0.3 0  0.3 -0.3 0  1 0.3 0] "float width" 0.08 "string type" "cylinder"
)");
    EXPECT_EQ(img.stats.nonFiniteSamples, 0u);
    double sum = 0;
    for (const RGB &c : img.pixels) sum += c.g;
    EXPECT_GT(sum, 0.5);
    EXPECT_NEAR(img.Mean(0, 0, 4, 4).g, 0, 1e-6);  // away from the fibre: black background
}

// Every h across the fibre at once: an orthographic view across a cylinder curve, lit from the
// camera's side above and from behind below (R, TT and TRT lobes), against pbrt-v4's image of
// the same scene. A fibre whose offset h (the curve's v) runs the other way gives the mirrored
// profile, off by up to 0.6 (bendrt had that until this test).
TEST(Hair, ProfileAcrossTheFibreIsPbrtV4s) {
    const std::string dir = std::string(BENDRT_SOURCE_DIR) + "/tests/golden/";
    std::ifstream scene(dir + "hair_profile.pbrt"), golden(dir + "hair_profile_pbrt.txt");
    std::stringstream text;
    text << scene.rdbuf();
    std::vector<double> want(24, -1);
    std::string line;
    while (std::getline(golden, line))
        if (!line.empty() && line[0] != '#') {
            int row;
            double v;
            std::istringstream(line) >> row >> v;
            want.at(size_t(row)) = v;
        }
    for (double v : want) ASSERT_GE(v, 0) << "tests/golden/hair_profile_pbrt.txt is incomplete";
    double asymmetry = 0;
    for (int r = 2; r <= 21; ++r) asymmetry = std::max(asymmetry, std::abs(want[size_t(r)] - want[size_t(23 - r)]));
    ASSERT_GT(asymmetry, 0.3);  // the profile tells the fibre's two sides apart
    test::CaptureDiagnostics quiet;
    auto img = test::RenderSceneText(text.str());
    ASSERT_EQ(img.width, 96);
    ASSERT_EQ(img.height, 24);
    for (int y = 0; y < 24; ++y) {
        const RGB m = img.Mean(20, y, 76, y + 1);
        const double got = 0.2126 * m.r + 0.7152 * m.g + 0.0722 * m.b;
        // 256 spp over 56 pixels: Monte Carlo noise below 1% of the peak.
        EXPECT_NEAR(got, want[size_t(y)], 0.01 + 0.03 * want[size_t(y)]) << "row " << y;
    }
}

}  // namespace
}  // namespace bendrt
