// Edit and Mask directives on SVBRDF textures, and `bendrt edit` on images and maps: the same
// parameter parser and error messages, copy-on-write, masks, domain clamping.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <filesystem>

#include "materials/svbrdf_exr.h"
#include "materials/textures/svbrdf_texture.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

// A 32 x 32 SVBRDF whose Rd.R is a 4-texel-period stripe (0.25 cycles/texel) on 0.3.
std::string WriteStripes(const std::string &dir) {
    TextureStack s(32, 32, 0.1f);
    auto plane = [&](auto f) {
        std::vector<float> p(32 * 32);
        for (int y = 0; y < 32; ++y)
            for (int x = 0; x < 32; ++x) p[y * 32 + x] = f(x, y);
        return p;
    };
    for (const char *c : {"Rd.R", "Rd.G", "Rd.B"})
        s.AddPlane(c, plane([](int x, int) { return float(0.3 + 0.2 * std::cos(2 * M_PI * x / 4)); }));
    for (const char *c : {"Rs.R", "Rs.G", "Rs.B"}) s.AddPlane(c, plane([](int, int) { return 0.1f; }));
    s.AddPlane("nu", plane([](int, int) { return 10.f; }));
    s.AddPlane("nv", plane([](int, int) { return 10.f; }));
    WriteSvbrdfExr(dir + "/s.exr", SvbrdfMaps(std::move(s)));
    return dir + "/s.exr";
}

float Contrast(const SvbrdfMaps &m) {
    float lo = 1, hi = 0;
    for (int x = 0; x < 32; ++x) {
        lo = std::min(lo, m.Texel(x, 5).Rd.r);
        hi = std::max(hi, m.Texel(x, 5).Rd.r);
    }
    return hi - lo;
}

TEST(SceneEdit, BendDirectiveEditsACopyOfTheMaps) {
    std::string dir = test::TempDir("scene-edit");
    WriteStripes(dir);
    auto desc = ParseSceneString(R"(WorldBegin
Texture "plain" "spectrum" "svbrdf" "string filename" "s.exr"
Texture "flat" "spectrum" "svbrdf" "string filename" "s.exr"
Edit "flat" "bend" "float cycles_per_texel" [0.2 0.3] "float gain" 0 "string range" "linear"
Texture "strong" "spectrum" "svbrdf" "string filename" "s.exr"
Edit "strong" "bend" "float cycles_per_texel" [0.2 0.3] "float gain" 1.5
MakeNamedMaterial "a" "string type" "svbrdf" "texture svbrdf" "plain"
MakeNamedMaterial "b" "string type" "svbrdf" "texture svbrdf" "flat"
MakeNamedMaterial "c" "string type" "svbrdf" "texture svbrdf" "strong"
)", "e.pbrt", dir);
    ASSERT_EQ(desc.edits.size(), 2u);
    RenderScene scene(desc, RenderOptions{});
    auto f = [&](const char *mat, float u) {
        ScratchBuffer scratch;
        MaterialEvalContext ctx{TextureEvalContext{Point3f(), Point2f(u, 0.5f)}, Vector3f(0, 0, 1), Frame()};
        return scene.FindNamedMaterial(mat)->GetBxDF(ctx, scratch)->f(Vector3f(0, 0, 1), Vector3f(0, 0, 1))[0];
    };
    // At a stripe peak (texel 0 centre) and a trough (texel 2 centre).
    float u0 = 0.5f / 32, u2 = 2.5f / 32;
    EXPECT_GT(f("a", u0) - f("a", u2), 0.1f);             // unedited: the stripes are there
    EXPECT_NEAR(f("b", u0), f("b", u2), 1e-4f);           // gain 0 on their band: gone
    // Gain 1.5 in the log range, computed by hand: sampled 4 times per period, ln(Rd + eps) is
    // DC + a cos(pi x / 2) + b cos(pi x) with a = (ln 0.5 - ln 0.1) / 2 (texels 0, 2 at 0.5, 0.1);
    // only the a term lies in (0.2, 0.3) cycles/texel, so the peak becomes e^(ln 0.5 + a/2) and
    // the trough e^(ln 0.1 - a/2). The diffuse term is linear in Rd and the specular one does not
    // change, so the contrast of f scales like the contrast of Rd.
    const double eps = 1e-5, l0 = std::log(0.5 + eps), l2 = std::log(0.1 + eps), a = (l0 - l2) / 2;
    const double peak = std::exp(l0 + 0.5 * a) - eps, trough = std::exp(l2 - 0.5 * a) - eps;
    EXPECT_NEAR((f("c", u0) - f("c", u2)) / (f("a", u0) - f("a", u2)), (peak - trough) / (0.5 - 0.1), 5e-3);
}

TEST(SceneEdit, ErrorsNameTheirLocation) {
    std::string dir = test::TempDir("scene-edit-err");
    WriteStripes(dir);
    auto errors = [&](const std::string &body) {
        return test::ErrorsOf([&] {
            RenderScene s(ParseSceneString("WorldBegin\nTexture \"t\" \"spectrum\" \"svbrdf\" \"string filename\" \"s.exr\"\n" +
                                               body, "e.pbrt", dir),
                          RenderOptions{});
        });
    };
    EXPECT_EQ(errors("Edit \"nope\" \"bend\" \"string band\" \"roughen\"\n"),
              (std::vector<std::string>{"e.pbrt:3:1: \"nope\": no spectrum texture of that name to edit"}));
    EXPECT_EQ(errors("Edit \"t\" \"blur\"\n"), (std::vector<std::string>{"e.pbrt:3:1: \"blur\": edit operator unknown (bend, cortex)"}));
    EXPECT_EQ(errors("Edit \"t\" \"bend\" \"string band\" \"roughen\" \"float gian\" 2\n"),
              (std::vector<std::string>{"e.pbrt:3:41: \"gian\": unused parameter."}));
    EXPECT_EQ(errors("Edit \"t\" \"bend\" \"float cycles_per_texel\" [0.1 0.9]\n"),
              (std::vector<std::string>{
                  "e.pbrt:3:17: \"cycles_per_texel\": the band must satisfy 0 < lo < hi <= 0.5"}));
    EXPECT_EQ(errors("Edit \"t\" \"bend\" \"string band\" \"roughen\" \"string group\" \"N\"\n"),
              (std::vector<std::string>{
                  "e.pbrt:3:41: \"group\": \"N\" is not a group of this SVBRDF maps (Rd, Rs, nu, nv)"}));
    // A mask of the wrong size names the mask file and both sizes.
    test::WriteImagePixels(dir + "/m.png", 8, 8, 1, std::vector<float>(64, 1.f));
    auto e = errors("Mask \"m\" \"image\" \"string filename\" \"m.png\"\nEdit \"t\" \"bend\" \"string band\" \"roughen\" \"string mask\" \"m\"\n");
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0], "e.pbrt:4:41: \"m\": mask is 8x8, the texture 32x32") << e[0];
}

TEST(SceneEdit, CliEditsImagesAndMapsWithTheSameParameters) {
    std::string dir = test::TempDir("cli-edit");
    std::string maps = WriteStripes(dir);
    auto r = test::RunBendrt("edit '" + maps + "' '" + dir + "/flat.exr' bend '\"float cycles_per_texel\" [0.2 0.3] "
                             "\"float gain\" 0 \"string range\" \"linear\"' --quiet");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto edited = ReadSvbrdfExr(dir + "/flat.exr");
    EXPECT_LT(Contrast(*edited), 1e-4f);
    EXPECT_GT(Contrast(*ReadSvbrdfExr(maps)), 0.3f);
    // A grey image, wavelet basis, explained.
    {
        auto out = OIIO::ImageOutput::create(dir + "/g.exr");
        OIIO::ImageSpec spec(32, 32, 1, OIIO::TypeDesc::FLOAT);
        std::vector<float> px(32 * 32);
        for (int i = 0; i < 32 * 32; ++i) px[i] = float(0.5 + 0.25 * ((i % 32) % 2));
        out->open(dir + "/g.exr", spec);
        out->write_image(OIIO::TypeDesc::FLOAT, px.data());
        out->close();
    }
    auto w = test::RunBendrt("edit '" + dir + "/g.exr' '" + dir + "/g2.exr' bend '\"string basis\" \"wavelet\" "
                             "\"string wavelet\" \"db1\" \"integer octaves\" [1] \"float gain\" 0' --explain --quiet");
    ASSERT_EQ(w.exitCode, 0) << w.err;
    EXPECT_NE(w.out.find("db1 wavelet, octaves 1"), std::string::npos) << w.out;
    auto in = OIIO::ImageInput::open(dir + "/g2.exr");
    std::vector<float> px(32 * 32);
    in->read_image(0, 0, 0, 1, OIIO::TypeDesc::FLOAT, px.data());
    // Haar, octave 1 removed: the 2-texel alternation averages out (in the log range).
    EXPECT_NEAR(px[0], px[1], 1e-5f);
    auto bad = test::RunBendrt("edit '" + dir + "/g.exr' '" + dir + "/g3.exr' bend '\"string band\" \"roughen\"'");
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.err.find("<bend parameters>:1:1: \"band\": the texel size is unknown"), std::string::npos) << bad.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/g3.exr"));
}

}  // namespace
}  // namespace bendrt
