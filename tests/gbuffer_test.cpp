// G-buffer AOVs against analytic values: a sphere's position, normal and depth at the image
// centre; the footprint of a frontal quad at a known distance, in scene units, uv and mm of its
// SVBRDF; material ids; and `Film "gbuffer"` writing the channels into the EXR.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cmath>

#include "materials/svbrdf_exr.h"
#include "renderer/render/gbuffer.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

TEST(GBuffer, SphereNormalDepthAndPosition) {
    RenderScene scene(ParseSceneString("Film \"rgb\" \"integer xresolution\" 33 \"integer yresolution\" 33\n"
                                       "Camera \"perspective\" \"float fov\" 30\nWorldBegin\n"
                                       "Material \"diffuse\" \"rgb reflectance\" [0.5 0.5 0.5]\n"
                                       "Translate 0 0 5\nShape \"sphere\"\n",
                                       "g.pbrt"),
                      RenderOptions{});
    GBuffer g = ComputeGBuffer(scene, PixelBounds{0, 0, 33, 33}, 2);
    // Pixel 16 is the centre: the ray hits (0, 0, 4) with normal -z, depth 4.
    EXPECT_NEAR(g.At("P.Z", 16, 16), 4, 1e-4);
    EXPECT_NEAR(g.At("P.X", 16, 16), 0, 1e-4);
    EXPECT_NEAR(g.At("Ng.Z", 16, 16), -1, 1e-4);
    EXPECT_NEAR(g.At("Ns.Z", 16, 16), -1, 1e-4);
    EXPECT_NEAR(g.At("Z", 16, 16), 4, 1e-4);
    EXPECT_NEAR(g.At("cosView", 16, 16), 1, 1e-4);
    EXPECT_NEAR(g.At("albedo.G", 16, 16), 0.5, 1e-3);  // Lambertian: the albedo is the reflectance
    const int id = int(g.At("materialId", 16, 16));  // #1 is the default material, #2 this one
    ASSERT_EQ(id, 2);
    EXPECT_EQ(scene.MaterialLabels()[id - 1].rfind("Material #2: diffuse", 0), 0u) << scene.MaterialLabels()[id - 1];
    EXPECT_EQ(g.At("materialId", 0, 0), 0.f);  // the corner sees no surface
    // Off centre, the normal is (p - c) / r and |n . v| falls towards the rim.
    for (int x : {20, 24}) {
        const float px = g.At("P.X", x, 16), py = g.At("P.Y", x, 16), pz = g.At("P.Z", x, 16);
        EXPECT_NEAR(px * px + py * py + (pz - 5) * (pz - 5), 1, 1e-3);
        EXPECT_NEAR(g.At("Ng.X", x, 16), px, 1e-3);
        EXPECT_NEAR(g.At("Ng.Z", x, 16), pz - 5, 1e-3);
    }
    EXPECT_LT(g.At("cosView", 24, 16), g.At("cosView", 20, 16));
}

TEST(GBuffer, FootprintOfAFrontalQuadAtAKnownDistance) {
    std::string dir = test::TempDir("gbuffer");
    TextureStack s(64, 32, 0.2f);  // 64 x 32 texels of 0.2 mm
    for (const char *c : {"Rd.R", "Rd.G", "Rd.B"}) s.AddPlane(c, std::vector<float>(64 * 32, 0.4f));
    for (const char *c : {"Rs.R", "Rs.G", "Rs.B"}) s.AddPlane(c, std::vector<float>(64 * 32, 0.05f));
    for (const char *c : {"nu", "nv"}) s.AddPlane(c, std::vector<float>(64 * 32, 10.f));
    WriteSvbrdfExr(dir + "/m.exr", SvbrdfMaps(std::move(s)));
    // A 2 x 2 quad at distance 10 under a 40-degree perspective camera, 100 x 100 pixels; the
    // texture repeats 3 x 2 times over it.
    RenderScene scene(ParseSceneString(R"(Film "rgb" "integer xresolution" 100 "integer yresolution" 100
Camera "perspective" "float fov" 40
WorldBegin
Texture "m" "spectrum" "svbrdf" "string filename" "m.exr" "float uscale" 3 "float vscale" 2
Material "svbrdf" "texture svbrdf" "m"
Shape "trianglemesh" "integer indices" [0 1 2 0 2 3] "point3 P" [-1 -1 10  1 -1 10  1 1 10  -1 1 10]
    "point2 uv" [0 0 1 0 1 1 0 1]
)",
                                       "q.pbrt", dir),
                      RenderOptions{});
    GBuffer g = ComputeGBuffer(scene, PixelBounds{0, 0, 100, 100}, 2);
    const double pixel = 2 * 10 * std::tan(20 * M_PI / 180) / 100;  // scene units per pixel at z = 10
    const double uvPerPixel = pixel / 2;                            // the quad spans 2 units of uv 1
    const double mm = uvPerPixel * std::sqrt(3.0 * 2.0 * 64 * 32) * 0.2;
    for (auto [x, y] : {std::pair{50, 50}, {45, 55}, {52, 47}}) {
        EXPECT_NEAR(g.At("footprint.world", x, y), pixel, 1e-3 * pixel) << x << "," << y;
        EXPECT_NEAR(g.At("footprint.uv", x, y), uvPerPixel, 1e-3 * uvPerPixel) << x << "," << y;
        EXPECT_NEAR(g.At("footprint.mm", x, y), mm, 1e-3 * mm) << x << "," << y;
        EXPECT_NEAR(g.At("cosView", x, y), 1, 2e-3);
    }
}

TEST(GBuffer, FilmGbufferWritesTheAovChannels) {
    std::string dir = test::TempDir("gbuffer-film");
    test::WriteFile(dir + "/g.pbrt", "Film \"gbuffer\" \"integer xresolution\" 8 \"integer yresolution\" 8\n"
                                     "Sampler \"independent\" \"integer pixelsamples\" 2\nWorldBegin\n"
                                     "LightSource \"infinite\"\nTranslate 0 0 3\nShape \"sphere\"\n");
    auto r = test::RunBendrt("render '" + dir + "/g.pbrt' -o '" + dir + "/g.exr' --quiet");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.err.find("written as"), std::string::npos) << r.err;
    auto in = OIIO::ImageInput::open(dir + "/g.exr");
    ASSERT_TRUE(in);
    const auto &names = in->spec().channelnames;
    for (const char *c : {"R", "G", "B", "P.X", "Ng.Z", "Ns.Z", "u", "v", "albedo.R", "Z", "materialId", "footprint.mm"})
        EXPECT_NE(std::find(names.begin(), names.end(), c), names.end()) << c;
    EXPECT_NE(in->spec().get_string_attribute("bendrt:materialIds").find("1 = Material #1: diffuse"), std::string::npos)
        << in->spec().get_string_attribute("bendrt:materialIds");
}

}  // namespace
}  // namespace bendrt
