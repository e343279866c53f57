// Analytic scenes: scenes/tests/*.pbrt carry "# expect x0 y0 x1 y1 R G B tolerance" lines;
// adding a case means writing a scene (Nori's habit), not C++.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/test_util.h"

namespace bendrt {
namespace {

struct Expectation {
    int x0, y0, x1, y1;
    RGB value;
    float tolerance;
};

std::vector<std::string> AnalyticScenes() {
    std::vector<std::string> r;
    for (const auto &e : std::filesystem::directory_iterator(test::SourceDir() + "/scenes/tests"))
        if (e.path().extension() == ".pbrt") r.push_back(e.path().string());
    std::sort(r.begin(), r.end());
    return r;
}

std::vector<Expectation> ReadExpectations(const std::string &path) {
    std::ifstream in(path);
    std::string line;
    std::vector<Expectation> r;
    while (std::getline(in, line)) {
        if (line.rfind("# expect ", 0) != 0) continue;
        std::istringstream s(line.substr(9));
        Expectation e;
        if (s >> e.x0 >> e.y0 >> e.x1 >> e.y1 >> e.value.r >> e.value.g >> e.value.b >> e.tolerance) r.push_back(e);
    }
    return r;
}

class AnalyticScene : public ::testing::TestWithParam<std::string> {};

// In the RGB basis the transport is exact to the stated tolerance. Spectrally, each sample
// estimates XYZ from four wavelengths (colour noise) and RGB values pass through the
// RGB-to-spectrum round trip (within 1% for saturated colours): measured at most 1.4% of the
// value plus 6e-4 over these scenes, allowed 2% plus 2e-3.
TEST_P(AnalyticScene, RegionsHaveTheirExpectedRadiance) {
    auto expectations = ReadExpectations(GetParam());
    ASSERT_FALSE(expectations.empty()) << "no '# expect' lines";
    test::CaptureDiagnostics quiet;
    for (bool rgbBasis : {true, false}) {
        auto img = test::RenderSceneFile(GetParam(), 2, 0, rgbBasis);
        EXPECT_EQ(img.stats.nonFiniteSamples, 0u);
        for (const auto &e : expectations) {
            RGB m = img.Mean(e.x0, e.y0, e.x1, e.y1);
            for (int c = 0; c < 3; ++c) {
                float tolerance = e.tolerance + (rgbBasis ? 0.f : 0.02f * std::abs(e.value[c]) + 2e-3f);
                EXPECT_NEAR(m[c], e.value[c], tolerance) << (rgbBasis ? "RGB basis" : "spectral") << ", region " << e.x0
                                                         << " " << e.y0 << " " << e.x1 << " " << e.y1 << " channel " << c;
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, AnalyticScene, ::testing::ValuesIn(AnalyticScenes()), [](const auto &info) {
    std::string n = std::filesystem::path(info.param).stem().string();
    for (char &c : n) if (!std::isalnum((unsigned char)c)) c = '_';
    return n;
});

TEST(Determinism, SameSeedSameImageWithOneAndTwoThreads) {
    std::string scene = test::SourceDir() + "/scenes/cornell.pbrt";
    auto desc = ParseSceneFile(scene);
    RenderOptions opt;
    opt.spp = 4;
    opt.quiet = true;
    opt.crop = std::array<float, 4>{0.3f, 0.6f, 0.1f, 0.4f};
    RenderScene rs(desc, opt);
    std::vector<std::vector<RGB>> images;
    for (int threads : {1, 2, 2}) {
        const float crop[4] = {rs.CropWindow()[0], rs.CropWindow()[1], rs.CropWindow()[2], rs.CropWindow()[3]};
        Film film(rs.Resolution(), crop);
        RenderImage(rs, film, threads, true);
        std::vector<RGB> px;
        for (int y = film.Bounds().y0; y < film.Bounds().y1; ++y)
            for (int x = film.Bounds().x0; x < film.Bounds().x1; ++x) px.push_back(film.GetPixel(x, y));
        images.push_back(px);
    }
    ASSERT_EQ(images[0].size(), images[1].size());
    for (size_t i = 0; i < images[0].size(); ++i) {
        ASSERT_EQ(std::memcmp(&images[0][i], &images[1][i], sizeof(RGB)), 0) << "pixel " << i;
        ASSERT_EQ(std::memcmp(&images[1][i], &images[2][i], sizeof(RGB)), 0) << "pixel " << i;
    }
}

TEST(Determinism, DifferentSeedsGiveDifferentNoise) {
    auto render = [](int seed) {
        auto desc = ParseSceneFile(test::SourceDir() + "/scenes/cornell.pbrt");
        RenderOptions opt;
        opt.spp = 1;
        opt.seed = seed;
        opt.crop = std::array<float, 4>{0.4f, 0.5f, 0.4f, 0.5f};
        RenderScene rs(desc, opt);
        const float crop[4] = {rs.CropWindow()[0], rs.CropWindow()[1], rs.CropWindow()[2], rs.CropWindow()[3]};
        Film film(rs.Resolution(), crop);
        RenderImage(rs, film, 2, true);
        return film.GetPixel(film.Bounds().x0 + 3, film.Bounds().y0 + 3);
    };
    EXPECT_NE(render(1), render(2));
}

}  // namespace
}  // namespace bendrt
