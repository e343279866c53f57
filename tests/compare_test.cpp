// bendrt compare: on a frontal quad with a known footprint the image-space edit equals the
// material-space one (C = B); on a sphere it fails at grazing angles (grazing SSIM < frontal);
// the report opens in headless Chromium with every image loaded and no console error; bad input.
#include <gtest/gtest.h>


#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "materials/svbrdf_exr.h"
#include "materials/textures/image.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

std::vector<float> ReadRgb(const std::string &path) { return test::ReadImagePixels(path); }  // A/B/C are RGB

nlohmann::json ReadJson(const std::string &path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

// A 64 x 64 coloured SVBRDF without specular (Rs = 0), 0.1 mm texels: waves at 4, 12 and 24
// cycles per texture (0.625, 1.875 and 3.75 cycles/mm).
std::string WriteWaves(const std::string &dir) {
    TextureStack s(64, 64, 0.1f);
    auto plane = [&](float scale) {
        std::vector<float> p(64 * 64);
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x)
                p[y * 64 + x] = scale * float(0.32 + 0.06 * std::cos(2 * M_PI * 4 * x / 64) +
                                              0.04 * std::cos(2 * M_PI * 12 * y / 64) + 0.03 * std::cos(2 * M_PI * 24 * (x + y) / 64));
        return p;
    };
    s.AddPlane("Rd.R", plane(1.0f));
    s.AddPlane("Rd.G", plane(0.8f));
    s.AddPlane("Rd.B", plane(0.6f));
    for (const char *c : {"Rs.R", "Rs.G", "Rs.B"}) s.AddPlane(c, std::vector<float>(64 * 64, 0.f));
    for (const char *c : {"nu", "nv"}) s.AddPlane(c, std::vector<float>(64 * 64, 10.f));
    WriteSvbrdfExr(dir + "/w.exr", SvbrdfMaps(std::move(s)));
    return dir + "/w.exr";
}

// The waves texture on a frontal quad, orthographic at one pixel per texel with the pixel centre
// on the texel centre (a 1e-3-pixel box filter), lit by a distant light along the view;
// `extra` goes between the Texture and the Material (a Mask).
std::string FrontalQuadScene(const std::string &extra) {
    return R"(LookAt 0 0 -5  0 0 0  0 1 0
Camera "orthographic" "float screenwindow" [-1 1 -1 1]
Sampler "independent" "integer pixelsamples" 1
PixelFilter "box" "float xradius" 0.001 "float yradius" 0.001
Integrator "path" "integer maxdepth" 1
Film "rgb" "integer xresolution" 64 "integer yresolution" 64
WorldBegin
LightSource "distant" "point3 from" [0 0 -5] "point3 to" [0 0 0] "rgb L" [3.14159 3.14159 3.14159]
Texture "w" "spectrum" "svbrdf" "string filename" "w.exr"
)" + extra + R"(Material "svbrdf" "texture svbrdf" "w"
Shape "trianglemesh" "integer indices" [0 1 2 0 2 3] "point3 P" [1 -1 0  -1 -1 0  -1 1 0  1 1 0]
    "point2 uv" [0 0 1 0 1 1 0 1]
)";
}

// Frontal, orthographic, one pixel per texel with the pixel centre on the texel centre (a
// 1e-3-pixel box filter), lit by a distant light along the view: A = k Rd exactly (f of the
// diffuse AS lobe is proportional to Rd at fixed directions, Rs = 0), so bending A's log
// luminance equals bending Rd's, up to the 1e-5 of the log range: |C - B| <= 1e-3 |B|. That
// holds where transport is linear in RGB: the renders are in the RGB basis (--rgb-basis).
TEST(Compare, FrontalQuadAtOneTexelPerPixelMatchesTheMaterialEdit) {
    std::string dir = test::TempDir("compare-quad");
    WriteWaves(dir);
    test::WriteFile(dir + "/q.pbrt", FrontalQuadScene(""));
    auto r = test::RunBendrt("compare '" + dir + "/q.pbrt' --texture w --edit 'bend \"float cpmm\" [1.5 2.5] \"float gain\" 2' "
                             "-o '" + dir + "/out' --quiet --rgb-basis");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto m = ReadJson(dir + "/out/metrics.json");
    EXPECT_NEAR(m["mm_per_pixel"].get<double>(), 0.1, 1e-5);
    auto A = ReadRgb(dir + "/out/A.exr"), B = ReadRgb(dir + "/out/B.exr"), C = ReadRgb(dir + "/out/C.exr");
    ASSERT_EQ(A.size(), B.size());
    ASSERT_EQ(B.size(), C.size());
    double changed = 0;
    for (size_t i = 0; i < B.size(); ++i) {
        ASSERT_NEAR(C[i], B[i], 1e-3 * std::abs(B[i]) + 1e-6) << "value " << i;
        changed += std::abs(B[i] - A[i]);
    }
    EXPECT_GT(changed / B.size(), 0.005);  // the edit did change the image
    EXPECT_GT(m["frontal"]["ssim"].get<double>(), 0.999);
    EXPECT_EQ(m["frontal"]["pixels"].get<int>(), 64 * 64);
    // Bands given per texel are carried into image space through mm: the same result.
    auto r2 = test::RunBendrt("compare '" + dir + "/q.pbrt' --texture w --edit 'bend \"float cycles_per_texel\" [0.15 0.25] "
                              "\"float gain\" 2' -o '" + dir + "/out2' --quiet --rgb-basis");
    ASSERT_EQ(r2.exitCode, 0) << r2.err;
    auto C2 = ReadRgb(dir + "/out2/C.exr");
    for (size_t i = 0; i < C.size(); ++i) ASSERT_NEAR(C2[i], C[i], 1e-5 * std::abs(C[i]) + 1e-7);
}

// The same quad with a masked edit: a mask that is 0 on the file's bottom half and rises from 0
// to 1 across the columns of its top half. Image space looks the mask up through each pixel's
// uv, so C follows B per pixel as closely as unmasked (one pixel per texel), where alpha is 0
// both equal A, and the edited region is the top half, not a flipped or mirrored one.
TEST(Compare, AMaskedEditIsMaskedInImageSpaceThroughTheUvs) {
    std::string dir = test::TempDir("compare-masked");
    WriteWaves(dir);
    std::vector<float> mask(64 * 64, 0.f);
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 64; ++x) mask[y * 64 + x] = float(x) / 63.f;
    WriteFloatImage(dir + "/m.exr", 64, 64, 1, mask.data(), {"A"});
    test::WriteFile(dir + "/q.pbrt", FrontalQuadScene("Mask \"m\" \"image\" \"string filename\" \"m.exr\"\n"));
    auto r = test::RunBendrt("compare '" + dir + "/q.pbrt' --texture w --edit 'bend \"float cpmm\" [1.5 2.5] \"float gain\" 3 "
                             "\"string mask\" \"m\"' -o '" + dir + "/out' --quiet --rgb-basis");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto A = ReadRgb(dir + "/out/A.exr"), B = ReadRgb(dir + "/out/B.exr"), C = ReadRgb(dir + "/out/C.exr");
    ASSERT_EQ(A.size(), 64u * 64u * 3u);
    ASSERT_EQ(C.size(), A.size());
    double changedTop = 0, changedBottom = 0, changedLeft = 0, changedRight = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            for (int c = 0; c < 3; ++c) {
                const size_t i = (size_t(y) * 64 + x) * 3 + c;
                ASSERT_NEAR(C[i], B[i], 2e-3 * std::abs(B[i]) + 1e-6) << "pixel " << x << ", " << y;
                const double d = std::abs(B[i] - A[i]);
                (y < 32 ? changedTop : changedBottom) += d;
                if (y < 32 && x < 8) changedLeft += d;
                if (y < 32 && x >= 56) changedRight += d;
            }
    // The quad's v = 1 is the image's top, which is the file's row 0: the edit lands on the top
    // half (B and C alike, C following B per pixel above); alpha's ramp across the columns shows.
    EXPECT_GT(changedTop, 50 * changedBottom + 1e-9) << "the edit landed on the mask's top half";
    EXPECT_GT(std::max(changedLeft, changedRight), 4 * std::min(changedLeft, changedRight)) << "alpha rises across the columns";
    auto m = ReadJson(dir + "/out/metrics.json");
    EXPECT_GT(m["frontal"]["ssim"].get<double>(), 0.999);
    // A mask that is not the texture's size is refused, naming both sizes.
    std::vector<float> small(32 * 32, 1.f);
    WriteFloatImage(dir + "/m.exr", 32, 32, 1, small.data(), {"A"});
    auto bad = test::RunBendrt("compare '" + dir + "/q.pbrt' --texture w --edit 'bend \"float cpmm\" [1.5 2.5] \"float gain\" 3 "
                               "\"string mask\" \"m\"' -o '" + dir + "/bad' --quiet");
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.err.find("32x32"), std::string::npos) << bad.err;
}

TEST(Compare, SphereDisagreesAtGrazingAnglesAndTheReportLoadsInChromium) {
    std::string dir = test::TempDir("compare-sphere");
    test::WriteFile(dir + "/s.pbrt", std::string(R"(LookAt 0 0 -4  0 0 0  0 1 0
Camera "perspective" "float fov" 35
Sampler "zsobol" "integer pixelsamples" 16
Integrator "path" "integer maxdepth" 1
Film "rgb" "integer xresolution" 96 "integer yresolution" 96
WorldBegin
LightSource "infinite" "rgb L" [1 1 1]
Texture "leather" "spectrum" "svbrdf" "string filename" ")") + test::Asset("leather.exr") + R"("
    "float uscale" 2 "float vscale" 1
Material "svbrdf" "texture svbrdf" "leather"
Rotate -90 1 0 0
Shape "sphere"
)");
    // roughen: periods of 0.8 - 1.9 mm, a few pixels, far below the sphere's size in the image
    // (bands of tens of pixels also pick up the silhouette's ringing; see the README).
    auto r = test::RunBendrt("compare '" + dir + "/s.pbrt' --texture leather --edit 'bend \"string band\" \"roughen\" "
                             "\"float gain\" 2.5' -o '" + dir + "/out' --quiet");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto m = ReadJson(dir + "/out/metrics.json");
    ASSERT_GT(m["frontal"]["pixels"].get<int>(), 50);
    ASSERT_GT(m["grazing"]["pixels"].get<int>(), 50);
    EXPECT_LT(m["grazing"]["ssim"].get<double>(), m["frontal"]["ssim"].get<double>()) << m.dump(2);
    for (const char *f : {"A.png", "B.png", "C.png", "diff_BA.png", "diff_CB.png", "ssim_CB.png", "crop_frontal_B.png",
                          "crop_grazing_C.png", "index.html"})
        EXPECT_TRUE(std::filesystem::exists(dir + "/out/" + f)) << f;
    // The page in headless Chromium: every image loads, nothing on the console; a screenshot.
    const std::string page = "file://" + dir + "/out/index.html";
    const std::string flags = "--headless=new --no-sandbox --disable-gpu --hide-scrollbars --virtual-time-budget=5000 ";
    std::string cmd = "chromium " + flags + "--enable-logging=stderr --v=0 --dump-dom '" + page + "' >'" + dir +
                      "/dom.html' 2>'" + dir + "/console.txt'";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << "chromium failed: " << cmd;
    std::string domText = test::ReadFile(dir + "/dom.html"), consoleText = test::ReadFile(dir + "/console.txt");
    EXPECT_NE(domText.find("data-images-loaded=\"all\""), std::string::npos) << domText.substr(0, 400);
    EXPECT_EQ(consoleText.find(":CONSOLE"), std::string::npos) << consoleText;
    const std::string shot = std::filesystem::path(BENDRT_BINARY).parent_path().string() + "/test-artifacts/compare-report.png";
    std::filesystem::create_directories(std::filesystem::path(shot).parent_path());
    cmd = "chromium " + flags + "--window-size=1280,2000 --screenshot='" + shot + "' '" + page + "' >/dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    EXPECT_GT(std::filesystem::file_size(shot), 10000u);
}

TEST(Compare, BadInputIsAOneLineError) {
    std::string dir = test::TempDir("compare-bad");
    WriteWaves(dir);
    test::WriteFile(dir + "/q.pbrt", "Film \"rgb\" \"integer xresolution\" 8 \"integer yresolution\" 8\nWorldBegin\n"
                                     "Texture \"w\" \"spectrum\" \"svbrdf\" \"string filename\" \"w.exr\"\n"
                                     "Texture \"c\" \"spectrum\" \"checkerboard\"\nMaterial \"svbrdf\" \"texture svbrdf\" \"w\"\n"
                                     "Translate 0 0 3\nShape \"sphere\"\n");
    auto run = [&](const std::string &args) {
        return test::RunBendrt("compare '" + dir + "/q.pbrt' " + args + " --quiet");
    };
    auto r = run("--texture nope --edit 'bend \"float gain\" 2' -o '" + dir + "/o1'");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("--texture: \"nope\": no spectrum texture of that name in the scene"), std::string::npos) << r.err;
    r = run("--texture c --edit 'bend \"float gain\" 2' -o '" + dir + "/o1'");
    EXPECT_NE(r.err.find("not a measured (editable) texture"), std::string::npos) << r.err;
    // The operator's errors read as they do in a scene file, at "<--edit>:1:col".
    r = run("--texture w --edit 'bend \"string band\" \"roughen\" \"float gian\" 2' -o '" + dir + "/o1'");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("<--edit>:1:30: \"gian\": unused parameter."), std::string::npos) << r.err;
    r = run("--texture w --edit 'blur' -o '" + dir + "/o1'");
    EXPECT_NE(r.err.find("\"blur\": edit operator unknown (bend, cortex)"), std::string::npos) << r.err;
    test::WriteFile(dir + "/afile", "x");
    r = run("--texture w --edit 'bend \"string band\" \"roughen\"' -o '" + dir + "/afile/sub'");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("cannot create the output directory"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/o1/index.html"));
}

}  // namespace
}  // namespace bendrt
