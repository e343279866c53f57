// Texture filtering at the pixel footprint (pbrt-v4's ray differentials and MIP maps): the
// camera's footprint on a plane is the pixel's size there, the uv derivatives are the least-
// squares solution on dp/du and dp/dv, a MIP pyramid averages areas, and a texture far finer
// than the pixels renders as its average instead of aliasing. Also pbrt-v4's allowIncompletePDF
// for the infinite lights.
#include <gtest/gtest.h>

#include <fstream>

#include "materials/textures/mipmap.h"
#include "renderer/cameras/camera.h"
#include "renderer/lights/infinite_lights.h"
#include "renderer/shapes/interaction.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

TEST(RayFootprint, OrthographicFootprintIsThePixelScaledForSpp) {
    // Screen window [-1, 1]^2 over 100 pixels: 0.02 per pixel; 16 spp scale it by 1/4.
    auto cam = CreateCamera("orthographic", ParameterDictionary{}, FileLoc{}, Transform(), Point2i{100, 100});
    Vector3f dpdx, dpdy;
    cam->Approximate_dp_dxy(Point3f(0, 0, 5), Normal3f(0, 0, -1), 1, &dpdx, &dpdy);
    EXPECT_NEAR(Length(dpdx), 0.02f, 1e-5f);
    EXPECT_NEAR(Length(dpdy), 0.02f, 1e-5f);
    EXPECT_NEAR(std::abs(dpdx.x), 0.02f, 1e-5f);
    EXPECT_NEAR(std::abs(dpdy.y), 0.02f, 1e-5f);
    // Off the axis pbrt-v4's construction turns the plane towards the point: 0.2% larger here.
    cam->Approximate_dp_dxy(Point3f(0.3f, -0.2f, 5), Normal3f(0, 0, -1), 1, &dpdx, &dpdy);
    EXPECT_NEAR(Length(dpdx), 0.02f, 1e-4f);
    cam->Approximate_dp_dxy(Point3f(0, 0, 5), Normal3f(0, 0, -1), 16, &dpdx, &dpdy);
    EXPECT_NEAR(Length(dpdx), 0.005f, 1e-6f);
    // A plane tilted by 60 degrees about y stretches the x footprint by 1 / cos 60.
    cam->Approximate_dp_dxy(Point3f(0, 0, 5), Normal3f(std::sin(Radians(60)), 0, -std::cos(Radians(60))), 1, &dpdx,
                            &dpdy);
    EXPECT_NEAR(Length(dpdx), 0.04f, 1e-4f);
    EXPECT_NEAR(Length(dpdy), 0.02f, 1e-5f);
}

TEST(RayFootprint, PerspectiveDifferentialsSpanOnePixelOverTheSpp) {
    // fov 90 over 100 pixels: at the image centre a pixel spans 0.02 of the tangent, 0.2 units at
    // distance 10; the neighbour rays of GenerateDifferentials, scaled for 4 spp, half of it.
    ParameterDictionary p = ParseParameterList("\"float fov\" 90", "c");
    auto cam = CreateCamera("perspective", p, FileLoc{}, Transform(), Point2i{100, 100});
    CameraSample s{Point2f(50, 50), Point2f(0.5f, 0.5f)};
    auto ray = cam->GenerateRay(s);
    ASSERT_TRUE(ray);
    auto d = cam->GenerateDifferentials(s, ray->ray, 4);
    ASSERT_TRUE(d);
    const float t = 10 / d->dx.z;
    const Vector3f px = d->ox + d->dx * t - ray->ray.d * (10 / ray->ray.d.z);
    EXPECT_NEAR(Length(px), 0.1f, 1e-3f);
    // The camera-based approximation takes the smallest differential on the film (the corners'),
    // so it is smaller at the centre, as pbrt-v4's: sqrt(2)/3 of the centre's here.
    Vector3f dpdx, dpdy;
    cam->Approximate_dp_dxy(Point3f(0, 0, 10), Normal3f(0, 0, -1), 1, &dpdx, &dpdy);
    EXPECT_NEAR(Length(dpdx), 0.2f * std::sqrt(2.f) / 3, 2e-3f);
}

TEST(RayFootprint, UvDerivativesSolveTheTangentsLeastSquares) {
    MaterialEvalContext ctx;
    ctx.geometry.dpdu = Vector3f(1, 1, 0);
    ctx.geometry.dpdv = Vector3f(0, 1, 0);
    SetPixelFootprint(ctx, Vector3f(1, 2, 0), Vector3f(0, 3, 0));
    EXPECT_NEAR(ctx.tex.dudx, 1, 1e-6f);
    EXPECT_NEAR(ctx.tex.dvdx, 1, 1e-6f);
    EXPECT_NEAR(ctx.tex.dudy, 0, 1e-6f);
    EXPECT_NEAR(ctx.tex.dvdy, 3, 1e-6f);
    // Degenerate tangents give no footprint rather than infinities.
    ctx.geometry.dpdv = Vector3f(2, 2, 0);
    SetPixelFootprint(ctx, Vector3f(1, 2, 0), Vector3f(0, 3, 0));
    EXPECT_EQ(ctx.tex.dudx, 0);
    EXPECT_EQ(ctx.tex.dvdy, 0);
}

std::shared_ptr<Image> Checker(int w, int h) {
    auto img = std::make_shared<Image>(w, h, 1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) img->Data()[y * w + x] = float((x + y) % 2);
    return img;
}

TEST(MIPMap, LevelsAreAreaAveragesAndLookupsFollowTheFootprint) {
    auto img = std::make_shared<Image>(4, 4, 1);
    for (int i = 0; i < 16; ++i) img->Data()[i] = float(i);
    MIPMap m(img);
    ASSERT_EQ(m.Levels(), 3);
    EXPECT_EQ(m.Level(1).Width(), 2);
    EXPECT_NEAR(m.Level(1).GetChannel(0, 0, 0), (0 + 1 + 4 + 5) / 4.f, 1e-5f);
    EXPECT_NEAR(m.Level(1).GetChannel(1, 1, 0), (10 + 11 + 14 + 15) / 4.f, 1e-5f);
    EXPECT_NEAR(m.Level(2).GetChannel(0, 0, 0), 7.5f, 1e-5f);
    const Point2f centre00(0.125f, 0.125f);  // texel (0, 0)'s centre
    EXPECT_NEAR(m.Filter(centre00, {0, 0, 0, 0}, MIPFilter::Bilinear, WrapMode::Clamp).r, 0, 1e-6f);
    // A footprint of half the image (width 2 * 0.25) selects level 1: its texel (0, 0) at 0.25.
    EXPECT_NEAR(m.LevelFor(0.5f), 1, 1e-6f);
    EXPECT_NEAR(m.Filter(Point2f(0.25f, 0.25f), {0.25f, 0, 0, 0.25f}, MIPFilter::Bilinear, WrapMode::Clamp).r, 2.5f,
                1e-5f);
    // Trilinear halfway between levels 1 and 2 averages their lookups.
    const float w = std::pow(2.f, -0.5f);  // width 2 * w / 2 = 2^-0.5: level 1.5
    const float l1 = m.Filter(Point2f(0.25f, 0.25f), {0.25f, 0, 0, 0.25f}, MIPFilter::Bilinear, WrapMode::Clamp).r;
    EXPECT_NEAR(m.Filter(Point2f(0.25f, 0.25f), {w / 2, 0, 0, w / 2}, MIPFilter::Trilinear, WrapMode::Clamp).r,
                (l1 + 7.5f) / 2, 1e-4f);
    // Wider than the image: the average.
    EXPECT_NEAR(m.Filter(Point2f(0.7f, 0.2f), {2, 0, 0, 2}, MIPFilter::Bilinear, WrapMode::Clamp).r, 7.5f, 1e-5f);
    // Odd sizes halve rounding up, to 1 x 1, keeping the mean.
    MIPMap odd(Checker(5, 3));
    EXPECT_EQ(odd.Levels(), 4);
    EXPECT_EQ(odd.Level(1).Width(), 3);
    EXPECT_EQ(odd.Level(1).Height(), 2);
    EXPECT_NEAR(odd.Level(3).GetChannel(0, 0, 0), 7 / 15.f, 0.03f);
}

TEST(MIPMap, AFineCheckerboardRendersAsItsAverageNotAliased) {
    // 512 x 512 one-texel checks repeated over a plane larger than the view (so no pixel's filter
    // reaches its edge), 32 x 32 pixels over one repetition: 16 texels per pixel. Without the footprint every sample reads a 0 or a 1 (pixels alias to anything in
    // [0, 1]); with it, level 4 is uniform grey.
    const std::string dir = test::TempDir("footprint_checker");
    auto img = Checker(512, 512);
    WriteFloatImage(dir + "/checks.exr", 512, 512, 1, img->Data());
    const std::string scene =
        "LookAt 0 0 5  0 0 0  0 1 0\nCamera \"orthographic\" \"float screenwindow\" [-1 1 -1 1]\n"
        "Sampler \"independent\" \"integer pixelsamples\" 4\nIntegrator \"path\" \"integer maxdepth\" 1\n"
        "Film \"rgb\" \"integer xresolution\" 32 \"integer yresolution\" 32\nWorldBegin\n"
        "LightSource \"distant\" \"point3 from\" [0 0 5] \"point3 to\" [0 0 0] \"rgb L\" [3.14159265 3.14159265 3.14159265]\n"
        "Texture \"c\" \"spectrum\" \"imagemap\" \"string filename\" \"checks.exr\" \"string encoding\" \"linear\"\n"
        "Material \"diffuse\" \"texture reflectance\" \"c\"\n"
        "Shape \"trianglemesh\" \"point3 P\" [-2 -2 0 2 -2 0 2 2 0 -2 2 0] \"point2 uv\" [0 0 2 0 2 2 0 2] "
        "\"integer indices\" [0 1 2 0 2 3]\n";
    {
        std::ofstream f(dir + "/checks.pbrt");
        f << scene;
    }
    test::CaptureDiagnostics quiet;
    // In the RGB basis: no colour noise from sampled wavelengths, only what the texture does.
    auto r = test::RenderSceneFile(dir + "/checks.pbrt", 2, 0, true);
    const RGB mean = r.Mean(0, 0, r.width, r.height);
    EXPECT_NEAR(mean.g, 0.5f, 0.02f);
    double var = 0;
    for (int y = 0; y < r.height; ++y)
        for (int x = 0; x < r.width; ++x) var += Sqr(r.Mean(x, y, x + 1, y + 1).g - mean.g);
    EXPECT_LT(std::sqrt(var / (r.width * r.height)), 0.02) << "pixels differ: the texture aliases";
}

// A scene without named textures skips the ray differentials and each hit's footprint
// (RenderScene::ReadsPixelFootprints), because nothing can read them: its image must be the
// same, bit for bit, as the same scene's with a named constant texture, which computes them.
// (The checkerboard above is the case where they are read.)
TEST(RayFootprint, SkippingUnreadFootprintsChangesNoPixel) {
    const std::string rest = "Shape \"sphere\" \"float radius\" 1\n"
                             "AttributeBegin Translate 0 -1 0 Material \"conductor\" \"float roughness\" 0.2\n"
                             "Shape \"trianglemesh\" \"point3 P\" [-3 0 -3 3 0 -3 3 0 3 -3 0 3] "
                             "\"integer indices\" [0 1 2 0 2 3] AttributeEnd\n";
    test::CaptureDiagnostics quiet;
    const auto inline_ = test::RenderSceneText(
        test::SmallLitSceneHead() + "Material \"coateddiffuse\" \"rgb reflectance\" [0.6 0.3 0.2]\n" + rest, 2);
    const auto named = test::RenderSceneText(test::SmallLitSceneHead() +
                                                 "Texture \"c\" \"spectrum\" \"constant\" \"rgb value\" [0.6 0.3 0.2]\n"
                                                 "Material \"coateddiffuse\" \"texture reflectance\" \"c\"\n" + rest,
                                             2);
    ASSERT_EQ(inline_.pixels.size(), named.pixels.size());
    double sum = 0;
    for (size_t i = 0; i < named.pixels.size(); ++i) {
        sum += named.pixels[i].g;
        ASSERT_EQ(inline_.pixels[i].r, named.pixels[i].r) << "pixel " << i;
        ASSERT_EQ(inline_.pixels[i].g, named.pixels[i].g) << "pixel " << i;
        ASSERT_EQ(inline_.pixels[i].b, named.pixels[i].b) << "pixel " << i;
    }
    EXPECT_GT(sum, 0);  // something was rendered
}

TEST(InfiniteLights, IncompletePdfLeavesTheDimSkyToBsdfSampling) {
    const SpectralValue white{nullptr, RGB(1.f)};
    UniformInfiniteLight sky(white);
    sky.Preprocess(Bounds3f{Point3f(-1, -1, -1), Point3f(1, 1, 1)});
    LightSampleContext ctx;
    EXPECT_TRUE(sky.SampleLi(ctx, Point2f(0.3f, 0.6f), 0.5f));
    EXPECT_GT(sky.PDF_Li(ctx, Vector3f(0, 0, 1), Point3f(), Normal3f()), 0);
    ctx.allowIncompletePDF = true;
    EXPECT_FALSE(sky.SampleLi(ctx, Point2f(0.3f, 0.6f), 0.5f));
    EXPECT_EQ(sky.PDF_Li(ctx, Vector3f(0, 0, 1), Point3f(), Normal3f()), 0);
    // An image light: its compensated density is zero where it is at or below its average and
    // still integrates to one over the sphere.
    auto img = std::make_shared<Image>(32, 16, 3);
    for (int i = 0; i < 32 * 16 * 3; ++i) img->Data()[i] = 0.1f;
    for (int y = 2; y < 4; ++y)
        for (int x = 10; x < 12; ++x)
            for (int c = 0; c < 3; ++c) img->Data()[(y * 32 + x) * 3 + c] = 50;
    ImageInfiniteLight env(Transform(), img, 1, "test");
    env.Preprocess(Bounds3f{Point3f(-1, -1, -1), Point3f(1, 1, 1)});
    LightSampleContext inc;
    inc.allowIncompletePDF = true;
    const Vector3f dim(0.6f, 0, -0.8f);
    EXPECT_GT(env.PDF_Li(LightSampleContext{}, dim, Point3f(), Normal3f()), 0);
    EXPECT_EQ(env.PDF_Li(inc, dim, Point3f(), Normal3f()), 0);
    double integral = 0;
    const int n = 400;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < 2 * n; ++j) {
            const double theta = (i + 0.5) * Pi / n, phi = (j + 0.5) * Pi / n;
            const Vector3f w(float(std::sin(theta) * std::cos(phi)), float(std::sin(theta) * std::sin(phi)),
                             float(std::cos(theta)));
            integral += env.PDF_Li(inc, w, Point3f(), Normal3f()) * std::sin(theta) * (Pi / n) * (Pi / n);
        }
    EXPECT_NEAR(integral, 1, 0.02);
    for (int k = 0; k < 64; ++k) {
        auto s = env.SampleLi(inc, Point2f((k + 0.5f) / 64, float((k * 37) % 64 + 0.5f) / 64), 0.5f);
        ASSERT_TRUE(s);
        EXPECT_GT(s->L.MaxComponent(), 1) << "a sample in the dim sky";
    }
}

}  // namespace
}  // namespace bendrt
