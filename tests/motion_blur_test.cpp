// Motion blur: pbrt-v4's animated transforms against their decomposition (rotations turn,
// they do not shear), and rendered edge profiles against the closed form: a black sphere of
// radius 1/2 sliding across an emitter of radiance 1 covers a point at x for the part of the
// shutter in which its centre is within 1/2 of x, so a pixel reads 1 minus that fraction.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/animated_transform.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

void ExpectMatrixNear(const Transform &a, const Transform &b, double tol) {
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(a.Matrix().m[r][c], b.Matrix().m[r][c], tol) << r << "," << c;
}

TEST(AnimatedTransform, InterpolatesTranslationRotationAndScaleByParts) {
    // Translation and scale: linear in the parameter; the rotation: the same angle per unit time.
    const Transform a = Translate(Vector3f(1, 2, 3)) * Rotate(10, Vector3f(0, 0, 1)) * Scale(1, 2, 1);
    const Transform b = Translate(Vector3f(3, 2, -1)) * Rotate(100, Vector3f(0, 0, 1)) * Scale(3, 2, 1);
    AnimatedTransform at(a, 1, b, 3);
    EXPECT_TRUE(at.IsAnimated());
    EXPECT_FALSE(at.RotationIsConstant());
    ExpectMatrixNear(at.Interpolate(1), a, 1e-9);
    ExpectMatrixNear(at.Interpolate(3), b, 1e-9);
    ExpectMatrixNear(at.Interpolate(-5), a, 1e-9);  // outside the range, the nearer end holds
    ExpectMatrixNear(at.Interpolate(9), b, 1e-9);
    ExpectMatrixNear(at.Interpolate(2), Translate(Vector3f(2, 2, 1)) * Rotate(55, Vector3f(0, 0, 1)) * Scale(2, 2, 1), 1e-5);
    ExpectMatrixNear(at.Interpolate(1.5f), Translate(Vector3f(1.5f, 2, 2)) * Rotate(32.5f, Vector3f(0, 0, 1)) * Scale(1.5f, 2, 1),
                     1e-5);
    // A half turn about another axis goes the short way and stays a rotation (no shrinking).
    AnimatedTransform turn(Transform(), 0, Rotate(170, Vector3f(1, 1, 0)), 1);
    ExpectMatrixNear(turn.Interpolate(0.5f), Rotate(85, Vector3f(1, 1, 0)), 1e-5);
    AnimatedTransform slide(Translate(Vector3f(0, 0, 0)), 0, Translate(Vector3f(4, 0, 0)), 1);
    EXPECT_TRUE(slide.RotationIsConstant());
    EXPECT_FALSE(AnimatedTransform(a, 0, a, 1).IsAnimated());
}

// 64 x 2 pixels across x in [-2, 2] (world x = 2 - screen x: pbrt-v4's LookAt turns the camera's
// x axis to world -x here), 1024 spp.
const char kHead[] = R"(LookAt 0 0 5   0 0 0   0 1 0
Camera "orthographic" "float screenwindow" [ -2 2 -0.03125 0.03125 ] %CAMERA%
Sampler "zsobol" "integer pixelsamples" 1024
Integrator "volpath" "integer maxdepth" 1
PixelFilter "box"
Film "rgb" "integer xresolution" 64 "integer yresolution" 2 "string filename" "m.exr"
)";
const char kBackdrop[] = R"(
AttributeBegin
  Material "diffuse" "rgb reflectance" [ 0 0 0 ]
  AreaLightSource "diffuse" "rgb L" [ 1 1 1 ]
  Shape "disk" "float height" -2 "float radius" 20
AttributeEnd
Material "diffuse" "rgb reflectance" [ 0 0 0 ]
)";

std::string Scene(const std::string &options, const std::string &camera, const std::string &world) {
    std::string head = kHead;
    head.replace(head.find("%CAMERA%"), 8, camera);
    return options + head + "WorldBegin\n" + kBackdrop + world;
}

// The row's pixels against exposure (1 - coverage(x)), with x the pixel centre's world x (pbrt-v4's
// film scales by the exposure time, the shutter interval).
void ExpectProfile(const std::string &scene, const std::function<float(float)> &coverage, const char *what,
                   float exposure = 1) {
    test::CaptureDiagnostics quiet;
    auto img = test::RenderSceneText(scene, 2, 0, ".", true);
    float worst = 0;
    for (int i = 0; i < 64; ++i) {
        const float x = 2 - (float(i) + 0.5f) / 16;
        const float expected = exposure * (1 - coverage(x));
        const float got = img.Mean(i, 0, i + 1, 2).g;
        worst = std::max(worst, std::abs(got - expected));
        EXPECT_NEAR(got, expected, 0.05f) << what << ": pixel " << i << " (x = " << x << ")";
    }
    EXPECT_LT(worst, 0.05f) << what;
}

// The fraction of the times t in [t0, t1] (uniform) at which the centre c(t) = c0 + v t lies within
// 1/2 of x.
float Coverage(float x, float c0, float v, float t0, float t1) {
    if (v == 0) return std::abs(x - c0) < 0.5f ? 1.f : 0.f;
    float a = (x - 0.5f - c0) / v, b = (x + 0.5f - c0) / v;
    if (a > b) std::swap(a, b);
    return std::max(0.f, std::min(b, t1) - std::max(a, t0)) / (t1 - t0);
}

TEST(MotionBlur, AStillSphereIsSharp) {
    ExpectProfile(Scene("", "", "Translate 1 0 0\nShape \"sphere\" \"float radius\" 0.5\n"),
                  [](float x) { return Coverage(x, 1, 0, 0, 1); }, "still");
}

TEST(MotionBlur, AMovingShapeSweepsItsPathOverTheShutter) {
    // ActiveTransform EndTime: the translation applies at the end only; the sphere slides from
    // x = 0 to x = 1 while the shutter is open (0 to 1, the transform times' default).
    const std::string world = "ActiveTransform EndTime\nTranslate 1 0 0\nActiveTransform All\nShape \"sphere\" \"float radius\" 0.5\n";
    ExpectProfile(Scene("", "", world), [](float x) { return Coverage(x, 0, 1, 0, 1); }, "moving");
    // A shutter open over the middle half sees the middle half of the slide.
    ExpectProfile(Scene("", "\"float shutteropen\" 0.25 \"float shutterclose\" 0.75", world),
                  [](float x) { return Coverage(x, 0, 1, 0.25f, 0.75f); }, "half shutter", 0.5f);
    // TransformTimes 0 2: the end transform is reached at time 2, so the shutter sees half the way.
    ExpectProfile(Scene("TransformTimes 0 2\n", "", world), [](float x) { return Coverage(x, 0, 0.5f, 0, 1); },
                  "transform times");
}

TEST(MotionBlur, AMovingObjectInstanceAndAMovingCamera) {
    ExpectProfile(Scene("", "", "ObjectBegin \"ball\"\nShape \"sphere\" \"float radius\" 0.5\nObjectEnd\n"
                                "ActiveTransform StartTime\nTranslate -1 0 0\nActiveTransform All\nObjectInstance \"ball\"\n"),
                  [](float x) { return Coverage(x, -1, 1, 0, 1); }, "instance");
    // The camera moves +1 in x during the shutter, so a still sphere at x = 0 slides by -1 relative
    // to it: the pixel at x (camera-relative at the start) sees world x + t.
    ExpectProfile("ActiveTransform EndTime\nTranslate 1 0 0\nActiveTransform All\n" + Scene("", "", "Shape \"sphere\" \"float radius\" 0.5\n"),
                  [](float x) { return Coverage(x, 0, -1, 0, 1); }, "camera");
}

TEST(MotionBlur, TransformTimesBelongToTheOptions) {
    const std::string dir = test::TempDir("motion-errors");
    test::WriteFile(dir + "/e.pbrt", Scene("", "", "TransformTimes 0 1\n"));
    test::CaptureDiagnostics quiet;
    auto e = test::ErrorsOf([&] { test::RenderSceneFile(dir + "/e.pbrt"); });
    ASSERT_FALSE(e.empty());
    EXPECT_NE(e[0].find("\"TransformTimes\" not allowed"), std::string::npos) << e[0];
}

}  // namespace
}  // namespace bendrt
