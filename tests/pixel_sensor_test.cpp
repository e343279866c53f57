// pbrt-v4's pixel sensor (film "iso", "whitebalance", "sensor", the camera's shutter interval):
// the imaging ratio scales the image, D65's temperature balances to (nearly) nothing, a white
// surface under a blackbody light comes out neutral when balanced for that temperature, and a
// camera's XYZ matrix fitted on the ColorChecker inverts a sensor constructed from the observer
// and reproduces the chart through the measured cameras.
#include <gtest/gtest.h>

#include <functional>

#include "core/camera_responses.h"
#include "core/cie_data.h"
#include "renderer/film/color_checker.h"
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
    auto d65 = SpectrumToXYZ(*CieIlluminantD(6500));
    EXPECT_NEAR(d65[0] / (d65[0] + d65[1] + d65[2]), 0.3127, 3e-4);
    EXPECT_NEAR(d65[1] / (d65[0] + d65[1] + d65[2]), 0.3290, 3e-4);
    ParameterDictionary film = ParseParameterList("\"float whitebalance\" 6500", "f");
    PixelSensor s = CreatePixelSensor(film, 1, FileLoc{});
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(s.XYZFromSensor()[size_t(i)], i % 4 == 0 ? 1 : 0, 2e-3) << i;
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

namespace bendrt {
namespace {

class LambdaSpectrum final : public Spectrum {
  public:
    explicit LambdaSpectrum(std::function<float(float)> f) : f_(std::move(f)) {}
    float operator()(float l) const override { return f_(l); }
    float MaxValue() const override { return 2; }

  private:
    std::function<float(float)> f_;
};

std::array<double, 3> Times(const Matrix3d &m, const std::array<double, 3> &v) { return Apply(m, v); }

TEST(CameraSensor, EveryCameraPbrtNamesIsTabulatedWithItsGreenPeakAt520nm) {
    const std::vector<std::string> pbrt = {
        "canon_eos_100d", "canon_eos_1dx_mkii", "canon_eos_200d", "canon_eos_200d_mkii", "canon_eos_5d",
        "canon_eos_5d_mkii", "canon_eos_5d_mkiii", "canon_eos_5d_mkiv", "canon_eos_5ds", "canon_eos_m",
        "hasselblad_l1d_20c", "nikon_d810", "nikon_d850", "sony_ilce_6400", "sony_ilce_7m3", "sony_ilce_7rm3",
        "sony_ilce_9"};
    EXPECT_EQ(CameraSensorNames().size(), pbrt.size());
    for (const auto &name : pbrt) {
        const CameraResponse *c = FindCameraResponse(name);
        ASSERT_NE(c, nullptr) << name;
        EXPECT_FLOAT_EQ((*c->rgb[1])(520), 1) << name;
        for (int l = 380; l <= 720; l += 10) EXPECT_LE((*c->rgb[1])(float(l)), 1.f) << name << " " << l;
        // Blue peaks in the blue, red in the red: the channels are not transposed.
        EXPECT_GT((*c->rgb[2])(450), (*c->rgb[0])(450)) << name;
        EXPECT_GT((*c->rgb[0])(600), (*c->rgb[2])(600)) << name;
        EXPECT_EQ(NamedSpectrum(name + "_g"), c->rgb[1]) << name;
    }
    EXPECT_EQ(FindCameraResponse("canon_eos_1d"), nullptr);
}

TEST(CameraSensor, FitRecoversTheMatrixOfASensorThatIsAMixOfTheObserver) {
    // Ground truth constructed: a camera whose curves are A (x-bar, y-bar, z-bar). Under the output's
    // own illuminant the 24 training swatches are then exactly linear in XYZ, so the least-squares
    // fit must be A's inverse, and the sensor sees every spectrum as the observer does.
    const double A[3][3] = {{0.8, 0.3, 0.1}, {0.2, 0.9, 0.1}, {0.05, 0.1, 1.0}};
    auto channel = [&](int c) {
        return LambdaSpectrum([&A, c](float l) {
            return float(A[c][0] * CieX(l) + A[c][1] * CieY(l) + A[c][2] * CieZ(l));
        });
    };
    const LambdaSpectrum r = channel(0), g = channel(1), b = channel(2);
    const LambdaSpectrum d65([](float l) { return float(RGBColorSpace::SRGB().Illuminant(l)); });
    const PixelSensor s = PixelSensor::Camera(r, g, b, d65, 1);
    const LambdaSpectrum probe([](float l) { return 0.2f + 0.6f * std::sin(l / 40.f) * std::sin(l / 40.f); });
    const auto xyz = Times(s.XYZFromSensor(), s.SensorResponse(probe)), ref = SpectrumToXYZ(probe);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(xyz[size_t(c)] / ref[size_t(c)], 1, 1e-4) << c;
    // A camera that is the observer itself (A = I) gives (nearly) the identity: nothing to correct.
    const LambdaSpectrum x([](float l) { return CieX(l); }), y([](float l) { return CieY(l); }),
        z([](float l) { return CieZ(l); });
    const PixelSensor id = PixelSensor::Camera(x, y, z, d65, 1);
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(id.XYZFromSensor()[size_t(i)], i % 4 == 0 ? 1 : 0, 1e-4) << i;
}

TEST(CameraSensor, MeasuredCamerasReproduceTheChartUnderDaylight) {
    // The fit is least squares over real curves, so not exact: under D65 each swatch's XYZ through
    // a camera is within a few percent of the observer's (relative to the white's Y), and white is
    // white. An unfitted matrix (the identity) is off by tens of percent.
    const auto d65 = CieIlluminantD(6500);
    for (const std::string name : {"canon_eos_100d", "canon_eos_5d_mkiv", "nikon_d850", "sony_ilce_7m3"}) {
        const CameraResponse *c = FindCameraResponse(name);
        const PixelSensor cam = PixelSensor::Camera(*c->rgb[0], *c->rgb[1], *c->rgb[2], *d65, 1);
        double worst = 0, identityWorst = 0;
        for (int i = 0; i < kColorCheckerSwatches; ++i) {
            const LambdaSpectrum lit([&, i](float l) { return ColorCheckerReflectance(i)(l) * (*d65)(l); });
            const auto raw = cam.SensorResponse(lit);
            const auto xyz = Times(cam.XYZFromSensor(), raw), ref = SpectrumToXYZ(lit);
            const double white = SpectrumToY(*d65);
            for (int k = 0; k < 3; ++k) {
                worst = std::max(worst, std::abs(xyz[size_t(k)] - ref[size_t(k)]) / white);
                identityWorst = std::max(identityWorst, std::abs(raw[size_t(k)] - ref[size_t(k)]) / white);
            }
        }
        EXPECT_LT(worst, 0.03) << name;
        EXPECT_GT(identityWorst, 0.1) << name;
    }
}

TEST(CameraSensor, RendersGreyGreyUnderTheLightItIsBalancedFor) {
    // pbrt-v4's defaults: a camera balances for 6500 K unless told otherwise.
    for (const std::string sensor : {"canon_eos_100d", "nikon_d850"}) {
        const std::string film = "\"string sensor\" \"" + sensor + "\"";
        const RGB daylight = Mean(Scene(film, "", "\"spectrum L\" \"stdillum-D65\""));
        EXPECT_NEAR(daylight.g, 0.5 / Pi, 0.5 / Pi * 0.02) << sensor;  // the observer's brightness
        EXPECT_NEAR(daylight.r / daylight.g, 1, 0.02) << sensor;
        EXPECT_NEAR(daylight.b / daylight.g, 1, 0.02) << sensor;
        const std::string light = "\"blackbody L\" [" + std::to_string(3000 * 1.4388 / 1.4380) + "]";
        const RGB warm = Mean(Scene(film, "", light));
        EXPECT_GT(warm.r, 1.5f * warm.b) << sensor;
        const RGB balanced = Mean(Scene(film + " \"float whitebalance\" 3000", "", light));
        EXPECT_NEAR(balanced.r / balanced.g, 1, 0.05) << sensor;
        EXPECT_NEAR(balanced.b / balanced.g, 1, 0.05) << sensor;
    }
}

TEST(CameraSensor, BalancesLikeTheObserverBalancedForTheSameLight) {
    // Without Monte Carlo: the chart's neutrals (white, neutral 5, black are swatches 18, 21, 23;
    // not exactly flat) lit by the white-balance illuminant, through each camera and its fitted
    // matrix, match the cie1931 observer white-balanced for the same illuminant, to the fit's
    // accuracy (a least-squares fit over all 24 swatches does not pin the neutrals exactly).
    const RGBColorSpace &cs = RGBColorSpace::SRGB();
    for (const auto &name : CameraSensorNames()) {
        for (int kelvin : {3000, 4500, 6500}) {
            const std::string wb = " \"float whitebalance\" " + std::to_string(kelvin);
            const PixelSensor cam =
                CreatePixelSensor(ParseParameterList("\"string sensor\" \"" + name + "\"" + wb, "f"), 1, FileLoc{});
            const PixelSensor eye = CreatePixelSensor(ParseParameterList(wb, "f"), 1, FileLoc{});
            const auto white = CieIlluminantD(float(kelvin));
            for (int swatch : {18, 21}) {
                const LambdaSpectrum lit([&](float l) { return ColorCheckerReflectance(swatch)(l) * (*white)(l); });
                const RGB c = cs.ToRGB(Times(cam.XYZFromSensor(), cam.SensorResponse(lit)));
                const RGB e = cs.ToRGB(Times(eye.XYZFromSensor(), eye.SensorResponse(lit)));
                // Measured: within 3.4% (blue, 3000 K), 1.7% at 6500 K.
                EXPECT_NEAR(c.r / e.r, 1, 0.04) << name << " " << kelvin << " " << swatch;
                EXPECT_NEAR(c.g / e.g, 1, 0.04) << name << " " << kelvin << " " << swatch;
                EXPECT_NEAR(c.b / e.b, 1, 0.04) << name << " " << kelvin << " " << swatch;
            }
        }
    }
}

TEST(CameraSensor, AnUnknownSensorIsAnErrorAtItsParameter) {
    auto e = test::ErrorsOf([&] {
        RenderScene s(ParseSceneString(Scene("\"string sensor\" \"canon_eos_1d\"", "", "\"rgb L\" [1 1 1]"), "s.pbrt", "."),
                      RenderOptions{});
    });
    ASSERT_EQ(e.size(), 1u);
    EXPECT_NE(e[0].find("s.pbrt:6:"), std::string::npos) << e[0];
    EXPECT_NE(e[0].find("unknown sensor \"canon_eos_1d\""), std::string::npos) << e[0];
}

}  // namespace
}  // namespace bendrt
