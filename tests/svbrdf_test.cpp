// The svbrdf material and texture class: Eq. 2.6 against numpy goldens, the SVBRDF EXR format
// (round trip, every malformed case), per-texel lookup, and the material in a scene.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "materials/bxdfs/ashikhmin_shirley_bxdf.h"
#include "materials/material_registry.h"
#include "materials/svbrdf_exr.h"
#include "materials/textures/svbrdf_texture.h"
#include "tests/chi2.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

TEST(AshikhminShirley, MatchesNumpyGoldensOfEquation2_6) {
    std::ifstream in(test::SourceDir() + "/tests/golden/as_brdf_golden.json");
    ASSERT_TRUE(in) << "tests/golden/as_brdf_golden.json (made by tests/golden/make_as_brdf_golden.py)";
    auto j = nlohmann::json::parse(in);
    auto v3 = [](const nlohmann::json &a) { return Vector3f(a[0].get<float>(), a[1].get<float>(), a[2].get<float>()); };
    auto rgb = [](const nlohmann::json &a) { return RGB(a[0].get<float>(), a[1].get<float>(), a[2].get<float>()); };
    int n = 0;
    for (const auto &c : j["cases"]) {
        AshikhminShirleyBxDF bxdf(FromRGB(rgb(c["Rd"])), FromRGB(rgb(c["Rs"])), c["nu"].get<float>(), c["nv"].get<float>(), 0.5f);
        RGB f = ToRGB(bxdf.f(v3(c["wo"]), v3(c["wi"])));
        RGB g = rgb(c["f"]);
        for (int k = 0; k < 3; ++k) ASSERT_NEAR(f[k], g[k], 2e-4f * std::max(1.f, g[k])) << "case " << n;
        ++n;
    }
    EXPECT_EQ(n, 200);
}

TextureStack MakeStack(int w, int h, bool withNormal) {
    TextureStack s(w, h, 0.25f);
    size_t n = size_t(w) * h;
    auto plane = [&](auto f) {
        std::vector<float> p(n);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) p[size_t(y) * w + x] = f(x, y);
        return p;
    };
    s.AddPlane("Rd.R", plane([&](int x, int) { return 0.1f * x; }));
    s.AddPlane("Rd.G", plane([&](int, int y) { return 0.1f * y; }));
    s.AddPlane("Rd.B", plane([&](int, int) { return 0.3f; }));
    for (const char *c : {"Rs.R", "Rs.G", "Rs.B"}) s.AddPlane(c, plane([&](int, int) { return 0.2f; }));
    s.AddPlane("nu", plane([&](int x, int y) { return 10.f + x + 100.f * y; }));
    s.AddPlane("nv", plane([&](int, int) { return 50.f; }));
    if (withNormal) {
        s.AddPlane("N.X", plane([&](int, int) { return 0.f; }));
        s.AddPlane("N.Y", plane([&](int, int) { return 0.6f; }));
        s.AddPlane("N.Z", plane([&](int, int) { return 0.8f; }));
    }
    s.AddPlane("H", plane([&](int x, int) { return 0.01f * x; }));
    return s;
}

TEST(SvbrdfExr, RoundTripKeepsEveryChannelAndTheAttribute) {
    std::string dir = test::TempDir("svbrdf-rt");
    SvbrdfMaps maps(MakeStack(4, 3, true));
    WriteSvbrdfExr(dir + "/m.exr", maps);
    auto back = ReadSvbrdfExr(dir + "/m.exr");
    EXPECT_EQ(back->Width(), 4);
    EXPECT_EQ(back->Height(), 3);
    EXPECT_FLOAT_EQ(back->MmPerTexel(), 0.25f);
    EXPECT_TRUE(back->HasNormalMap());
    EXPECT_TRUE(back->HasHeight());
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 4; ++x) {
            AsParameters a = maps.Texel(x, y), b = back->Texel(x, y);
            EXPECT_EQ(a.Rd, b.Rd);
            EXPECT_EQ(a.Rs, b.Rs);
            EXPECT_EQ(a.nu, b.nu);
            EXPECT_EQ(a.nv, b.nv);
            EXPECT_EQ(a.N, b.N);
        }
    int h = back->Stack().FindPlane("H");
    ASSERT_GE(h, 0);
    EXPECT_FLOAT_EQ(back->Stack().Plane(h)[3], 0.03f);
}

// Writes a raw EXR with arbitrary channels to test the reader's validation.
void WriteRaw(const std::string &path, const std::vector<std::string> &names, const std::vector<float> &values,
              bool attribute = true) {
    auto out = OIIO::ImageOutput::create(path);
    OIIO::ImageSpec spec(1, 1, int(names.size()), OIIO::TypeDesc::FLOAT);
    spec.channelnames = names;
    if (attribute) spec.attribute("mmPerTexel", 0.1f);
    ASSERT_TRUE(out->open(path, spec));
    out->write_image(OIIO::TypeDesc::FLOAT, values.data());
    out->close();
}

TEST(SvbrdfExr, MalformedFilesNameFileAndChannel) {
    std::string dir = test::TempDir("svbrdf-bad");
    const std::vector<std::string> names = {"Rd.R", "Rd.G", "Rd.B", "Rs.R", "Rs.G", "Rs.B", "nu", "nv"};
    const std::vector<float> good = {0.5f, 0.5f, 0.5f, 0.1f, 0.1f, 0.1f, 10, 20};
    auto error = [&](const std::vector<std::string> &n, const std::vector<float> &v) {
        WriteRaw(dir + "/x.exr", n, v);
        auto e = test::ErrorsOf([&] { ReadSvbrdfExr(dir + "/x.exr"); });
        return e.empty() ? std::string("(no error)") : e[0];
    };
    std::string file = dir + "/x.exr: ";
    EXPECT_EQ(error({"Rd.R", "Rd.G", "Rd.B", "Rs.R", "Rs.G", "Rs.B", "nu"}, {0.5f, 0.5f, 0.5f, 0.1f, 0.1f, 0.1f, 10}),
              file + "missing channel \"nv\"");
    auto nan = good;
    nan[4] = std::nanf("");
    EXPECT_EQ(error(names, nan), file + "channel \"Rs.G\": non-finite value at texel (0, 0)");
    auto neg = good;
    neg[6] = -1;
    EXPECT_EQ(error(names, neg), file + "channel \"nu\": negative exponent -1.000000 at texel (0, 0)");
    auto over = good;
    over[2] = 0.95f;
    EXPECT_EQ(error(names, over), file + "channels \"Rd.B\" + \"Rs.B\" exceed 1 (1.050000) at texel (0, 0)");
    auto partialN = names;
    partialN.push_back("N.X");
    auto vN = good;
    vN.push_back(0);
    EXPECT_EQ(error(partialN, vN), file + "normal map needs all of \"N.X\", \"N.Y\", \"N.Z\"");
    auto e = test::ErrorsOf([&] { ReadSvbrdfExr(dir + "/none.exr"); });
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0].rfind(dir + "/none.exr: cannot read SVBRDF EXR", 0), 0u);
    // A file without the attribute loads with a warning (the physical scale is unknown).
    test::CaptureDiagnostics diag;
    WriteRaw(dir + "/noattr.exr", names, good, false);
    EXPECT_EQ(ReadSvbrdfExr(dir + "/noattr.exr")->MmPerTexel(), 0.f);
    ASSERT_EQ(diag.lines.size(), 1u);
    EXPECT_NE(diag.lines[0].find("mmPerTexel"), std::string::npos);
}

TEST(SvbrdfMaps, LookupInterpolatesAndWraps) {
    SvbrdfMaps maps(MakeStack(4, 2, false));
    AsParameters c = maps.Lookup(Point2f(2.5f / 4, 0.5f / 2));  // the centre of texel (2, 0)
    EXPECT_NEAR(c.Rd.r, 0.2f, 1e-6);
    EXPECT_NEAR(c.nu, 12, 1e-5);
    AsParameters mid = maps.Lookup(Point2f(3.f / 4, 0.5f / 2));  // between texels 2 and 3
    EXPECT_NEAR(mid.Rd.r, 0.25f, 1e-6);
    AsParameters wrap = maps.Lookup(Point2f(0, 0.5f / 2));  // between texel 3 and texel 0 (wrap)
    EXPECT_NEAR(wrap.Rd.r, 0.15f, 1e-6);
    AsParameters row1 = maps.Lookup(Point2f(0.5f / 4 + 1, 1.5f / 2));  // wraps in u, row 1
    EXPECT_NEAR(row1.nu, 110, 1e-4);
    EXPECT_GT(c.specularWeight, 0.1f);
    EXPECT_LT(c.specularWeight, 0.9f);
}

TEST(SvbrdfMaps, EditsThroughTheStackRebuildTheDerivedData) {
    SvbrdfMaps maps(MakeStack(4, 2, true));
    EXPECT_EQ(maps.Stack().Group("Rd").size(), 3u);
    EXPECT_EQ(maps.Stack().Group("N").size(), 3u);
    EXPECT_EQ(maps.Stack().Group("nu").size(), 1u);
    float before = maps.Texel(1, 0).specularWeight;
    // An edit: halve Rd everywhere; the lookup and the lobe weights follow after the rebuild.
    for (int p : maps.Stack().Group("Rd"))
        for (float &v : maps.Stack().Plane(p)) v *= 0.5f;
    maps.ParametersChanged();
    EXPECT_NEAR(maps.Texel(1, 0).Rd.r, 0.05f, 1e-6);
    EXPECT_GT(maps.Texel(1, 0).specularWeight, before);
    // An edit that breaks the model is refused with the channel named.
    maps.Stack().Plane(maps.Stack().FindPlane("nv"))[5] = -2;
    try {
        maps.ParametersChanged();
        FAIL() << "negative exponent accepted";
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("channel \"nv\""), std::string::npos);
    }
}

TEST(SvbrdfMaterial, SceneUsesTheMapsPerTexelWithTheImageConvention) {
    std::string dir = test::TempDir("svbrdf-scene");
    WriteSvbrdfExr(dir + "/m.exr", SvbrdfMaps(MakeStack(4, 2, true)));
    auto desc = ParseSceneString(R"(WorldBegin
Texture "m" "spectrum" "svbrdf" "string filename" "m.exr"
Material "svbrdf" "texture svbrdf" "m"
Shape "sphere"
)", "s.pbrt", dir);
    RenderScene scene(desc, RenderOptions{});
    auto tex = std::dynamic_pointer_cast<const SvbrdfTexture>(
        std::shared_ptr<const Texture>(std::make_shared<SvbrdfTexture>(TextureMapping2D(), ReadSvbrdfExrCached(dir + "/m.exr"), "m.exr")));
    // uv (0.625, 0.75): t = 0.75 is the top image row (row 0), texel column 2.
    AsParameters a = tex->Parameters({Point3f(), Point2f(2.5f / 4, 0.75f)});
    EXPECT_NEAR(a.Rd.r, 0.2f, 1e-6);
    EXPECT_NEAR(a.Rd.g, 0.0f, 1e-6);
    auto errs = test::ErrorsOf([&] {
        RenderScene bad(ParseSceneString("WorldBegin\nTexture \"c\" \"spectrum\" \"constant\"\nMaterial \"svbrdf\" "
                                         "\"texture svbrdf\" \"c\"\n", "b.pbrt", dir),
                        RenderOptions{});
    });
    ASSERT_EQ(errs.size(), 1u);
    EXPECT_NE(errs[0].find("is not an svbrdf texture"), std::string::npos) << errs[0];
}

TEST(SvbrdfMaterial, SamplingMatchesPdfAtSeveralTexturePositions) {
    std::string dir = test::TempDir("svbrdf-chi2");
    WriteSvbrdfExr(dir + "/m.exr", SvbrdfMaps(MakeStack(4, 2, true)));
    NamedTextures textures;
    textures.spectra["m"] = std::make_shared<SvbrdfTexture>(TextureMapping2D(), ReadSvbrdfExrCached(dir + "/m.exr"), "m");
    std::vector<ParsedParameter> pp(1);
    pp[0].type = "texture";
    pp[0].name = "svbrdf";
    pp[0].strings = {"m"};
    ParameterDictionary params(pp);
    FileLoc loc;
    auto mat = CreateMaterial("svbrdf", MaterialCreateContext{params, loc, textures, dir});
    ScratchBuffer scratch;
    for (Point2f uv : {Point2f(0.1f, 0.3f), Point2f(0.6f, 0.9f), Point2f(0.95f, 0.5f)}) {
        MaterialEvalContext ctx{TextureEvalContext{Point3f(), uv}, Vector3f(0, 0, 1), Frame()};
        const BxDF *bxdf = mat->GetBxDF(ctx, scratch);
        ASSERT_NE(bxdf, nullptr);
        EXPECT_NEAR(ctx.shading.z.y, 0.6f, 1e-5);  // the map's normal (0, 0.6, 0.8) tilts the frame
        Vector3f wo = Normalize(Vector3f(0.3f, -0.2f, 0.9f));
        auto r = test::Chi2Test(
            [&](float u0, Point2f u) -> std::optional<test::DirectionSample> {
                auto s = bxdf->Sample_f(wo, u0, u);
                if (!s) return std::nullopt;
                return test::DirectionSample{s->wi, s->pdf};
            },
            [&](const Vector3f &wi) { return bxdf->PDF(wo, wi); }, 500000, 3);
        EXPECT_TRUE(r.passed) << r.message;
    }
}

}  // namespace
}  // namespace bendrt
