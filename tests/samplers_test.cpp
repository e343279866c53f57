// pbrt-v4's halton and paddedsobol samplers: Halton indices land in their pixel (the first two
// radical inverses, scaled by 2^j and 3^k, give back the pixel modulo the scales), later dimensions are uniform
// whatever the randomisation, padded Sobol' pairs are (0,2)-nets under every scrambling, and
// both samplers render the white furnace's exact value.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "renderer/samplers/halton_sampler.h"
#include "renderer/samplers/padded_sobol_sampler.h"
#include "renderer/samplers/blue_noise_construction.h"
#include "renderer/samplers/pmj02_construction.h"
#include "renderer/samplers/pmj02bn_sampler.h"
#include "renderer/samplers/sampler_tables.h"
#include "renderer/samplers/sobol_sampler.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

TEST(HaltonSampler, IndicesLandInTheirPixelAndDimensionsAreUniform) {
    for (auto r : {HaltonRandomization::None, HaltonRandomization::PermuteDigits, HaltonRandomization::Owen}) {
        HaltonSampler s(32, Point2i{64, 50}, r, 3);  // scales 2^6 = 64 and 3^4 = 81
        for (Point2i p : {Point2i{5, 7}, Point2i{63, 49}, Point2i{0, 0}, Point2i{200, 131}}) {
            // values[d][i]: dimension d (the 1D draws after the pixel's two) of sample i.
            std::vector<std::vector<float>> values(20);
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
                    values[size_t(d)].push_back(v);
                }
            }
            // A pixel's sample indices step by 2^6 3^4, prime to dimension d's base b = Prime(d + 2):
            // the first n = b^k <= 32 of them end in every k-digit suffix once, so their radical
            // inverses — also digit-permuted or Owen-scrambled — fall one in each stratum of 1/n.
            for (int d = 0; d < 20; ++d) {
                const int b = HaltonSampler::Prime(d + 2);
                int n = 1;
                while (n * b <= 32) n *= b;
                std::vector<int> strata(size_t(n), 0);
                for (int i = 0; i < n; ++i) ++strata[size_t(values[size_t(d)][size_t(i)] * n)];
                for (int c : strata) ASSERT_EQ(c, 1) << "dimension " << d << " (base " << b << "), " << n << " strata";
            }
        }
    }
}

// The digit-permuted radical inverses as the plain per-digit loop (pbrt-v4's) computed them before
// the sampler's table-driven version replaced it: indices below and above 2^32 (the two
// division paths), small bases (every one of 24 digits permuted, zeros above the index's own
// included) and large ones. Exact equality: a path's samples must not change with the speed-up.
TEST(HaltonSampler, PermutedDigitsMatchThePerDigitLoop) {
    struct Case {
        Point2i res;
        int sampleIndex, dimension;
        float expected;
    };
    const Case cases[] = {
#include "tests/golden/halton_permuted.inc"
    };
    for (const Case &c : cases) {
        HaltonSampler s(16, c.res, HaltonRandomization::PermuteDigits, 7);
        s.StartPixelSample(Point2i{0, 0}, c.sampleIndex, c.dimension);
        const float v = s.Get1D();
        EXPECT_EQ(v, c.expected) << "sample " << c.sampleIndex << " dimension " << c.dimension;
    }
}

// Every elementary interval of volume 1/n (shapes 1xn ... nx1) holds exactly one point.
template <typename P> void ExpectZeroTwoNet(const std::vector<P> &pts) {
    const int n = int(pts.size());
    for (int bx = 1; bx <= n; bx *= 2) {
        int by = n / bx;
        std::vector<int> cells(size_t(n), 0);
        for (const P &p : pts) ++cells[size_t(int(p.x * bx) * by + int(p.y * by))];
        for (int c : cells) ASSERT_EQ(c, 1) << bx << "x" << by;
    }
}

TEST(PaddedSobolSampler, EveryDimensionPairIsAZeroTwoNet) {
    for (auto r : {SobolRandomization::None, SobolRandomization::PermuteDigits, SobolRandomization::FastOwen,
                   SobolRandomization::Owen}) {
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

// The generator matrices against SciPy's Sobol' (tests/golden/make_sobol_golden.py): the first
// 512 points in 13 dimensions up to 1023 are the same set (SciPy emits them in Gray-code order).
TEST(SobolSequence, MatricesMatchSciPysJoeKuoPoints) {
    std::ifstream in(test::SourceDir() + "/tests/golden/sobol_golden.json");
    ASSERT_TRUE(in) << "tests/golden/sobol_golden.json";
    auto golden = nlohmann::json::parse(in);
    std::vector<int> dims = golden["dimensions"].get<std::vector<int>>();
    std::multiset<std::vector<uint64_t>> expected, ours;
    for (const auto &p : golden["points"]) expected.insert(p.get<std::vector<uint64_t>>());
    for (uint64_t i = 0; i < golden["count"].get<uint64_t>(); ++i) {
        std::vector<uint64_t> p;
        for (int d : dims) p.push_back(SobolSampleBits(i, d));
        ours.insert(p);
    }
    EXPECT_TRUE(ours == expected);
    // A point of its own: index 5 (binary 101) is columns 0 and 2 of each matrix.
    for (int d : {0, 1, 600})
        EXPECT_EQ(SobolSampleBits(5, d), SobolMatrixColumn(d, 0) ^ SobolMatrixColumn(d, 2));
    EXPECT_EQ(SobolMatrixColumn(0, 51), 0u);  // van der Corput: bit 51 is below 32-bit precision
}

// Over every pixel of an 8x5 image (scale 8) and 4 samples each, the sampler visits each of the
// first 8*8*4 Sobol' indices exactly once where the pixel exists, each index's film position
// lies in its pixel, and every dimension alone is stratified (one value per 1/256) over the
// whole 8x8 square whatever the randomisation.
TEST(SobolSampler, PixelsPartitionTheSequenceAndDimensionsStayStratified) {
    for (auto r : {SobolRandomization::None, SobolRandomization::PermuteDigits, SobolRandomization::FastOwen,
                   SobolRandomization::Owen}) {
        SobolSampler s(4, Point2i{8, 5}, r, 11);
        std::set<uint64_t> indices;
        std::vector<std::vector<int>> strata(6, std::vector<int>(256, 0));
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 8; ++x)
                for (int i = 0; i < 4; ++i) {
                    s.StartPixelSample({x, y}, i, 0);
                    uint64_t idx = s.SobolIndex();
                    ASSERT_LT(idx, 256u);
                    indices.insert(idx);
                    EXPECT_EQ(int(SobolSampleBits(idx, 0) >> 29), x);
                    EXPECT_EQ(int(SobolSampleBits(idx, 1) >> 29), y);
                    Point2f o = s.GetPixel2D();
                    EXPECT_NEAR(o.x, SobolSampleBits(idx, 0) * 0x1p-32 * 8 - x, 1e-6);
                    ASSERT_TRUE(o.y >= 0 && o.y < 1);
                    for (int d = 0; d < 6; ++d) ++strata[size_t(d)][size_t(s.Get1D() * 256)];
                }
        EXPECT_EQ(indices.size(), 256u);
        for (const auto &st : strata)
            for (int c : st) ASSERT_EQ(c, 1);
    }
    // Dimensions wrap to 2 after 1023, as pbrt-v4's do; the index is 52 bits at most.
    SobolSampler s(1, Point2i{4, 4}, SobolRandomization::None, 0);
    s.StartPixelSample({1, 2}, 0, 1024);
    float a = s.Get1D();
    s.StartPixelSample({1, 2}, 0, 2);
    EXPECT_EQ(a, s.Get1D());
    EXPECT_THROW(SobolSampler(1 << 10, Point2i{1 << 22, 8}, SobolRandomization::None, 0), std::invalid_argument);
}

// Mean distance to the nearest neighbour (torus), in units of the mean spacing 1/sqrt(n).
double MeanNearestNeighbour(const std::vector<FixedPoint2> &p, size_t n) {
    double sum = 0;
    for (size_t a = 0; a < n; ++a) {
        double best = 1e9;
        for (size_t b = 0; b < n; ++b) {
            if (a == b) continue;
            double dx = int32_t(p[a].x - p[b].x) * 0x1p-32, dy = int32_t(p[a].y - p[b].y) * 0x1p-32;
            best = std::min(best, dx * dx + dy * dy);
        }
        sum += std::sqrt(best);
    }
    return sum / double(n) * std::sqrt(double(n));
}

// The construction with fresh seeds: every power-of-two prefix is a (0,2)-net, with and without
// the blue-noise candidates, and the candidates push the nearest neighbours apart.
TEST(Pmj02Construction, PrefixesAreNetsAndCandidatesSpreadThePoints) {
    double plain = 0, blue = 0;
    for (uint64_t seed : {1u, 2u, 3u, 4u}) {
        auto p = GeneratePmj02bn(1024, seed, 1), q = GeneratePmj02bn(1024, seed, 12);
        EXPECT_EQ(Pmj02NetPrefixLog2(p), 10);
        EXPECT_EQ(Pmj02NetPrefixLog2(q), 10);
        plain += MeanNearestNeighbour(p, 256);
        blue += MeanNearestNeighbour(q, 256);
    }
    // Measured: 0.68 vs 0.63 mean spacings (the (0,2) conditions leave only the jitter free).
    EXPECT_GT(blue, 1.04 * plain) << blue << " vs " << plain;
    // The checker itself: a point moved into an occupied interval breaks the net from there on.
    auto p = GeneratePmj02bn(64, 9, 1);
    p[5] = p[4];
    EXPECT_EQ(Pmj02NetPrefixLog2(p), 2);
    EXPECT_THROW(GeneratePmj02bn(48, 1), std::invalid_argument);
}

// The build-time tables are (0,2)-sequences; a pixel tile's film samples are one net between
// the tile's pixels and a net within each pixel; 1D samples are stratified.
TEST(Pmj02bnSampler, PixelTilesAndPixelsAreNets) {
    for (int set = 0; set < kPmj02bnSets; ++set) {
        std::vector<FixedPoint2> pts(static_cast<size_t>(kPmj02bnSamplesPerSet));
        for (int i = 0; i < kPmj02bnSamplesPerSet; ++i) pts[size_t(i)] = {kPmj02bnTables[set][i][0], kPmj02bnTables[set][i][1]};
        EXPECT_EQ(1 << Pmj02NetPrefixLog2(pts), kPmj02bnSamplesPerSet) << "set " << set;
    }
    Pmj02bnSampler s(16, 5);
    const int tile = s.PixelTileSize();
    EXPECT_EQ(tile, 16);
    struct Point2d {
        double x, y;
    };
    std::vector<Point2d> all;  // in double: (py + u.y) / tile may round up to 1 in float
    for (int py = 0; py < tile; ++py)
        for (int px = 0; px < tile; ++px) {
            std::vector<Point2f> pixel;
            std::vector<float> xs;
            for (int i = 0; i < 16; ++i) {
                s.StartPixelSample({px + 3 * tile, py}, i, 0);  // tiles repeat across the image
                Point2f u = s.GetPixel2D();
                pixel.push_back(u);
                all.push_back({(px + double(u.x)) / tile, (py + double(u.y)) / tile});
                xs.push_back(s.Get1D());
                ASSERT_TRUE(s.Get2D().x < 1);
            }
            ExpectZeroTwoNet(pixel);
            std::sort(xs.begin(), xs.end());
            for (int i = 0; i < 16; ++i) ASSERT_EQ(int(xs[size_t(i)] * 16), i);
        }
    ExpectZeroTwoNet(all);
    EXPECT_THROW(Pmj02bnSampler(24, 0), std::invalid_argument);
}

// The blue-noise textures rank every pixel once, and their low frequencies are suppressed: the
// means of 8x8 blocks vary far less than the analytic 1/(12*64) of white noise. A fresh texture
// from the construction behaves the same, and thresholded sparse it keeps its points apart.
TEST(BlueNoise, TexturesRankEveryPixelOnceAndLackLowFrequencies) {
    const int r = kBlueNoiseResolution;
    auto blockMeanVariance = [&](auto value) {
        double s = 0, s2 = 0;
        int blocks = 0;
        for (int by = 0; by < r; by += 8)
            for (int bx = 0; bx < r; bx += 8) {
                double m = 0;
                for (int y = 0; y < 8; ++y)
                    for (int x = 0; x < 8; ++x) m += value(bx + x, by + y);
                m /= 64;
                s += m;
                s2 += m * m;
                ++blocks;
            }
        s /= blocks;
        return s2 / blocks - s * s;
    };
    const double white = 1.0 / (12.0 * 64);
    for (int t = 0; t < kBlueNoiseTextures; ++t) {
        std::set<float> values;
        for (int y = 0; y < r; ++y)
            for (int x = 0; x < r; ++x) values.insert(BlueNoise(t, {x, y}));
        EXPECT_EQ(values.size(), size_t(r * r)) << t;
        EXPECT_LT(blockMeanVariance([&](int x, int y) { return BlueNoise(t, {x, y}); }), 0.2 * white) << t;
    }
    auto ranks = VoidAndClusterRanks(32, 99);
    EXPECT_EQ(std::set<uint32_t>(ranks.begin(), ranks.end()).size(), 1024u);
    int minDist2 = 1 << 30;
    for (int a = 0; a < 1024; ++a)
        for (int b = a + 1; b < 1024; ++b)
            if (ranks[size_t(a)] < 64 && ranks[size_t(b)] < 64) {  // 1/16 of the pixels: spacing 4
                int dx = std::abs(a % 32 - b % 32), dy = std::abs(a / 32 - b / 32);
                dx = std::min(dx, 32 - dx);
                dy = std::min(dy, 32 - dy);
                minDist2 = std::min(minDist2, dx * dx + dy * dy);
            }
    EXPECT_GE(minDist2, 4);  // white noise would put some at distance 1
}

TEST(Pmj02bnSampler, TheFactoryRoundsAndRefusesSampleCounts) {
    test::CaptureDiagnostics diag;
    auto s = CreateSampler("pmj02bn", ParameterDictionary(), FileLoc(), Point2i{8, 8}, 12, -1);
    EXPECT_EQ(s->SamplesPerPixel(), 16);
    ASSERT_EQ(diag.lines.size(), 1u);
    EXPECT_NE(diag.lines[0].find("rounded up to 16"), std::string::npos) << diag.lines[0];
    auto e = test::ErrorsOf([&] { CreateSampler("pmj02bn", ParameterDictionary(), FileLoc(), Point2i{8, 8}, 8192, -1); });
    ASSERT_EQ(e.size(), 1u);
    EXPECT_NE(e[0].find("sobol"), std::string::npos) << e[0];
}

TEST(Samplers, HaltonAndPaddedSobolRenderTheFurnace) {
    for (const char *sampler : {"halton", "paddedsobol", "sobol", "pmj02bn"}) {
        test::CaptureDiagnostics quiet;
        auto img = test::RenderSceneText(std::string("LookAt 0 0 -5 0 0 0 0 1 0\nCamera \"perspective\" \"float fov\" 30\n"
                                                     "Sampler \"") + sampler + "\" \"integer pixelsamples\" 16\n"
                                         "Integrator \"path\" \"integer maxdepth\" 5\nPixelFilter \"box\"\n"
                                         "Film \"rgb\" \"integer xresolution\" 64 \"integer yresolution\" 64\nWorldBegin\n"
                                         "LightSource \"infinite\" \"rgb L\" [1 1 1]\n"
                                         "Material \"diffuse\" \"rgb reflectance\" [0.5 0.5 0.5]\nShape \"sphere\"\n");
        EXPECT_NEAR(img.Mean(24, 24, 40, 40).g, 0.5, 0.01) << sampler;
        // The background is the light itself, seen through four sampled wavelengths per sample
        // (colour noise: at most 9e-4 measured over the four samplers).
        EXPECT_NEAR(img.Mean(0, 0, 6, 6).g, 1, 2e-3) << sampler;
    }
}

}  // namespace
}  // namespace bendrt
