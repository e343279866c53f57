// The hair BSDF (pbrt-v4's HairBxDF): without absorption a fibre neither gains nor loses light
// (white furnace, by f over the sphere and by its own samples, over random offsets h and
// directions), and absorption darkens it; through `curves` a hair material renders.
#include <gtest/gtest.h>

#include "materials/bxdfs/hair_bxdf.h"
#include "core/rng.h"
#include "core/sampling.h"
#include "tests/test_util.h"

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
                HairBxDF hair(h, 1.55f, RGB(0.f), beta_m, beta_n, 0.f);
                Vector3f wo = SampleUniformSphere({rng.Uniform(), rng.Uniform()});
                Vector3f wi = SampleUniformSphere({rng.Uniform(), rng.Uniform()});
                byF += hair.f(wo, wi).g * std::abs(wi.z) / UniformSpherePDF();
                auto s = hair.Sample_f(wo, rng.Uniform(), {rng.Uniform(), rng.Uniform()});
                if (s && s->pdf > 0) bySamples += s->f.g * std::abs(s->wi.z) / s->pdf;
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
        HairBxDF hair(-1 + 2 * rng.Uniform(), 1.55f, sigma, 0.3f, 0.3f, 2.f);
        Vector3f wo = SampleUniformSphere({rng.Uniform(), rng.Uniform()});
        auto s = hair.Sample_f(wo, rng.Uniform(), {rng.Uniform(), rng.Uniform()});
        if (s && s->pdf > 0) sum += s->f * (std::abs(s->wi.z) / s->pdf);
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
Shape "curves" "point3 P" [-1 -0.3 0  -0.3 0.3 0  0.3 -0.3 0  1 0.3 0] "float width" 0.08 "string type" "cylinder"
)");
    EXPECT_EQ(img.stats.nonFiniteSamples, 0u);
    double sum = 0;
    for (const RGB &c : img.pixels) sum += c.g;
    EXPECT_GT(sum, 0.5);
    EXPECT_NEAR(img.Mean(0, 0, 4, 4).g, 0, 1e-6);  // away from the fibre: black background
}

}  // namespace
}  // namespace bendrt
