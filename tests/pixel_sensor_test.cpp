// pbrt-v4's pixel sensor (film "iso", "whitebalance", the camera's shutter interval): the
// imaging ratio scales the image, D65's temperature balances to (nearly) nothing, and a white
// surface under a blackbody light comes out neutral when balanced for that temperature.
#include <gtest/gtest.h>

#include "renderer/film/pixel_sensor.h"
#include "renderer/render/render_scene.h"
#include "renderer/scene/parser.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

std::string Scene(const std::string &film, const std::string &camera, const std::string &light) {
    return "LookAt 0 0 5  0 0 0  0 1 0\nCamera \"orthographic\" \"float screenwindow\" [-1 1 -1 1] " + camera +
           "\nSampler \"zsobol\" \"integer pixelsamples\" 16\nIntegrator \"path\" \"integer maxdepth\" 1\n"
           "PixelFilter \"box\"\nFilm \"rgb\" \"integer xresolution\" 8 \"integer yresolution\" 8 " + film +
           "\nWorldBegin\nLightSource \"distant\" \"point3 from\" [0 0 5] \"point3 to\" [0 0 0] " + light +
           "\nMaterial \"diffuse\" \"rgb reflectance\" [0.5 0.5 0.5]\n"
           "Shape \"trianglemesh\" \"point3 P\" [-2 -2 0 2 -2 0 2 2 0 -2 2 0] \"integer indices\" [0 1 2 0 2 3]\n";
}
RGB Mean(const std::string &text) {
    test::CaptureDiagnostics quiet;
    auto img = test::RenderSceneText(text);
    return img.Mean(0, 0, img.width, img.height);
}

TEST(PixelSensor, ImagingRatioIsExposureTimeTimesIsoOver100) {
    const std::string white = "\"rgb L\" [1 1 1]";
    const RGB base = Mean(Scene("", "", white));
    EXPECT_NEAR(base.g, 0.5 / Pi, 1e-3);
    EXPECT_NEAR(Mean(Scene("\"float iso\" 400", "", white)).g / base.g, 4, 1e-4);
    EXPECT_NEAR(Mean(Scene("", "\"float shutteropen\" 0.25 \"float shutterclose\" 0.75", white)).g / base.g, 0.5, 1e-4);
    auto e = test::ErrorsOf([&] {
        RenderScene s(ParseSceneString(Scene("", "\"float shutterclose\" 0", white), "s.pbrt", "."), RenderOptions{});
    });
    ASSERT_EQ(e.size(), 1u);
    EXPECT_NE(e[0].find("the exposure time"), std::string::npos) << e[0];
}

TEST(PixelSensor, WhiteBalanceAdaptsTheIlluminantsWhiteToD65) {
    // pbrt-v4's 6500 K (with its c2 correction, a CCT of 6504 K) is D65 itself.
    auto d65 = IlluminantChromaticity(6500);
    EXPECT_NEAR(d65[0], 0.3127, 3e-4);
    EXPECT_NEAR(d65[1], 0.3290, 3e-4);
    ParameterDictionary film = ParseParameterList("\"float whitebalance\" 6500", "f");
    PixelSensor s = CreatePixelSensor(film, 1, FileLoc{});
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(s.balance[size_t(i)], i % 4 == 0 ? 1 : 0, 2e-3) << i;
    // A warm light balanced for its own temperature renders a grey surface grey; unbalanced it is orange.
    for (int kelvin : {2700, 3500}) {
        // The same correction pbrt-v4 applies: the light's blackbody at the corrected temperature.
        const std::string light = "\"blackbody L\" [" + std::to_string(kelvin * 1.4388 / 1.4380) + "]";
        RGB warm = Mean(Scene("", "", light));
        EXPECT_GT(warm.r, 1.5f * warm.b) << kelvin;
        RGB balanced = Mean(Scene("\"float whitebalance\" " + std::to_string(kelvin), "", light));
        EXPECT_NEAR(balanced.r / balanced.g, 1, 0.01) << kelvin;
        EXPECT_NEAR(balanced.b / balanced.g, 1, 0.01) << kelvin;
    }
}

}  // namespace
}  // namespace bendrt
