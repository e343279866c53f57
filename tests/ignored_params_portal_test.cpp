// Parameters bendrt accepts without implementing them each warn, naming the parameter and what
// is done instead (ParameterDictionary::Ignore); the 4-point infinite-light portal: image maps
// behind the portal are dark, bad portals are errors at the parameter.
#include <gtest/gtest.h>


#include "tests/test_util.h"

namespace bendrt {
namespace {

std::vector<std::string> WarningsOf(const std::string &scene, const std::string &dir = ".") {
    test::CaptureDiagnostics d;
    RenderScene s(ParseSceneString(scene, "w.pbrt", dir), RenderOptions{});
    return d.lines;
}

bool HasLine(const std::vector<std::string> &lines, const std::string &text) {
    for (const auto &l : lines)
        if (l.find(text) != std::string::npos) return true;
    return false;
}

TEST(IgnoredParameters, EachWarnsWithWhatIsDoneInstead) {
    struct Case {
        std::string scene, warning;
    } cases[] = {
        {"Film \"rgb\" \"bool savefp16\" true\nWorldBegin\n", "w.pbrt:1:12: \"savefp16\": ignored: EXR output is always 32-bit float"},
        {"Sampler \"zsobol\" \"string randomization\" \"owen\"\nWorldBegin\n", "\"randomization\": ignored: zsobol always uses"},
        {"Sampler \"pmj02bn\" \"integer pixelsamples\" 24\nWorldBegin\n", "pmj02bn sampler: 24 samples rounded up to 32"},
        {"Integrator \"bdpt\" \"integer maxdepth\" 7 \"bool visualizestrategies\" false\nWorldBegin\n",
         "integrator \"bdpt\" is rendered as \"volpath\""},
        {"Integrator \"sppm\" \"integer iterations\" 64 \"float radius\" 0.1\nWorldBegin\n",
         "\"radius\": ignored: a parameter of \"sppm\"'s own estimator"},
        {"WorldBegin\nTexture \"t\" \"spectrum\" \"imagemap\" \"string filename\" \"i.exr\" \"string filter\" \"ewa\" "
         "\"float maxanisotropy\" 16\n",
         "\"maxanisotropy\": ignored: no EWA filtering"},
        {"WorldBegin\nTexture \"t\" \"spectrum\" \"imagemap\" \"string filename\" \"i.exr\" \"string filter\" \"ewa\"\n",
         "\"filter\" \"ewa\": no anisotropic filtering; trilinear lookups are used"},
        {"WorldBegin\nShape \"trianglemesh\" \"point3 P\" [0 0 0 1 0 0 0 1 0] \"integer indices\" [0 1 2] "
         "\"integer faceIndices\" [0]\n",
         "\"faceIndices\": ignored: per-face indices only select Ptex faces"},
    };
    std::string dir = test::TempDir("ignored");
    test::WriteImagePixels(dir + "/i.exr", 2, 2, 3, std::vector<float>(12, 0.5f));
    for (const auto &c : cases) {
        auto w = WarningsOf(c.scene, dir);
        EXPECT_TRUE(HasLine(w, c.warning)) << c.scene << "\nwanted: " << c.warning << "\ngot:\n"
                                           << ::testing::PrintToString(w);
    }
    // Absent, they say nothing.
    EXPECT_FALSE(HasLine(WarningsOf("Film \"rgb\"\nSampler \"zsobol\"\nWorldBegin\n"), "ignored"));
}

TEST(IgnoredParameters, UniformLightSamplerPicksEveryLightAlike) {
    auto desc = ParseSceneString("Integrator \"path\" \"string lightsampler\" \"uniform\"\nWorldBegin\n"
                                 "LightSource \"point\" \"rgb I\" [1 1 1]\nLightSource \"point\" \"rgb I\" [9 9 9]\n",
                                 "u.pbrt");
    RenderScene uniform(desc, RenderOptions{});
    RenderScene power(ParseSceneString("WorldBegin\nLightSource \"point\" \"rgb I\" [1 1 1]\n"
                                       "LightSource \"point\" \"rgb I\" [9 9 9]\n",
                                       "p.pbrt"),
                      RenderOptions{});
    auto pmfs = [](const RenderScene &s) {
        std::vector<float> r;
        for (float u : {0.05f, 0.95f}) {
            LightSampleContext ctx{Point3f(0, 0, 1), Normal3f(0, 0, 1), Normal3f(0, 0, 1)};
            auto l = s.SampleLight(ctx, u);
            EXPECT_TRUE(l.has_value());
            if (!l) continue;
            EXPECT_FLOAT_EQ(l->p, s.LightPMF(ctx, l->light));
            r.push_back(l->p);
        }
        return r;
    };
    EXPECT_EQ(pmfs(uniform), (std::vector<float>{0.5f, 0.5f}));
    // The default (bvh): both lights are at one point, so importance is in proportion to power.
    auto p = pmfs(power);  // u = 0.05 picks the dim light (pmf 0.1), 0.95 the bright one (0.9)
    EXPECT_NEAR(p[0], 0.1f, 1e-6f);
    EXPECT_NEAR(p[1], 0.9f, 1e-6f);
}

// pbrt-v4 names the spot light's fall-off "conedeltaangle".
TEST(Lights, SpotTakesPbrtV4sConeDeltaAngle) {
    auto e = test::ErrorsOf([] {
        RenderScene s(ParseSceneString("WorldBegin\nLightSource \"spot\" \"float coneangle\" 20 \"float conedeltaangle\" 4\n",
                                       "s.pbrt"),
                      RenderOptions{});
    });
    EXPECT_TRUE(e.empty()) << ::testing::PrintToString(e);
}

// The image-map infinite light with a vertical portal facing +x: a constant map lights the
// upward plane from a quarter of the sphere, E = pi / 2, so Kd = 0.5 reads 0.25.
TEST(Portal, ImageLightBehindThePortalIsDark) {
    std::string dir = test::TempDir("portal");
    test::WriteImagePixels(dir + "/sky.exr", 64, 32, 3, std::vector<float>(64 * 32 * 3, 1.f));
    auto scene = [&](const std::string &portal) {
        return "LookAt 0 0 5  0 0 0  0 1 0\nCamera \"orthographic\" \"float screenwindow\" [-0.5 0.5 -0.5 0.5]\n"
               "Sampler \"zsobol\" \"integer pixelsamples\" 256\nIntegrator \"path\" \"integer maxdepth\" 1\n"
               "Film \"rgb\" \"integer xresolution\" 8 \"integer yresolution\" 8\nWorldBegin\n"
               "LightSource \"infinite\" \"string filename\" \"sky.exr\" " + portal + "\n"
               "Material \"diffuse\" \"rgb reflectance\" [0.5 0.5 0.5]\n"
               "Shape \"trianglemesh\" \"integer indices\" [0 1 2 0 2 3] \"point3 P\" [-10 -10 0 10 -10 0 10 10 0 -10 10 0]\n";
    };
    auto open = test::RenderSceneText(scene(""), 2, 0, dir);
    auto window = test::RenderSceneText(scene("\"point3 portal\" [3 -1 0  3 -1 2  3 1 2  3 1 0]"), 2, 0, dir);
    EXPECT_NEAR(open.Mean(0, 0, 8, 8).g, 0.5f, 0.01f);
    EXPECT_NEAR(window.Mean(0, 0, 8, 8).g, 0.25f, 0.01f);
}

TEST(Portal, BadPortalsAreErrorsAtTheParameter) {
    auto errors = [](const std::string &pts) {
        return test::ErrorsOf([&] {
            RenderScene s(ParseSceneString("WorldBegin\nLightSource \"infinite\" \"point3 portal\" [" + pts + "]\n", "p.pbrt"),
                          RenderOptions{});
        });
    };
    EXPECT_EQ(errors("0 0 0  0 1 0  1 1 0"),
              (std::vector<std::string>{"p.pbrt:2:24: \"portal\": expected the 4 corners of a rectangle, got 3 points"}));
    EXPECT_EQ(errors("0 0 0  0 1 0  2 1 0  1 0.5 0"),
              (std::vector<std::string>{"p.pbrt:2:24: \"portal\": the portal's edges are not perpendicular"}));
    EXPECT_EQ(errors("0 0 0  0 1 0  2 1 0  1 0 0"),
              (std::vector<std::string>{"p.pbrt:2:24: \"portal\": the portal's corners are not a rectangle (p2 != p1 + p3 - p0)"}));
}

}  // namespace
}  // namespace bendrt
