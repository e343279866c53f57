// Lights (environment-map importance sampling, spot falloff, area-light pdfs), cameras
// (fov on the shorter axis, left-handedness) and textures.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include "materials/textures/texture_registry.h"
#include "renderer/cameras/camera.h"
#include "core/rng.h"
#include "renderer/lights/diffuse_area_light.h"
#include "renderer/lights/infinite_lights.h"
#include "renderer/lights/point_lights.h"
#include "renderer/shapes/triangle_mesh.h"
#include "tests/chi2.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

std::shared_ptr<Image> Environment(int w, int h) {
    auto img = std::make_shared<Image>(w, h, 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float v = 0.2f + (x == w / 3 && y == h / 4 ? 500.f : 0.f) + 0.5f * float(y) / h;
            for (int c = 0; c < 3; ++c) img->Data()[(size_t(y) * w + x) * 3 + c] = v * (c + 1);
        }
    return img;
}

class EnvMapTest : public ::testing::TestWithParam<std::pair<int, int>> {};

TEST_P(EnvMapTest, SamplingMatchesPdfAndIntegratesToOne) {
    auto [w, h] = GetParam();
    ImageInfiniteLight light(Rotate(30, Vector3f(1, 1, 0)), Environment(w, h), 1, "test");
    Bounds3f b;
    b.Extend(Point3f(-1, -1, -1));
    b.Extend(Point3f(1, 1, 1));
    light.Preprocess(b);
    LightSampleContext ctx{Point3f(0, 0, 0), Normal3f()};
    auto r = test::Chi2Test(
        [&](float u0, Point2f u) -> std::optional<test::DirectionSample> {
            auto s = light.SampleLi(ctx, u, u0);
            if (!s) return std::nullopt;
            return test::DirectionSample{s->wi, s->pdf};
        },
        [&](const Vector3f &wi) { return light.PDF_Li(ctx, wi, Point3f(), Normal3f()); }, 1000000, 2, 20, 40);
    EXPECT_TRUE(r.passed) << r.message;
    EXPECT_NEAR(r.pdfIntegral, 1, 0.02);
    // Le along a direction equals the radiance SampleLi reports for it.
    RNG rng(4);
    for (int i = 0; i < 100; ++i) {
        auto s = light.SampleLi(ctx, {rng.Uniform(), rng.Uniform()}, 0);
        ASSERT_TRUE(s);
        SampledSpectrum le = light.Le(Ray(Point3f(), s->wi), ctx.lambda);
        EXPECT_NEAR(le[1], s->L[1], 1e-3f * std::max(1.f, s->L[1]));
    }
}

INSTANTIATE_TEST_SUITE_P(Layouts, EnvMapTest, ::testing::Values(std::make_pair(64, 32), std::make_pair(32, 32)));

TEST(EqualArea, RoundTripsAndIsUnitLength) {
    RNG rng(2);
    for (int i = 0; i < 1000; ++i) {
        Point2f p(rng.Uniform(), rng.Uniform());
        Vector3f d = EqualAreaSquareToSphere(p);
        EXPECT_NEAR(Length(d), 1, 1e-5);
        Point2f q = EqualAreaSphereToSquare(d);
        EXPECT_NEAR(p.x, q.x, 1e-4);
        EXPECT_NEAR(p.y, q.y, 1e-4);
    }
}

TEST(Lights, SpotFalloffAndPointInverseSquare) {
    SpotLight spot(Point3f(0, 0, 0), Vector3f(0, 0, 1), SpectralValue{nullptr, RGB(1.f)}, 30, 10);
    EXPECT_EQ(spot.Falloff(std::cos(Radians(10))), 1.f);
    EXPECT_EQ(spot.Falloff(std::cos(Radians(31))), 0.f);
    float mid = spot.Falloff(std::cos(Radians(25)));
    EXPECT_GT(mid, 0.f);
    EXPECT_LT(mid, 1.f);
    PointLight point(Point3f(0, 0, 0), SpectralValue{nullptr, RGB(4.f)});
    auto s = point.SampleLi({Point3f(0, 0, 2), Normal3f()}, {0, 0}, 0);
    ASSERT_TRUE(s);
    EXPECT_FLOAT_EQ(s->L[0], 1.f);
    EXPECT_NEAR(s->wi.z, -1, 1e-6);
}

TEST(Lights, AreaLightPdfAgreesWithItsSamples) {
    MeshData m;
    m.p = {{-1, -1, 2}, {1, -1, 2}, {1, 1, 2}, {-1, 1, 2}};
    m.indices = {0, 1, 2, 0, 2, 3};
    TriangleMesh quad(Transform(), true, m);  // reversed: faces -z, towards the origin
    DiffuseAreaLight light(&quad, SpectralValue{nullptr, RGB(1.f)}, false);
    LightSampleContext ctx{Point3f(0.2f, 0.1f, 0), Normal3f(0, 0, 1)};
    RNG rng(8);
    for (int i = 0; i < 1000; ++i) {
        auto s = light.SampleLi(ctx, {rng.Uniform(), rng.Uniform()}, rng.Uniform());
        ASSERT_TRUE(s);
        float pdf = light.PDF_Li(ctx, s->wi, s->pLight, s->nLight);
        ASSERT_NEAR(pdf, s->pdf, 1e-3f * pdf);
    }
    DiffuseAreaLight back(&quad, SpectralValue{nullptr, RGB(1.f)}, false);
    const SampledWavelengths rgb = SampledWavelengths::RGB();
    EXPECT_TRUE(back.L(Point3f(), Normal3f(0, 0, -1), Vector3f(0, 0, 1), rgb).IsBlack());
    EXPECT_FALSE(back.L(Point3f(), Normal3f(0, 0, -1), Vector3f(0, 0, -1), rgb).IsBlack());
}

TEST(Cameras, FovSpansTheShorterAxisAndWorldXIsImageRight) {
    // 200 x 100 image, fov 90: the shorter (vertical) axis spans +-45 degrees.
    Transform camFromWorld = LookAt(Point3f(0, 0, 0), Point3f(0, 0, 1), Vector3f(0, 1, 0));
    ParameterDictionary none;
    std::vector<ParsedParameter> pp(1);
    pp[0].type = "float";
    pp[0].name = "fov";
    pp[0].numbers = {90};
    auto cam = CreateCamera("perspective", ParameterDictionary(pp), FileLoc{}, camFromWorld, {200, 100});
    auto top = cam->GenerateRay({Point2f(100, 0), Point2f()});
    ASSERT_TRUE(top);
    EXPECT_EQ(top->weight, 1);
    EXPECT_NEAR(top->ray.d.y / top->ray.d.z, 1, 1e-5);  // 45 degrees up at the top edge
    auto right = cam->GenerateRay({Point2f(200, 50), Point2f()})->ray;
    EXPECT_NEAR(right.d.x / right.d.z, 2, 1e-5);  // aspect 2 on the longer axis
    EXPECT_GT(right.d.x, 0);  // world +x appears on the image's right
    auto ortho = CreateCamera("orthographic", none, FileLoc{}, camFromWorld, {100, 100});
    auto o = ortho->GenerateRay({Point2f(0, 0), Point2f()})->ray;
    EXPECT_NEAR(o.o.x, -1, 1e-6);
    EXPECT_NEAR(o.o.y, 1, 1e-6);
    EXPECT_NEAR(o.d.z, 1, 1e-6);
}

TEST(Cameras, ThinLensRaysMeetOnTheFocalPlane) {
    Transform camFromWorld = LookAt(Point3f(0, 0, 0), Point3f(0, 0, 1), Vector3f(0, 1, 0));
    PerspectiveCamera cam(Inverse(camFromWorld), {64, 64}, {-1, 1, -1, 1}, 60, 0.5f, 7);
    CameraSample a{Point2f(20, 40), Point2f(0.1f, 0.2f)}, b{Point2f(20, 40), Point2f(0.9f, 0.7f)};
    Ray ra = cam.GenerateRay(a)->ray, rb = cam.GenerateRay(b)->ray;
    EXPECT_GT(Distance(ra.o, rb.o), 0.1f);  // different points on the lens
    Point3f pa = ra(7 / ra.d.z), pb = rb(7 / rb.d.z);
    EXPECT_NEAR(Distance(pa, pb), 0, 1e-4);  // ... one point in focus at z = 7
}

TEST(Textures, CheckerboardScaleAndImagemap) {
    std::string dir = test::TempDir("tex");
    // A 2x1 sRGB PNG: left texel 128 (linear 0.2158), right 255.
    {
        auto out = OIIO::ImageOutput::create(dir + "/t.png");
        OIIO::ImageSpec spec(2, 1, 1, OIIO::TypeDesc::UINT8);
        uint8_t px[2] = {128, 255};
        ASSERT_TRUE(out->open(dir + "/t.png", spec));
        out->write_image(OIIO::TypeDesc::UINT8, px);
        out->close();
    }
    auto desc = ParseSceneString(R"(WorldBegin
Texture "img" "spectrum" "imagemap" "string filename" "t.png" "string filter" "point"
Texture "half" "float" "constant" "float value" 0.5
Texture "scaled" "spectrum" "scale" "texture tex" "img" "texture scale" "half"
Texture "checks" "spectrum" "checkerboard" "float uscale" 2 "float vscale" 2 "rgb tex1" [1 0 0] "rgb tex2" [0 0 1]
Texture "mixed" "spectrum" "mix" "texture tex1" "img" "rgb tex2" [0 1 0] "float amount" 0.25
Texture "bychecks" "spectrum" "mix" "texture tex1" "checks" "texture tex2" "img" "texture amount" "half"
Texture "defaults" "float" "mix"
Material "diffuse" "texture reflectance" "scaled"
Shape "sphere"
)", "tex.pbrt", dir);
    EXPECT_NO_THROW(RenderScene scene(desc, RenderOptions{}));
    NamedTextures named;
    Transform id;
    for (const auto &t : desc.textures) {
        TextureCreateContext ctx{t.params, t.loc, id, named, dir, t.isFloat};
        (t.isFloat ? named.floats : named.spectra)[t.name] = CreateTexture(t.type, ctx);
    }
    TextureEvalContext left{Point3f(), Point2f(0.25f, 0.5f)}, right{Point3f(), Point2f(0.75f, 0.5f)};
    EXPECT_NEAR(named.spectra["img"]->Evaluate(left).r, SRGBToLinear(128 / 255.f), 1e-5);
    EXPECT_NEAR(named.spectra["img"]->Evaluate(right).r, 1, 1e-6);
    EXPECT_NEAR(named.spectra["scaled"]->Evaluate(right).g, 0.5, 1e-6);
    EXPECT_EQ(named.spectra["checks"]->Evaluate({Point3f(), Point2f(0.1f, 0.1f)}), RGB(1, 0, 0));
    EXPECT_EQ(named.spectra["checks"]->Evaluate({Point3f(), Point2f(0.6f, 0.1f)}), RGB(0, 0, 1));
    EXPECT_EQ(named.spectra["checks"]->Evaluate({Point3f(), Point2f(0.6f, 0.6f)}), RGB(1, 0, 0));
    // mix: (1 - amount) tex1 + amount tex2, pbrt-v4's defaults tex1 0, tex2 1, amount 0.5.
    const float l = SRGBToLinear(128 / 255.f);
    RGB m = named.spectra["mixed"]->Evaluate(left);
    EXPECT_NEAR(m.r, 0.75f * l, 1e-6);
    EXPECT_NEAR(m.g, 0.75f * l + 0.25f, 1e-6);
    RGB c = named.spectra["bychecks"]->Evaluate({Point3f(), Point2f(0.1f, 0.1f)});  // red check, img's left texel
    EXPECT_NEAR(c.r, 0.5f * 1 + 0.5f * l, 1e-6);
    EXPECT_NEAR(c.b, 0.5f * l, 1e-6);
    EXPECT_FLOAT_EQ(named.floats["defaults"]->EvaluateFloat(left), 0.5f);
}

// directionmix (pbrt-v4's DirectionMixTexture): amount = |n . dir| with dir in the texture's
// space (here rotated 90 degrees about x: +y becomes +z), tex1 facing dir, tex2 across it.
TEST(Textures, DirectionMixWeighsByTheNormalAgainstDir) {
    auto desc = ParseSceneString("WorldBegin\nTexture \"d\" \"spectrum\" \"directionmix\" \"rgb tex1\" [1 0 0] "
                                 "\"rgb tex2\" [0 0 1] \"vector3 dir\" [0 1 0]\n"
                                 "Texture \"bad\" \"float\" \"directionmix\" \"vector3 dir\" [0 0 0]\n",
                                 "dm.pbrt", ".");
    NamedTextures named;
    const Transform rot = Rotate(90, Vector3f(1, 0, 0));
    const auto &t = desc.textures[0];
    auto d = CreateTexture(t.type, TextureCreateContext{t.params, t.loc, rot, named, ".", t.isFloat});
    auto at = [&](const Vector3f &n) { return d->Evaluate(TextureEvalContext{Point3f(), Point2f(), n}); };
    EXPECT_NEAR(at(Vector3f(0, 0, 1)).r, 1, 1e-6);
    EXPECT_NEAR(at(Vector3f(0, 0, -1)).r, 1, 1e-6);  // |n . dir|: both sides
    EXPECT_NEAR(at(Vector3f(0, 1, 0)).b, 1, 1e-6);
    const float c = std::cos(Radians(60));
    RGB m = at(Vector3f(0, std::sin(Radians(60)), c));
    EXPECT_NEAR(m.r, c, 1e-5);
    EXPECT_NEAR(m.b, 1 - c, 1e-5);
    const auto &b = desc.textures[1];
    auto e = test::ErrorsOf([&] { CreateTexture(b.type, TextureCreateContext{b.params, b.loc, rot, named, ".", b.isFloat}); });
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0], "dm.pbrt:3:38: directionmix: \"dir\" must not be the zero vector");
}

}  // namespace
}  // namespace bendrt
