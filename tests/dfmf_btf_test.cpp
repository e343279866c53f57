// DfmfBtf: decoding (colour model 11 against its definition), slices, and the angular
// interpolation (exact at the samples, weights summing to 1, continuity, the fade below 75°).
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include "materials/btf/dfmf_btf.h"
#include "materials/btf/dome1_sampling.h"
#include "core/rng.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

// A rank-1 DFMF over the Dome 1 sampling whose stored channels are chosen per (l, v, texel):
// U_c[lv] = a_c(lv), SxV_c[t] = b_c(t), so d_c = a_c b_c.
BtfFile RankOne(int w, int h, int model) {
    BtfFile b;
    b.views = b.lights = Dome1Directions();
    b.width = w;
    b.height = h;
    b.colorModel = model;
    const uint32_t rows = 151 * 151, cols = uint32_t(w * h);
    for (int c = 0; c < 3; ++c) {
        BtfFactors f;
        f.scalarSize = 4;
        f.k = 1;
        f.rows = rows;
        f.cols = cols;
        f.S = {1};
        f.U.resize(rows);
        f.SxV.resize(cols);
        for (uint32_t r = 0; r < rows; ++r) f.U[r] = 1 + 0.001f * float(r % 151) + 0.002f * float(r / 151) + 0.1f * c;
        for (uint32_t t = 0; t < cols; ++t) f.SxV[t] = (c == 0 ? -1.f : 0.05f) + 0.01f * float(t) * (c + 1);
        b.channels.push_back(f);
    }
    return b;
}

TEST(DfmfBtf, ColourModel11DecodesLikeItsDefinition) {
    DfmfBtf btf(RankOne(4, 3, 11));
    for (int l : {0, 7, 150})
        for (int v : {0, 33, 140})
            for (int t : {0, 5, 11}) {
                float d[3];
                btf.Stored(l, v, t % 4, t / 4, d);
                for (int c = 0; c < 3; ++c) ASSERT_FLOAT_EQ(d[c], btf.U(c).At(size_t(v) * 151 + l, 0) * btf.SxV(c).At(size_t(t), 0));
                double Y = std::exp(double(d[0])) - 1e-5, U = d[1] * (Y + 1e-5), V = d[2] * (Y + 1e-5);
                RGB rgb = btf.Sample(l, v, t % 4, t / 4);
                EXPECT_NEAR(rgb.r, std::max(0.0, Y + 1.13983 * V), 1e-5);
                EXPECT_NEAR(rgb.g, std::max(0.0, Y - 0.39465 * U - 0.58060 * V), 1e-5);
                EXPECT_NEAR(rgb.b, std::max(0.0, Y + 2.03211 * U), 1e-5);
            }
    // Model 0: the stored channels are RGB.
    DfmfBtf rgb(RankOne(4, 3, 0));
    float d[3];
    rgb.Stored(3, 4, 1, 2, d);
    EXPECT_FLOAT_EQ(rgb.Sample(3, 4, 1, 2).g, std::max(0.f, d[1]));
}

TEST(DfmfBtf, InterpolationIsExactAtSamplesSumsToOneAndIsContinuous) {
    auto dirs = Dome1Directions();
    DirectionInterpolator interp(dirs);
    EXPECT_GT(interp.NumTriangles(), 150u);
    for (int i = 0; i < 151; ++i) {
        const auto &d = dirs[i];
        Vector3f w = SphericalDirection(std::sin(d.theta), std::cos(d.theta), d.phi);
        auto r = interp.Barycentric(w);
        float at = 0, sum = 0;
        for (int k = 0; k < 3; ++k) {
            sum += r.weight[k];
            if (r.index[k] == i) at += r.weight[k];
        }
        ASSERT_NEAR(at, 1, 1e-4) << "direction " << i;
        ASSERT_NEAR(sum, 1, 1e-4);
    }
    // Inside the convex hull of the measured directions the weights sum to 1 (the chords of the
    // 75-degree ring reach down to 74.5 degrees between its points in parabolic coordinates) ...
    RNG rng(2);
    for (int i = 0; i < 2000; ++i) {
        float theta = Radians(74.4f) * std::sqrt(rng.Uniform()), phi = 2 * Pi * rng.Uniform();
        auto r = interp.Barycentric(SphericalDirection(std::sin(theta), std::cos(theta), phi));
        ASSERT_NEAR(r.weight[0] + r.weight[1] + r.weight[2], 1, 1e-4) << theta << " " << phi;
    }
    // The weights are those of a triangle that contains the point: non-negative, and in
    // parabolic coordinates (x, y) / (1 + z) they reproduce it (checked without the lookup grid,
    // which could miss a triangle and still return weights that sum to 1).
    auto parabolic = [](const Vector3f &w) { return Point2f(w.x / (1 + w.z), w.y / (1 + w.z)); };
    for (int i = 0; i < 20000; ++i) {
        float theta = Radians(74.4f) * std::sqrt(rng.Uniform()), phi = 2 * Pi * rng.Uniform();
        const Vector3f w = SphericalDirection(std::sin(theta), std::cos(theta), phi);
        auto r = interp.Barycentric(w);
        Point2f at(0, 0);
        for (int k = 0; k < 3; ++k) {
            ASSERT_GE(r.weight[k], 0.f);
            const auto &d = dirs[size_t(r.index[k])];
            const Point2f v = parabolic(SphericalDirection(std::sin(d.theta), std::cos(d.theta), d.phi));
            at.x += r.weight[k] * v.x;
            at.y += r.weight[k] * v.y;
        }
        ASSERT_NEAR(at.x, parabolic(w).x, 1e-5f) << theta << " " << phi;
        ASSERT_NEAR(at.y, parabolic(w).y, 1e-5f) << theta << " " << phi;
    }
    // A hint (the last lookup's triangle, or any value) changes nothing, bit for bit, whether it
    // is taken (nearby directions) or not (random ones, stale or invalid values).
    int hint = -1;
    Vector3f last(0, 0, 1);
    for (int i = 0; i < 20000; ++i) {
        float theta = Radians(89.9f) * rng.Uniform(), phi = 2 * Pi * rng.Uniform();
        Vector3f w = SphericalDirection(std::sin(theta), std::cos(theta), phi);
        if (i % 2) w = Normalize(last + 1e-3f * w);  // close to the previous one: the hint is taken
        if (i % 97 == 0) hint = i % 3 == 0 ? 1 << 20 : -7;
        const auto plain = interp.Barycentric(w), hinted = interp.Barycentric(w, &hint);
        ASSERT_EQ(plain.index, hinted.index) << i;
        ASSERT_EQ(plain.weight, hinted.weight) << i;
        last = w;
    }
    // ... they fade towards the horizon and vanish below it.
    auto low = interp.Barycentric(SphericalDirection(std::sin(Radians(89)), std::cos(Radians(89)), 0.3f));
    EXPECT_LT(low.weight[0] + low.weight[1] + low.weight[2], 0.3f);
    auto below = interp.Barycentric(Vector3f(0.6f, 0, -0.8f));
    EXPECT_EQ(below.weight[0] + below.weight[1] + below.weight[2], 0.f);
    // Continuity: an interpolated smooth function of direction changes little over tiny steps.
    auto f = [&](const Vector3f &w) {
        auto r = interp.Barycentric(w);
        float s = 0;
        for (int k = 0; k < 3; ++k) s += r.weight[k] * std::cos(3 * dirs[r.index[k]].phi) * std::cos(dirs[r.index[k]].theta);
        return s;
    };
    for (int i = 0; i < 2000; ++i) {
        float theta = Radians(70) * rng.Uniform(), phi = 2 * Pi * rng.Uniform();
        Vector3f a = SphericalDirection(std::sin(theta), std::cos(theta), phi);
        Vector3f b = SphericalDirection(std::sin(theta + 1e-4f), std::cos(theta + 1e-4f), phi + 1e-4f);
        ASSERT_NEAR(f(a), f(b), 5e-3f);
    }
}

TEST(DfmfBtf, EvalAtASampleDirectionAndTexelCentreIsTheSample) {
    DfmfBtf btf(RankOne(4, 3, 11));
    auto dirs = Dome1Directions();
    auto W = [&](int i) { return SphericalDirection(std::sin(dirs[i].theta), std::cos(dirs[i].theta), dirs[i].phi); };
    RGB e = btf.Eval(Point2f(2.5f / 4, 1.5f / 3), W(20), W(45));
    RGB s = btf.Sample(20, 45, 2, 1);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(e[c], s[c], 1e-3f * std::max(1.f, s[c]));
    EXPECT_TRUE(btf.Eval(Point2f(0.5f, 0.5f), Vector3f(0, 0, -1), W(0)).IsBlack());
}

TEST(DfmfBtf, SliceWritesTheDecodedTexture) {
    std::string dir = test::TempDir("btf-slice");
    WriteDfmfFile(dir + "/r.btf", RankOne(4, 3, 11));
    auto r = test::RunBendrt("btf slice '" + dir + "/r.btf' --light 7 --view 33 -o '" + dir + "/s.exr'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto raw = test::RunBendrt("btf slice '" + dir + "/r.btf' --light 7 --view 33 --raw -o '" + dir + "/raw.exr'");
    ASSERT_EQ(raw.exitCode, 0) << raw.err;
    DfmfBtf btf(ReadBtfFile(dir + "/r.btf"));
    auto in = OIIO::ImageInput::open(dir + "/s.exr"), inRaw = OIIO::ImageInput::open(dir + "/raw.exr");
    std::vector<float> px(4 * 3 * 3), pr(4 * 3 * 3);
    in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, px.data());
    inRaw->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, pr.data());
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 4; ++x) {
            RGB s = btf.Sample(7, 33, x, y);
            float d[3];
            btf.Stored(7, 33, x, y, d);
            for (int c = 0; c < 3; ++c) {
                EXPECT_FLOAT_EQ(px[(y * 4 + x) * 3 + c], s[c]);
                EXPECT_FLOAT_EQ(pr[(y * 4 + x) * 3 + c], d[c]);
            }
        }
    EXPECT_EQ(test::RunBendrt("btf slice '" + dir + "/r.btf' --light 151 --view 0 -o '" + dir + "/x.exr'").exitCode, 1);
}

}  // namespace
}  // namespace bendrt
