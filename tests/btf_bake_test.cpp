// btf bake: a flat SVBRDF bakes to exactly its BRDF times the light's cosine (rank one, so the
// SVD is exact up to half precision); relief casts shadows; the command line writes a readable
// DFMF file and the tile mesh.
#include <gtest/gtest.h>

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
    AshikhminShirleyBxDF as(RGB(0.6f, 0.4f, 0.2f), RGB(0.1f), 20, 20, 0.5f);
    auto dirs = Dome1Directions();
    for (int l : {0, 5, 40, 100, 150})
        for (int v : {0, 20, 77, 130}) {
            Vector3f wl = SphericalDirection(std::sin(dirs[l].theta), std::cos(dirs[l].theta), dirs[l].phi);
            Vector3f wv = SphericalDirection(std::sin(dirs[v].theta), std::cos(dirs[v].theta), dirs[v].phi);
            RGB expected = as.f(wv, wl) * wl.z;
            RGB got = btf.Sample(l, v, 1, 2);
            for (int c = 0; c < 3; ++c)
                EXPECT_NEAR(got[c], expected[c], 4e-3f * expected[c] + 1e-5f) << "l " << l << " v " << v;
        }
}

TEST(BtfBake, ReliefShadowsGrazingLight) {
    BakeOptions o;
    o.size = 16;
    o.components[0] = 60;
    o.components[1] = o.components[2] = 10;
    BakeResult flat = BakeBtf(Flat(0, false), o), bumpy = BakeBtf(Flat(2.0f, true), o);
    DfmfBtf f(flat.btf), b(bumpy.btf);
    // Light at 75 degrees, viewed from the zenith: the raised squares shadow their neighbours.
    int dark = 0;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) dark += b.Sample(130, 0, x, y).g < 0.3f * f.Sample(130, 0, x, y).g;
    EXPECT_GT(dark, 16);
    EXPECT_LT(dark, 200);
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
