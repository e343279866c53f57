// matgen: deterministic bytes, masks consistent with the maps, and lattices that reproduce
// the patterns' autocorrelation peaks (computed with FFTW).
#include <gtest/gtest.h>

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "materials/procedural/near_regular_pattern.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

class MatgenTest : public ::testing::TestWithParam<std::string> {};

TEST_P(MatgenTest, SameSeedSameBytesAndOtherSeedOtherBytes) {
    std::string dir = test::TempDir("matgen-det-" + GetParam());
    for (const char *run : {"a", "b", "c"}) {
        std::string seed = std::string(run) == "c" ? "9" : "4";
        std::filesystem::create_directories(dir + "/" + run);
        auto r = test::RunBendrt("matgen " + GetParam() + " --quiet --size 64 --seed " + seed + " -o '" + dir + "/" + run +
                                 "/m.exr'");
        ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    for (const char *ext : {".exr", ".mask.png", ".json"}) {
        EXPECT_TRUE(test::ReadFile(dir + "/a/m" + ext) == test::ReadFile(dir + "/b/m" + ext)) << ext << " differs";
        EXPECT_FALSE(test::ReadFile(dir + "/a/m" + ext).empty());
    }
    EXPECT_TRUE(test::ReadFile(dir + "/a/m.exr") != test::ReadFile(dir + "/c/m.exr")) << "another seed gives the same maps";
}

TEST_P(MatgenTest, MaskIsConsistentWithTheMaps) {
    auto pattern = CreatePattern(GetParam());
    MatgenOptions o;
    o.size = 96;
    MatgenResult r = GenerateNearRegular(*pattern, o);
    const TextureStack &s = r.maps->Stack();
    int rs = s.FindPlane("Rs.R"), rd = s.FindPlane("Rd.R");
    int full = 0, empty = 0;
    for (size_t i = 0; i < r.mask.size(); ++i) {
        float a = r.mask[i];
        ASSERT_GE(a, 0.f);
        ASSERT_LE(a, 1.f);
        // Rs carries no noise: it is exactly the coverage-weighted blend of the two regions.
        ASSERT_NEAR(s.Plane(rs)[i], a * r.foreground.Rs.r + (1 - a) * r.background.Rs.r, 1e-6f) << "texel " << i;
        const float noise = pattern->ColourNoise() + 1e-6f;
        if (a == 1) {
            ++full;
            ASSERT_NEAR(s.Plane(rd)[i], r.foreground.Rd.r, noise * r.foreground.Rd.r + 1e-6f);
        } else if (a == 0) {
            ++empty;
            ASSERT_NEAR(s.Plane(rd)[i], r.background.Rd.r, noise * r.background.Rd.r + 1e-6f);
        }
    }
    EXPECT_GT(full, 50);
    EXPECT_GT(empty, 50);
}

// Circular autocorrelation of a mean-free plane, by FFTW: AC = IFFT(|FFT(x)|^2).
std::vector<float> Autocorrelation(std::vector<float> x, int w) {
    double mean = 0;
    for (float v : x) mean += v;
    mean /= double(x.size());
    for (float &v : x) v -= float(mean);
    int wc = w / 2 + 1;
    std::vector<fftwf_complex> spec(size_t(w) * wc);
    std::vector<float> out(x.size());
    fftwf_plan fwd = fftwf_plan_dft_r2c_2d(w, w, x.data(), spec.data(), FFTW_ESTIMATE);
    fftwf_execute(fwd);
    for (auto &c : spec) {
        c[0] = c[0] * c[0] + c[1] * c[1];
        c[1] = 0;
    }
    fftwf_plan inv = fftwf_plan_dft_c2r_2d(w, w, spec.data(), out.data(), FFTW_ESTIMATE);
    fftwf_execute(inv);
    fftwf_destroy_plan(fwd);
    fftwf_destroy_plan(inv);
    return out;
}

TEST_P(MatgenTest, LatticeReproducesTheAutocorrelationPeaks) {
    auto pattern = CreatePattern(GetParam());
    MatgenOptions o;
    o.size = 256;
    o.bulge = 0;
    o.fold = 0;
    o.noise = 0;
    MatgenResult r = GenerateNearRegular(*pattern, o);
    const int w = o.size;
    // The foreground coverage is what every pattern repeats (steel's maps are all flat means).
    auto ac = Autocorrelation(r.mask, w);
    auto at = [&](int x, int y) { return ac[size_t(((y % w) + w) % w) * w + ((x % w) + w) % w]; };
    float zero = at(0, 0);
    ASSERT_GT(zero, 0);
    for (Vector2f a : {r.a1, r.a2}) {
        // The autocorrelation peaks within a texel of each lattice vector ...
        int cx = int(std::lround(a.x)), cy = int(std::lround(a.y));
        float best = -Infinity;
        int bx = 0, by = 0;
        for (int dy = -3; dy <= 3; ++dy)
            for (int dx = -3; dx <= 3; ++dx)
                if (at(cx + dx, cy + dy) > best) {
                    best = at(cx + dx, cy + dy);
                    bx = cx + dx;
                    by = cy + dy;
                }
        EXPECT_LE(std::hypot(bx - a.x, by - a.y), 1.5) << "peak at (" << bx << ", " << by << ")";
        EXPECT_GT(best / zero, 0.6f);
        // ... and half a lattice vector away it is well below the peak.
        EXPECT_LT(at(int(std::lround(a.x / 2)), int(std::lround(a.y / 2))), 0.9f * best);
    }
}

INSTANTIATE_TEST_SUITE_P(Patterns, MatgenTest, ::testing::Values("mesh", "knit", "steel", "leather", "tiles", "bricks"));

// The evaluation sets our own pipeline's assumptions do not describe (stroke_mask_eval_test.cpp).
MatgenResult Generate(const std::string &pattern, MatgenOptions o) {
    o.size = 128;
    return GenerateNearRegular(*CreatePattern(pattern), o);
}

std::vector<float> PlaneOf(const MatgenResult &r, const char *name) {
    auto p = r.maps->Stack().Plane(r.maps->Stack().FindPlane(name));
    return std::vector<float>(p.begin(), p.end());
}

TEST(Matgen, TexelNoiseIsIndependentPerTexelAndChannelWithTheAskedDeviation) {
    MatgenOptions o;
    o.noise = 0;  // no smooth noise: the per-texel factor is the only difference
    MatgenResult clean = Generate("tiles", o);
    o.texelNoise = 0.1f;
    MatgenResult noisy = Generate("tiles", o);
    // Relative deviation per channel (R_s: no clamping at this level), its mean and the
    // correlation with the right neighbour and with another channel.
    std::vector<std::vector<double>> ratio;
    for (const char *c : {"Rs.R", "Rs.G", "nu"}) {
        auto a = PlaneOf(clean, c), b = PlaneOf(noisy, c);
        std::vector<double> q(a.size());
        for (size_t i = 0; i < a.size(); ++i) q[i] = b[i] / a[i] - 1;
        ratio.push_back(q);
    }
    auto mean = [](const std::vector<double> &v) { double s = 0; for (double x : v) s += x; return s / v.size(); };
    auto corr = [&](const std::vector<double> &a, const std::vector<double> &b, size_t shift) {
        double ma = mean(a), mb = mean(b), sab = 0, saa = 0, sbb = 0;
        for (size_t i = 0; i + shift < a.size(); ++i) {
            sab += (a[i] - ma) * (b[i + shift] - mb);
            saa += (a[i] - ma) * (a[i] - ma);
            sbb += (b[i + shift] - mb) * (b[i + shift] - mb);
        }
        return sab / std::sqrt(saa * sbb);
    };
    for (const auto &q : ratio) {
        double m = mean(q), v = 0;
        for (double x : q) v += (x - m) * (x - m);
        EXPECT_NEAR(std::sqrt(v / q.size()), 0.1, 0.005);  // 128^2 samples: the deviation's error ~0.0006
        EXPECT_NEAR(m, 0, 0.003);
        EXPECT_LT(std::abs(corr(q, q, 1)), 0.03);  // independent of the neighbour
    }
    EXPECT_LT(std::abs(corr(ratio[0], ratio[1], 0)), 0.03);  // and of the other channels
    EXPECT_LT(std::abs(corr(ratio[0], ratio[2], 0)), 0.03);
    // The height's noise reaches the normals: a flat tile's centre is no longer exactly flat.
    auto nz = PlaneOf(noisy, "N.Z");
    size_t tilted = 0;
    for (float z : nz) tilted += z < 1;
    EXPECT_GT(tilted, nz.size() * 9 / 10);
}

TEST(Matgen, ContrastOnlyLeavesOneChannelToTellTheRegionsApart) {
    MatgenOptions o;
    o.noise = 0;
    for (const char *channel : {"roughness", "specular", "height"}) {
        SCOPED_TRACE(channel);
        o.contrastOnly = channel;
        MatgenResult r = Generate("bricks", o);
        auto varies = [&](const char *plane) {
            auto p = PlaneOf(r, plane);
            auto [lo, hi] = std::minmax_element(p.begin(), p.end());
            return *hi - *lo > 1e-5f;
        };
        const std::string c = channel;
        EXPECT_FALSE(varies("Rd.R"));
        EXPECT_FALSE(varies("Rd.B"));
        EXPECT_EQ(varies("Rs.R"), c == "specular");
        EXPECT_EQ(varies("nu"), c == "roughness");
        EXPECT_EQ(varies("nv"), c == "roughness");
        EXPECT_EQ(varies("H"), c == "height");
        EXPECT_EQ(varies("N.X"), c == "height");
    }
    o.contrastOnly = "height";
    EXPECT_THROW(Generate("steel", o), std::invalid_argument);  // steel has no relief
    o.contrastOnly = "colour";
    EXPECT_THROW(Generate("bricks", o), std::invalid_argument);
}

TEST(Matgen, AShadedBoundaryIsNotTheLinearMixTheUnmixingInverts) {
    MatgenOptions o;
    o.noise = 0;
    MatgenResult linear = Generate("tiles", o);
    o.boundary = MatgenOptions::Boundary::Shaded;
    MatgenResult shaded = Generate("tiles", o);
    auto rsL = PlaneOf(linear, "Rs.R"), rsS = PlaneOf(shaded, "Rs.R"), nz = PlaneOf(shaded, "N.Z");
    const float F = shaded.foreground.Rs.r, B = shaded.background.Rs.r;
    double worstLinear = 0, worstShaded = 0;
    size_t boundary = 0;
    for (size_t i = 0; i < rsL.size(); ++i) {
        const float a = shaded.mask[i];
        // Linear: R_s is the coverage mix exactly; unmixing it returns a.
        worstLinear = std::max(worstLinear, double(std::abs((rsL[i] - B) / (F - B) - a)));
        if (a > 0.2f && a < 0.8f) {
            ++boundary;
            worstShaded = std::max(worstShaded, double(std::abs((rsS[i] - B) / (F - B) - a)));
        }
        // Shaded: the smoothstep of the coverage, darkened by N.z^4 of the relief.
        const float s = a * a * (3 - 2 * a);
        ASSERT_NEAR(rsS[i], (s * F + (1 - s) * B) * std::pow(nz[i], 4.f), 1e-5f) << "texel " << i;
    }
    EXPECT_LT(worstLinear, 1e-4);
    EXPECT_GT(boundary, 100u);
    EXPECT_GT(worstShaded, 0.1);  // the unmixed area share misses the coverage by more than a tenth
}

TEST(Matgen, JsonRecordsLatticeAndDeformationAndBadInputFails) {
    std::string dir = test::TempDir("matgen-json");
    auto r = test::RunBendrt("matgen knit --quiet --size 80 --lattice 10 0 2 12 --bulge 3 --fold 1 -o '" + dir +
                             "/k.exr'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(dir + "/k.json");
    auto j = nlohmann::json::parse(in);
    EXPECT_EQ(j["lattice"]["a2"][0].get<float>(), 2.f);
    EXPECT_EQ(j["lattice"]["a2"][1].get<float>(), 12.f);
    EXPECT_EQ(j["deformation"]["bulge"]["amplitude"].get<float>(), 3.f);
    EXPECT_EQ(j["size"].get<int>(), 80);
    EXPECT_TRUE(std::filesystem::exists(dir + "/k.mask.png"));
    auto bad = test::RunBendrt("matgen velvet -o '" + dir + "/v.exr'");
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.err.find("unknown pattern \"velvet\" (patterns: mesh, knit, steel, leather, tiles, bricks)"), std::string::npos);
    auto parallel = test::RunBendrt("matgen mesh --lattice 10 0 20 0 -o '" + dir + "/p.exr'");
    EXPECT_EQ(parallel.exitCode, 1);
    EXPECT_FALSE(std::filesystem::exists(dir + "/p.exr"));
}

}  // namespace
}  // namespace bendrt
