// Subsurface scattering: the spline machinery against closed forms, the beam-diffusion table's
// effective albedo against the classical dipole (an independent model) and energy conservation,
// and the rendered BSSRDF against brute-force volumetric transport through the same medium
// behind the same dielectric boundary (volpath's media): the tabulated model is an approximation,
// so the comparison states its measured error.
#include <gtest/gtest.h>

#include <cmath>

#include "core/catmull_rom.h"
#include "core/rng.h"
#include "materials/bssrdf/beam_diffusion.h"
#include "materials/bssrdf/tabulated_bssrdf.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

std::vector<float> Nodes() {  // non-uniform nodes on [0, 1]
    std::vector<float> x;
    for (int i = 0; i <= 20; ++i) x.push_back(std::pow(float(i) / 20, 1.5f));
    return x;
}

TEST(CatmullRom, WeightsAndIntegralAreExactForLinearFunctions) {
    const std::vector<float> x = Nodes();
    auto f = [](float t) { return 2 - 3 * t; };
    std::vector<float> fx;
    for (float t : x) fx.push_back(f(t));
    RNG rng(3);
    for (int i = 0; i < 100; ++i) {
        const float t = rng.Uniform();
        int offset;
        float w[4];
        ASSERT_TRUE(CatmullRomWeights(x, t, &offset, w));
        float v = 0;
        for (int k = 0; k < 4; ++k)
            if (w[k] != 0) v += w[k] * fx[size_t(offset + k)];
        EXPECT_NEAR(v, f(t), 1e-5f) << t;
    }
    int offset;
    float w[4];
    EXPECT_FALSE(CatmullRomWeights(x, 1.5f, &offset, w));
    std::vector<float> cdf(x.size());
    EXPECT_NEAR(IntegrateCatmullRom(x, fx, cdf), 0.5f, 1e-5f);  // integral of 2 - 3t over [0, 1]
    EXPECT_NEAR(cdf[10], 2 * x[10] - 1.5f * x[10] * x[10], 1e-5f);
}

TEST(CatmullRom, InversionAndSamplingFollowTheSpline) {
    const std::vector<float> x = Nodes();
    // Inverting the monotone g(t) = t^3 + t.
    std::vector<float> g;
    for (float t : x) g.push_back(t * t * t + t);
    for (float t : {0.05f, 0.3f, 0.61f, 0.93f}) EXPECT_NEAR(InvertCatmullRom(x, g, t * t * t + t), t, 2e-3f) << t;
    EXPECT_EQ(InvertCatmullRom(x, g, -1), 0.f);
    EXPECT_EQ(InvertCatmullRom(x, g, 5), 1.f);
    // Sampling in proportion to f(t) = 1 + t (every row the same): x(u) = -1 + sqrt(1 + 3u), with
    // density (1 + x) / 1.5; rows interpolated at any alpha give the same.
    const std::vector<float> rows = {0, 0.5f, 1};
    std::vector<float> values, cdf;
    for (int r = 0; r < 3; ++r) {
        std::vector<float> fx, c(x.size());
        for (float t : x) fx.push_back(1 + t);
        IntegrateCatmullRom(x, fx, c);
        values.insert(values.end(), fx.begin(), fx.end());
        cdf.insert(cdf.end(), c.begin(), c.end());
    }
    for (float u : {0.01f, 0.2f, 0.5f, 0.77f, 0.99f}) {
        float fval, pdf;
        const float s = SampleCatmullRom2D(rows, x, values, cdf, 0.3f, u, &fval, &pdf);
        EXPECT_NEAR(s, -1 + std::sqrt(1 + 3 * u), 1e-4f) << u;
        EXPECT_NEAR(pdf, (1 + s) / 1.5f, 1e-4f) << u;
    }
}

// The classical dipole's total diffuse reflectance (Jensen et al. 2001, eq. 5-6) for reduced
// albedo a and boundary IOR eta: a different diffusion model than photon beam diffusion.
float DipoleRd(float a, float eta) {
    const float Fdr = -1.440f / (eta * eta) + 0.710f / eta + 0.668f + 0.0636f * eta;
    const float A = (1 + Fdr) / (1 - Fdr), s = std::sqrt(3 * (1 - a));
    return a / 2 * (1 + std::exp(-4.f / 3 * A * s)) * std::exp(-s);
}

TEST(BeamDiffusion, EffectiveAlbedoIsMonotoneConservesEnergyAndAgreesWithTheDipole) {
    const BSSRDFTable t = ComputeBeamDiffusionBSSRDF(0, 1.33f);
    ASSERT_EQ(t.rhoSamples.size(), 100u);
    ASSERT_EQ(t.radiusSamples.size(), 64u);
    EXPECT_NEAR(t.rhoEff.front(), 0.f, 1e-6f);
    for (size_t i = 1; i < t.rhoEff.size(); ++i) EXPECT_GT(t.rhoEff[i], t.rhoEff[i - 1]) << i;
    // Index-matched and non-absorbing, everything that enters leaves again: photon beam diffusion
    // (pbrt-v4's table) overshoots that by 8.5% (measured 1.085), not more.
    const BSSRDFTable matched = ComputeBeamDiffusionBSSRDF(0, 1.f);
    EXPECT_GT(matched.rhoEff.back(), 1.f);
    EXPECT_LT(matched.rhoEff.back(), 1.1f);
    // Against the classical dipole at moderate albedos (the models differ by a few percent).
    for (float rho : {0.5f, 0.8f, 0.95f}) {
        const float eff = InvertCatmullRom(t.rhoEff, t.rhoSamples, rho);  // rhoEff at rho
        EXPECT_NEAR(eff, DipoleRd(rho, 1.33f), 0.15f * DipoleRd(rho, 1.33f)) << rho;
    }
    // SubsurfaceFromDiffuse inverts it.
    SampledSpectrum sa, ss;
    SubsurfaceFromDiffuse(t, SampledSpectrum(0.4f), SampledSpectrum(0.5f), &sa, &ss);
    const float rho = ss[0] / (sa[0] + ss[0]);
    EXPECT_NEAR(sa[0] + ss[0], 2.f, 1e-5f);  // 1 / mfp
    EXPECT_NEAR(InvertCatmullRom(t.rhoEff, t.rhoSamples, rho), 0.4f, 2e-3f);  // rhoEff at that rho
}

TEST(TabulatedBSSRDF, SampledRadiiFollowTheProfileTheDensityDescribes) {
    // The radial density integrates to one over the plane (2 pi r dr), and sampled radii have its
    // median.
    const BSSRDFTable t = ComputeBeamDiffusionBSSRDF(0.2f, 1.4f);
    TabulatedBSSRDF b(Point3f(0, 0, 0), Normal3f(0, 0, 1), 1.4f, SampledSpectrum(0.3f), SampledSpectrum(2.f), &t);
    double integral = 0;
    const int n = 20000;
    const float rMax = *b.SampleSr(0.9999f, 0);
    for (int i = 0; i < n; ++i) {
        const float r = (i + 0.5f) / n * rMax;
        integral += double(b.PdfSr(r)[0]) * 2 * Pi * r * (rMax / n);
    }
    EXPECT_NEAR(integral, 1.0, 0.01);
    // Half the sampled radii lie below the density's median.
    double below = 0, cumulative = 0;
    float median = 0;
    for (int i = 0; i < n && !median; ++i) {
        const float r = (i + 0.5f) / n * rMax;
        cumulative += double(b.PdfSr(r)[0]) * 2 * Pi * r * (rMax / n);
        if (cumulative >= 0.5) median = r;
    }
    RNG rng(9);
    for (int i = 0; i < 4000; ++i) below += *b.SampleSr(rng.Uniform(), 0) < median;
    EXPECT_NEAR(below / 4000, 0.5, 0.03);
}

// An orthographic view straight down at a flat surface under a uniform sky of radiance 1.
std::string Head() {
    return R"(LookAt 0 0 5   0 0 0   0 1 0
Camera "orthographic" "float screenwindow" [ -0.1 0.1 -0.1 0.1 ]
Sampler "zsobol" "integer pixelsamples" 256
Integrator "volpath" "integer maxdepth" 10000
Film "rgb" "integer xresolution" 8 "integer yresolution" 8 "string filename" "s.exr"
WorldBegin
LightSource "infinite" "rgb L" [1 1 1]
)";
}

float Render(const std::string &text) {
    test::CaptureDiagnostics quiet;
    auto img = test::RenderSceneText(text, 2, 64, ".", true);
    EXPECT_EQ(img.stats.nonFiniteSamples, 0u);
    return img.Mean(0, 0, 8, 8).g;
}

TEST(Subsurface, ConservesEnergyAndMatchesBruteForceVolumetricTransport) {
    auto bssrdf = [](float sa, float ss) {
        return Head() + "Material \"subsurface\" \"rgb sigma_a\" [ " + std::to_string(sa) + " " + std::to_string(sa) + " " +
               std::to_string(sa) + " ] \"rgb sigma_s\" [ " + std::to_string(ss) + " " + std::to_string(ss) + " " +
               std::to_string(ss) + " ] \"float eta\" 1.33\nShape \"disk\" \"float radius\" 1000\n";
    };
    // The same medium below the same smooth dielectric, traced by volpath (bottom 200 mean free
    // paths down, where a little light leaks out).
    auto brute = [](float sa, float ss) {
        const std::string s = std::to_string(sa) + " " + std::to_string(sa) + " " + std::to_string(sa);
        const std::string t = std::to_string(ss) + " " + std::to_string(ss) + " " + std::to_string(ss);
        return Head() + "MakeNamedMedium \"m\" \"string type\" \"homogeneous\" \"rgb sigma_a\" [ " + s + " ] \"rgb sigma_s\" [ " + t +
               " ]\nAttributeBegin\nMediumInterface \"m\" \"\"\nMaterial \"dielectric\" \"float eta\" 1.33\n"
               "Shape \"disk\" \"float radius\" 1000\nAttributeEnd\nMediumInterface \"\" \"m\"\nMaterial \"interface\"\n"
               "Shape \"disk\" \"float radius\" 1000 \"float height\" -200\n";
    };
    // Non-absorbing: all light that enters leaves, so the surface reads the sky's 1 (the boundary's
    // specular reflection included). Measured: BSSRDF 1.016 (photon beam diffusion's excess),
    // brute force 0.975 (the leak through the bottom).
    EXPECT_NEAR(Render(bssrdf(0, 1)), 1.f, 0.03f);
    const float exact = Render(brute(0, 1));
    EXPECT_GT(exact, 0.95f);
    EXPECT_LT(exact, 1.001f);
    // Absorbing (albedo 0.9): the tabulated model reads 5% above exact transport (measured 0.309 vs
    // 0.294, pbrt-v4 the same); a missing eta^2 or 1/pi would be a factor 1.8 or 3.
    const float model = Render(bssrdf(0.1f, 0.9f)), reference = Render(brute(0.1f, 0.9f));
    EXPECT_GT(model / reference, 0.97f) << model << " vs " << reference;
    EXPECT_LT(model / reference, 1.10f) << model << " vs " << reference;
}

TEST(Subsurface, ParameterErrors) {
    const std::string dir = test::TempDir("sss-errors");
    auto errors = [&](const std::string &material) {
        test::WriteFile(dir + "/e.pbrt", Head() + material + "\nShape \"sphere\"\n");
        test::CaptureDiagnostics quiet;
        return test::ErrorsOf([&] { test::RenderSceneFile(dir + "/e.pbrt"); });
    };
    auto e = errors("Material \"subsurface\" \"rgb sigma_a\" [ 1 1 1 ]");
    ASSERT_FALSE(e.empty());
    EXPECT_NE(e[0].find("\"sigma_a\" given without \"sigma_s\""), std::string::npos) << e[0];
    e = errors("Material \"subsurface\" \"string name\" \"Jelly\"");
    ASSERT_FALSE(e.empty());
    EXPECT_NE(e[0].find("\"Jelly\": unknown measured medium"), std::string::npos) << e[0];
}

}  // namespace
}  // namespace bendrt
