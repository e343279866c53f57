// The realistic camera against first-order optics: a thick biconvex lens's focal length
// (lensmaker's equation) and back focal distance, rays from a film point meeting again on the
// plane in focus, the on-axis irradiance pi a^2 / (a^2 + d^2) of a stop of radius a at distance d
// from the film (weights and vignetting, in a render), the orientation of the image, aperture
// masks passing as much light as the circle, and lens-file errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "renderer/cameras/realistic_camera.h"
#include "core/rng.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

// A biconvex lens (R = +-50 mm, 5 mm of n = 1.5 glass), 2 mm of air, then the stop (the rear
// element: nothing refracts between it and the film).
const char kBiconvex[] = R"(# radius thickness eta aperture-diameter (mm)
50   5  1.5 20
-50  2  0   20
0   40  0   10   # the stop; its thickness is set by focusing
)";
const float kR1 = 0.05f, kR2 = -0.05f, kD = 0.005f, kN = 1.5f;

std::vector<LensInterface> Biconvex() {
    std::string path = test::TempDir("lens") + "/biconvex.dat";
    test::WriteFile(path, kBiconvex);
    return ReadLensFile(path);
}

RealisticCamera MakeCamera(float focus, float apertureMm, std::optional<ApertureMask> mask = std::nullopt) {
    return RealisticCamera(Transform(), {64, 64}, Biconvex(), 35, focus, apertureMm, std::move(mask));
}

TEST(RealisticCamera, FocalLengthAndBackFocusMatchTheLensmakersEquation) {
    double power = (kN - 1) * (1 / kR1 - 1 / kR2 + (kN - 1) * kD / (kN * kR1 * kR2));
    double f = 1 / power, backFocus = f * (1 - (kN - 1) * kD / (kN * kR1));  // from the rear vertex
    RealisticCamera cam = MakeCamera(1e6f, 10);  // focused at infinity
    EXPECT_NEAR(cam.EffectiveFocalLength(), f, 1e-3 * f);
    EXPECT_NEAR(cam.FilmDistance() + 0.002, backFocus, 1e-3 * backFocus);  // stop to film, plus 2 mm of air
    EXPECT_NEAR(cam.FrontZ(), cam.FilmDistance() + 0.007, 1e-6);
}

TEST(RealisticCamera, TheDoubleGaussIsAFiftyMillimetreLens) {
    // The shipped prescription (scenes/lenses/dgauss.50mm.dat) is scaled to f = 50 mm.
    RealisticCamera cam(Transform(), {48, 32}, ReadLensFile(test::SourceDir() + "/scenes/lenses/dgauss.50mm.dat"), 43.3f,
                        1e3f, 17.1f);
    std::printf("double Gauss: focal length %.3f mm, film %.3f mm behind the last vertex\n",
                1000 * cam.EffectiveFocalLength(), 1000 * cam.FilmDistance());
    EXPECT_NEAR(cam.EffectiveFocalLength(), 0.050f, 0.001f);
}

TEST(RealisticCamera, RaysFromAFilmPointMeetOnThePlaneInFocus) {
    // Paraxial rays (within 0.3 mm of the axis at the stop, where spherical aberration is
    // negligible) from the film's centre cross the axis again at the focus distance. At 2 m an
    // error of 0.1 mm in the film's position would move that point by ~0.15 m; farther away
    // float precision of the paraxial trace (a few micrometres at the film) dominates: 10 m
    // reads 9.88.
    for (float focus : {0.5f, 2.f}) {
        RealisticCamera cam = MakeCamera(focus, 4);
        std::vector<float> z;
        for (int i = 0; i < 16; ++i) {
            float a = 2 * Pi * i / 16, r = 0.0003f * (0.5f + (i % 4) / 6.f);
            Point3f pStop(r * std::cos(a), r * std::sin(a), cam.FilmDistance());
            Ray out;
            ASSERT_GT(cam.TraceFromFilm(Ray(Point3f(0, 0, 0), pStop - Point3f(0, 0, 0)), &out), 0);
            // Where the ray comes closest to the axis.
            float t = -(out.o.x * out.d.x + out.o.y * out.d.y) / (out.d.x * out.d.x + out.d.y * out.d.y);
            z.push_back(out(t).z);
        }
        std::sort(z.begin(), z.end());
        EXPECT_NEAR(z.front(), focus, 0.01f * focus) << "focus " << focus;
        EXPECT_NEAR(z.back(), focus, 0.01f * focus) << "focus " << focus;
    }
}

TEST(RealisticCamera, OnAxisIrradianceIsPiSinSquaredOfTheStop) {
    // E = integral over the stop of cos^4 / d^2 dA = pi a^2 / (a^2 + d^2), by GenerateRay's weights
    // (blocked samples count 0), then by a render under a uniform sky of radiance 1.
    for (float apertureMm : {4.f, 10.f}) {
        RealisticCamera cam = MakeCamera(1.f, apertureMm);
        float a = apertureMm / 2000, d = cam.FilmDistance();
        double expected = Pi * a * a / (a * a + d * d), sum = 0;
        const int n = 200000;
        RNG rng(5);
        for (int i = 0; i < n; ++i)
            if (auto r = cam.GenerateRay({Point2f(32, 32), Point2f(rng.Uniform(), rng.Uniform())})) sum += r->weight;
        EXPECT_NEAR(sum / n, expected, 0.01 * expected) << "aperture " << apertureMm << " mm";
    }
    std::string dir = test::TempDir("lens_render");
    test::WriteFile(dir + "/biconvex.dat", kBiconvex);
    auto img = test::RenderSceneText(R"(Film "rgb" "integer xresolution" 32 "integer yresolution" 32 "float diagonal" 35
Sampler "zsobol" "integer pixelsamples" 1024
Camera "realistic" "string lensfile" "biconvex.dat" "float aperturediameter" 10 "float focusdistance" 1
WorldBegin
LightSource "infinite" "rgb L" [1 1 1]
)", 2, 0, dir);
    RealisticCamera cam = MakeCamera(1.f, 10);
    float a = 0.005f, d = cam.FilmDistance();
    // Stratified lens samples (zsobol, 16 x 1024 of them): the independent sampler's 2% standard
    // error at that count would make the tolerance one sigma.
    EXPECT_NEAR(img.Mean(14, 14, 18, 18).g, Pi * a * a / (a * a + d * d), 0.02 * Pi * a * a / (a * a + d * d));
    // The corners see the stop at an angle, partly hidden by the lens: darker.
    EXPECT_LT(img.Mean(0, 0, 3, 3).g, 0.9f * img.Mean(14, 14, 18, 18).g);
}

TEST(RealisticCamera, ImageIsUprightLikeThePerspectiveCamera) {
    RealisticCamera cam = MakeCamera(1.f, 10);
    auto right = cam.GenerateRay({Point2f(60, 32), Point2f(0.5f, 0.5f)});
    auto top = cam.GenerateRay({Point2f(32, 4), Point2f(0.5f, 0.5f)});
    ASSERT_TRUE(right && top);
    EXPECT_GT(right->ray.d.x, 0.05f);  // camera space +x on the image's right
    EXPECT_GT(top->ray.d.y, 0.05f);    // +y at its top
    EXPECT_GT(right->ray.d.z, 0.9f);
}

TEST(RealisticCamera, ApertureShapesPassAsMuchLightAsTheCircle) {
    auto meanWeight = [](const RealisticCamera &cam) {
        double sum = 0;
        RNG rng(8);
        const int n = 200000;
        for (int i = 0; i < n; ++i)
            if (auto r = cam.GenerateRay({Point2f(32, 32), Point2f(rng.Uniform(), rng.Uniform())})) sum += r->weight;
        return sum / n;
    };
    double circle = meanWeight(MakeCamera(1.f, 4));
    for (const char *shape : {"square", "pentagon", "star", "gaussian"}) {
        auto mask = BuiltinAperture(shape);
        ASSERT_TRUE(mask) << shape;
        double mean = 0;
        for (float v : mask->values) mean += v;
        EXPECT_NEAR(mean / mask->values.size(), Pi / 4, 1e-4) << shape;
        EXPECT_NEAR(meanWeight(MakeCamera(1.f, 4, mask)), circle, 0.02 * circle) << shape;
    }
    // Lens space: the pentagon has a vertex toward -y (pbrt-v4 flips its drawing), none toward +y.
    auto pentagon = BuiltinAperture("pentagon");
    EXPECT_GT(pentagon->Lookup(0, -0.75f), 0);
    EXPECT_EQ(pentagon->Lookup(0, 0.75f), 0);
    EXPECT_FALSE(BuiltinAperture("hexagon"));
}

TEST(RealisticCamera, LensFileAndSceneErrorsNameTheirSource) {
    std::string dir = test::TempDir("lens_errors");
    auto errorsOf = [&](const std::string &file, const std::string &text) {
        test::WriteFile(dir + "/" + file, text);
        auto e = test::ErrorsOf([&] { ReadLensFile(dir + "/" + file); });
        for (auto &m : e)
            if (m.rfind(dir, 0) == 0) m = m.substr(dir.size() + 1);
        return e;
    };
    EXPECT_EQ(errorsOf("odd.dat", "50 5 1.5 20\n-50 2\n"),
              (std::vector<std::string>{"odd.dat: 6 numbers; a lens file has four per interface (radius, thickness, eta, aperture diameter)"}));
    EXPECT_EQ(errorsOf("word.dat", "50 5 1.5 20\n-50 2 air 20\n"),
              (std::vector<std::string>{"word.dat:2: \"air\": not a number (lens file)"}));
    EXPECT_EQ(errorsOf("empty.dat", "# nothing\n"), (std::vector<std::string>{"empty.dat: the lens file has no interfaces"}));
    EXPECT_EQ(errorsOf("narrow.dat", "10 5 1.5 30\n0 10 0 5\n"),
              (std::vector<std::string>{"narrow.dat: interface 1: its aperture is wider than its sphere"}));

    test::WriteFile(dir + "/biconvex.dat", kBiconvex);
    auto sceneErrors = [&](const std::string &camera) {
        return test::ErrorsOf([&] {
            test::RenderSceneText("Film \"rgb\" \"integer xresolution\" 8 \"integer yresolution\" 8\n" + camera +
                                      "\nWorldBegin\n",
                                  1, 1, dir);
        });
    };
    EXPECT_EQ(sceneErrors("Camera \"realistic\""),
              (std::vector<std::string>{"test.pbrt:2:1: the realistic camera needs a \"lensfile\""}));
    auto close = sceneErrors("Camera \"realistic\" \"string lensfile\" \"biconvex.dat\" \"float focusdistance\" 0.1");
    ASSERT_EQ(close.size(), 1u);
    EXPECT_EQ(close[0].rfind("test.pbrt:2:1: realistic camera: \"focusdistance\" 0.100000 m is too close for this lens", 0), 0u)
        << close[0];
    auto aperture = sceneErrors("Camera \"realistic\" \"string lensfile\" \"biconvex.dat\" \"string aperture\" \"heart.png\"");
    ASSERT_EQ(aperture.size(), 1u);
    EXPECT_NE(aperture[0].find("\"aperture\": "), std::string::npos) << aperture[0];
    EXPECT_NE(aperture[0].find("heart.png"), std::string::npos) << aperture[0];
}

}  // namespace
}  // namespace bendrt
