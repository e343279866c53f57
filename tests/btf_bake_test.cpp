// btf bake: a flat SVBRDF bakes to exactly its BRDF times the light's cosine (rank one, so the
// SVD is exact up to half precision); relief casts shadows; the command line writes a readable
// DFMF file and the tile mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "materials/btf/dfmf_btf.h"
#include "materials/btf/dome1_sampling.h"
#include "materials/bxdfs/ashikhmin_shirley_bxdf.h"
#include "materials/svbrdf_exr.h"
#include "renderer/bake/btf_baker.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

SvbrdfMaps Flat(float height, bool bumps) {
    TextureStack s(16, 16, 0.5f);
    auto plane = [&](auto f) {
        std::vector<float> p(256);
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x) p[y * 16 + x] = f(x, y);
        return p;
    };
    const float rd[3] = {0.6f, 0.4f, 0.2f};
    const char *names[3] = {"Rd.R", "Rd.G", "Rd.B"};
    for (int c = 0; c < 3; ++c) s.AddPlane(names[c], plane([&](int, int) { return rd[c]; }));
    for (const char *c : {"Rs.R", "Rs.G", "Rs.B"}) s.AddPlane(c, plane([](int, int) { return 0.1f; }));
    s.AddPlane("nu", plane([](int, int) { return 20.f; }));
    s.AddPlane("nv", plane([](int, int) { return 20.f; }));
    s.AddPlane("H", plane([&](int x, int y) {
        return bumps ? height * float((x / 4 + y / 4) % 2) : height;
    }));
    return SvbrdfMaps(std::move(s));
}

TEST(BtfBake, FlatMapsBakeToTheBrdfTimesTheLightCosine) {
    BakeOptions o;
    o.size = 4;
    o.components[0] = o.components[1] = o.components[2] = 1;
    BakeResult r = BakeBtf(Flat(0, false), o);
    for (double e : r.relativeError) EXPECT_LT(e, 1e-4);  // every texel alike: rank one
    DfmfBtf btf(r.btf);
    EXPECT_TRUE(btf.CosineIncluded());
    AshikhminShirleyBxDF as(FromRGB(RGB(0.6f, 0.4f, 0.2f)), FromRGB(RGB(0.1f)), 20, 20, 0.5f);
    auto dirs = Dome1Directions();
    for (int l : {0, 5, 40, 100, 150})
        for (int v : {0, 20, 77, 130}) {
            Vector3f wl = SphericalDirection(std::sin(dirs[l].theta), std::cos(dirs[l].theta), dirs[l].phi);
            Vector3f wv = SphericalDirection(std::sin(dirs[v].theta), std::cos(dirs[v].theta), dirs[v].phi);
            RGB expected = ToRGB(as.f(wv, wl)) * wl.z;
            RGB got = btf.Sample(l, v, 1, 2);
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(got[c], expected[c], 4e-3f * expected[c] + 1e-5f) << "l " << l << " v " << v;
        }
}

// Shadows against an independent reference: the same height field (vertices at texel corners,
// z = the bilinear H there, two triangles per texel split along (x, y)-(x+1, y+1)) ray-marched
// here in small steps, no Embree. On texels whose four corners are level (normal = up) the baked
// value must be 0 where the march finds the texel centre shadowed and the flat value where lit.
float CornerHeight(const SvbrdfMaps &m, int x, int y) {
    const auto H = m.Stack().Plane(m.Stack().FindPlane("H"));
    auto at = [&](int xx, int yy) { return H[size_t((yy + 16) % 16) * 16 + (xx + 16) % 16]; };
    return 0.25f * (at(x - 1, y - 1) + at(x, y - 1) + at(x - 1, y) + at(x, y));
}

float SurfaceHeight(const SvbrdfMaps &m, float x, float y) {  // x, y in texels, periodic
    x = std::fmod(std::fmod(x, 16.f) + 16.f, 16.f);
    y = std::fmod(std::fmod(y, 16.f) + 16.f, 16.f);
    const int x0 = int(x), y0 = int(y);
    const float fx = x - x0, fy = y - y0;
    const float h00 = CornerHeight(m, x0, y0), h10 = CornerHeight(m, x0 + 1, y0), h01 = CornerHeight(m, x0, y0 + 1),
                h11 = CornerHeight(m, x0 + 1, y0 + 1);
    return fx >= fy ? h00 + fx * (h10 - h00) + fy * (h11 - h10) : h00 + fy * (h01 - h00) + fx * (h11 - h01);
}

// Marches from the surface at texel position (x, y) towards l (heights and distances in mm).
bool MarchedShadow(const SvbrdfMaps &m, float x, float y, const Vector3f &l, float mmPerTexel) {
    const float z0 = SurfaceHeight(m, x, y) + 1e-3f, step = 0.005f;
    for (float t = step;; t += step) {
        const float hz = z0 + l.z * t;
        if (hz > 2.0f) return false;  // above the highest point
        if (hz < SurfaceHeight(m, x + l.x * t / mmPerTexel, y + l.y * t / mmPerTexel)) return true;
    }
}

TEST(BtfBake, ReliefShadowsMatchARayMarchedHeightField) {
    BakeOptions o;
    o.size = 16;
    o.components[0] = o.components[1] = o.components[2] = 256;  // full rank: no truncation error
    SvbrdfMaps flatMaps = Flat(0, false), bumpyMaps = Flat(2.0f, true);
    BakeResult flat = BakeBtf(flatMaps, o), bumpy = BakeBtf(bumpyMaps, o);
    DfmfBtf f(flat.btf), b(bumpy.btf);
    const int light = 130;
    const auto dirs = Dome1Directions();
    ASSERT_GT(dirs[light].theta, 70 * M_PI / 180);  // grazing
    const Vector3f l = SphericalDirection(std::sin(dirs[light].theta), std::cos(dirs[light].theta), dirs[light].phi);
    int shadowed = 0, lit = 0;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const float c = CornerHeight(bumpyMaps, x, y);
            if (CornerHeight(bumpyMaps, x + 1, y) != c || CornerHeight(bumpyMaps, x, y + 1) != c ||
                CornerHeight(bumpyMaps, x + 1, y + 1) != c)
                continue;  // sloped: its value also depends on the tilted normal
            const float cx = x + 0.5f, cy = y + 0.5f;
            const bool s = MarchedShadow(bumpyMaps, cx, cy, l, 0.5f);
            bool clear = true;  // the same answer around the centre: not on a shadow edge
            for (float dx : {-0.05f, 0.05f})
                for (float dy : {-0.05f, 0.05f}) clear &= MarchedShadow(bumpyMaps, cx + dx, cy + dy, l, 0.5f) == s;
            if (!clear) continue;
            const float got = b.Sample(light, 0, x, y).g, ref = f.Sample(light, 0, x, y).g;
            if (s) {
                ++shadowed;
                EXPECT_LT(got, 0.02f * ref) << "texel (" << x << ", " << y << ") should be in shadow";
            } else {
                ++lit;
                EXPECT_NEAR(got, ref, 0.02f * ref) << "texel (" << x << ", " << y << ") should be lit";
            }
        }
    EXPECT_GE(shadowed, 10);  // the test has something to check on both sides
    EXPECT_GE(lit, 10);
}

TEST(BtfBake, CommandLineWritesTheFileAndTheMesh) {
    std::string dir = test::TempDir("btf-bake");
    WriteSvbrdfExr(dir + "/m.exr", Flat(0.5f, true));
    auto r = test::RunBendrt("btf bake '" + dir + "/m.exr' -o '" + dir + "/m.btf' --size 8 --components 12,4,4 --quiet "
                             "--export-mesh '" + dir + "/tile.ply'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("channel Y: k = 12, relative reconstruction error"), std::string::npos) << r.out;
    auto info = test::RunBendrt("btf info '" + dir + "/m.btf'");
    EXPECT_NE(info.out.find("components: 12 4 4"), std::string::npos) << info.out;
    EXPECT_NE(info.out.find("cosine_flag: 1"), std::string::npos);
    EXPECT_TRUE(std::filesystem::exists(dir + "/tile.ply"));
    auto bad = test::RunBendrt("btf bake '" + dir + "/m.exr' -o '" + dir + "/x.btf' --components 12,4");
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.err.find("--components: three counts"), std::string::npos) << bad.err;
}

}  // namespace
}  // namespace bendrt
