// pbrt-v4's halton and paddedsobol samplers: Halton indices land in their pixel (the first two
// radical inverses, scaled by 2^j and 3^k, give back the pixel modulo the scales), later dimensions are uniform
// whatever the randomisation, padded Sobol' pairs are (0,2)-nets under every scrambling, and
// both samplers render the white furnace's exact value.
#include <gtest/gtest.h>

#include "renderer/samplers/halton_sampler.h"
#include "renderer/samplers/padded_sobol_sampler.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

TEST(HaltonSampler, IndicesLandInTheirPixelAndDimensionsAreUniform) {
    for (auto r : {HaltonRandomization::None, HaltonRandomization::PermuteDigits, HaltonRandomization::Owen}) {
        HaltonSampler s(32, Point2i{64, 50}, r, 3);  // scales 2^6 = 64 and 3^4 = 81
        for (Point2i p : {Point2i{5, 7}, Point2i{63, 49}, Point2i{0, 0}, Point2i{200, 131}}) {
            std::vector<int> counts(10, 0);
            for (int i = 0; i < 32; ++i) {
                s.StartPixelSample(p, i, 0);
                uint64_t h = s.HaltonIndex();
                EXPECT_EQ(int(HaltonSampler::RadicalInverse(0, h) * 64), p.x % 128 % 64);
                EXPECT_EQ(int(HaltonSampler::RadicalInverse(1, h) * 81), p.y % 128 % 81);
                Point2f o = s.GetPixel2D();
                EXPECT_NEAR(o.x, HaltonSampler::RadicalInverse(0, h) * 64 - p.x % 128 % 64, 1e-4);
                EXPECT_NEAR(o.y, HaltonSampler::RadicalInverse(1, h) * 81 - p.y % 128 % 81, 1e-3);
                for (int d = 0; d < 20; ++d) {
                    float v = s.Get1D();
                    ASSERT_TRUE(v >= 0 && v < 1);
                    ++counts[size_t(v * 10)];
                }
            }
            for (int c : counts) EXPECT_NEAR(c, 64, 30);  // 640 values in 10 bins
        }
    }
}

// Every elementary interval of volume 1/64 (shapes 1x64 ... 64x1) holds exactly one point.
void ExpectZeroTwoNet(const std::vector<Point2f> &pts) {
    const int n = int(pts.size());
    for (int bx = 1; bx <= n; bx *= 2) {
        int by = n / bx;
        std::vector<int> cells(size_t(n), 0);
        for (const Point2f &p : pts) ++cells[size_t(int(p.x * bx) * by + int(p.y * by))];
        for (int c : cells) ASSERT_EQ(c, 1) << bx << "x" << by;
    }
}

TEST(PaddedSobolSampler, EveryDimensionPairIsAZeroTwoNet) {
    for (auto r : {SobolRandomization::None, SobolRandomization::PermuteDigits, SobolRandomization::FastOwen}) {
        PaddedSobolSampler s(64, r, 9);
        for (int dim : {0, 2, 7}) {
            std::vector<Point2f> pts;
            std::vector<float> xs;
            for (int i = 0; i < 64; ++i) {
                s.StartPixelSample({3, 4}, i, dim);
                pts.push_back(s.Get2D());
                s.StartPixelSample({3, 4}, i, dim);
                xs.push_back(s.Get1D());
            }
            ExpectZeroTwoNet(pts);
            std::sort(xs.begin(), xs.end());
            for (int i = 0; i < 64; ++i) ASSERT_EQ(int(xs[size_t(i)] * 64), i);  // 1D: one per stratum
        }
    }
}

TEST(Samplers, HaltonAndPaddedSobolRenderTheFurnace) {
    for (const char *sampler : {"halton", "paddedsobol", "sobol"}) {
        test::CaptureDiagnostics quiet;
        auto img = test::RenderSceneText(std::string("LookAt 0 0 -5 0 0 0 0 1 0\nCamera \"perspective\" \"float fov\" 30\n"
                                                     "Sampler \"") + sampler + "\" \"integer pixelsamples\" 16\n"
                                         "Integrator \"path\" \"integer maxdepth\" 5\nPixelFilter \"box\"\n"
                                         "Film \"rgb\" \"integer xresolution\" 64 \"integer yresolution\" 64\nWorldBegin\n"
                                         "LightSource \"infinite\" \"rgb L\" [1 1 1]\n"
                                         "Material \"diffuse\" \"rgb reflectance\" [0.5 0.5 0.5]\nShape \"sphere\"\n");
        EXPECT_NEAR(img.Mean(24, 24, 40, 40).g, 0.5, 0.01) << sampler;
        EXPECT_NEAR(img.Mean(0, 0, 6, 6).g, 1, 1e-6) << sampler;
    }
}

}  // namespace
}  // namespace bendrt
