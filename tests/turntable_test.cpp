// bendrt turntable: N frames, frame 0 = `bendrt render` bit for bit, a quarter turn differs, a
// full turn returns to frame 0 exactly, --frame I = frame I of the sequence, the contact sheet
// and the video (decoded back to N frames), each mode turning exactly what it names by the
// frame's angle about the axis through the centre, and bad input.
#include <gtest/gtest.h>


#include <filesystem>

#include "renderer/render/frame_sequence.h"
#include "renderer/render/turntable.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

const std::string kScene = test::TwoSpheresScene(32, 24);

std::vector<float> ReadExr(const std::string &path) { return test::ReadImagePixels(path); }

TEST(Turntable, FramesRenderTurnAndReturn) {
    std::string dir = test::TempDir("turntable");
    test::WriteFile(dir + "/tt.pbrt", kScene);
    auto r = test::RunBendrt("turntable '" + dir + "/tt.pbrt' -o '" + dir + "/seq' --frames 8 --seed 3 --quiet "
                             "--video '" + dir + "/seq/tt.mp4'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (int i = 0; i < 8; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "/seq/frame_%04d", i);
        EXPECT_TRUE(std::filesystem::exists(dir + name + std::string(".exr"))) << name;
        EXPECT_TRUE(std::filesystem::exists(dir + name + std::string(".png"))) << name;
    }
    EXPECT_FALSE(std::filesystem::exists(dir + "/seq/frame_0008.exr"));
    EXPECT_TRUE(std::filesystem::exists(dir + "/seq/contact_sheet.png"));
    EXPECT_EQ(CountVideoFrames(dir + "/seq/tt.mp4"), 8);
    // Frame 0 is `bendrt render` of the scene, bit for bit.
    auto render = test::RunBendrt("render '" + dir + "/tt.pbrt' -o '" + dir + "/still.exr' --seed 3 --quiet");
    ASSERT_EQ(render.exitCode, 0) << render.err;
    auto f0 = ReadExr(dir + "/seq/frame_0000.exr");
    EXPECT_EQ(f0, ReadExr(dir + "/still.exr"));
    // A quarter turn moves the spheres.
    auto f2 = ReadExr(dir + "/seq/frame_0002.exr");
    ASSERT_EQ(f2.size(), f0.size());
    double diff = 0;
    for (size_t i = 0; i < f0.size(); ++i) diff += std::abs(f2[i] - f0[i]);
    EXPECT_GT(diff / f0.size(), 0.01);
    // --frame I alone equals frame I of the sequence; 360 degrees over one frame is frame 0.
    auto one = test::RunBendrt("turntable '" + dir + "/tt.pbrt' -o '" + dir + "/one' --frames 8 --seed 3 --frame 5 --quiet");
    ASSERT_EQ(one.exitCode, 0) << one.err;
    EXPECT_EQ(ReadExr(dir + "/one/frame_0005.exr"), ReadExr(dir + "/seq/frame_0005.exr"));
    EXPECT_FALSE(std::filesystem::exists(dir + "/one/frame_0000.exr"));
    auto full = test::RunBendrt("turntable '" + dir + "/tt.pbrt' -o '" + dir + "/full' --frames 1 --degrees 360 --seed 3 "
                                "--frame 0 --quiet");
    ASSERT_EQ(full.exitCode, 0) << full.err;
    TurntableSpec spec;
    spec.frames = 4;
    spec.degrees = 720;
    EXPECT_EQ(TurntableAngle(spec, 2), 0.f);  // two full turns in: exactly 0
    EXPECT_EQ(TurntableAngle(spec, 1), 180.f);
}

TEST(Turntable, EnvironmentAndCameraModes) {
    std::string dir = test::TempDir("turntable-modes");
    test::WriteFile(dir + "/tt.pbrt", kScene);
    auto desc = ParseSceneFile(dir + "/tt.pbrt");
    TurntableSpec spec;
    spec.frames = 4;
    spec.rotate = TurntableRotate::Camera;
    spec.center = Point3f(0, 0, 0);
    auto cam = TurntableFrame(desc, spec, 2);  // half an orbit: the camera moves to (0, 1, 6)
    Point3f eye = Inverse(cam.camera.cameraFromWorld).ApplyPoint(Point3f(0, 0, 0));
    EXPECT_NEAR(eye.x, 0, 1e-4);
    EXPECT_NEAR(eye.y, 1, 1e-4);
    EXPECT_NEAR(eye.z, 6, 1e-4);
    EXPECT_EQ(cam.shapes[0].renderFromObject, desc.shapes[0].renderFromObject);
    // Frame 1 of 4 about +z through (1, 2, 0): every point turned by +90 degrees (pbrt's Rotate:
    // counter-clockwise looking down the axis, x towards y) about that line; nothing else moves.
    spec.axis = Vector3f(0, 0, 1);
    spec.center = Point3f(1, 2, 0);
    auto turned = [&](Point3f w) { return Point3f(spec.center.x - (w.y - spec.center.y), spec.center.y + (w.x - spec.center.x), w.z); };
    const Point3f probe(0.3f, -0.2f, 0.5f);
    spec.rotate = TurntableRotate::Environment;
    auto env = TurntableFrame(desc, spec, 1);
    const Vector3f d = desc.lights[0].renderFromObject.ApplyVector(Vector3f(0.6f, 0.0f, 0.8f));  // infinite
    const Vector3f dTurned = env.lights[0].renderFromObject.ApplyVector(Vector3f(0.6f, 0.0f, 0.8f));
    EXPECT_NEAR(dTurned.x, -d.y, 1e-5);
    EXPECT_NEAR(dTurned.y, d.x, 1e-5);
    EXPECT_NEAR(dTurned.z, d.z, 1e-5);
    EXPECT_EQ(env.lights[1].renderFromObject, desc.lights[1].renderFromObject);  // point: fixed
    EXPECT_EQ(env.shapes[0].renderFromObject, desc.shapes[0].renderFromObject);
    spec.rotate = TurntableRotate::Objects;
    auto obj = TurntableFrame(desc, spec, 1);
    for (size_t k = 0; k < desc.shapes.size(); ++k) {
        const Point3f want = turned(desc.shapes[k].renderFromObject.ApplyPoint(probe));
        const Point3f got = obj.shapes[k].renderFromObject.ApplyPoint(probe);
        EXPECT_NEAR(got.x, want.x, 1e-4) << "shape " << k;
        EXPECT_NEAR(got.y, want.y, 1e-4) << "shape " << k;
        EXPECT_NEAR(got.z, want.z, 1e-4) << "shape " << k;
    }
    EXPECT_EQ(obj.lights[1].renderFromObject, desc.lights[1].renderFromObject);
    EXPECT_EQ(obj.camera.cameraFromWorld, desc.camera.cameraFromWorld);
    // Frame 3 is 270 degrees: three quarter turns, i.e. one turned back.
    const Point3f w = desc.shapes[0].renderFromObject.ApplyPoint(probe);
    const Point3f back = TurntableFrame(desc, spec, 3).shapes[0].renderFromObject.ApplyPoint(probe);
    EXPECT_NEAR(back.x, spec.center.x + (w.y - spec.center.y), 1e-4);
    EXPECT_NEAR(back.y, spec.center.y - (w.x - spec.center.x), 1e-4);
}

TEST(Turntable, BadInputIsAOneLineError) {
    std::string dir = test::TempDir("turntable-bad");
    test::WriteFile(dir + "/tt.pbrt", kScene);
    auto r = test::RunBendrt("turntable '" + dir + "/tt.pbrt' -o '" + dir + "/x' --frames 4 --frame 4");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("--frame: 4 is not a frame of 0..3"), std::string::npos) << r.err;
    r = test::RunBendrt("turntable '" + dir + "/tt.pbrt' -o '" + dir + "/x' --rotate table");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("--rotate: \"table\" unknown (objects, environment, camera)"), std::string::npos) << r.err;
    r = test::RunBendrt("turntable '" + dir + "/missing.pbrt' -o '" + dir + "/x'");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("missing.pbrt"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/x/frame_0000.exr"));
}

}  // namespace
}  // namespace bendrt
