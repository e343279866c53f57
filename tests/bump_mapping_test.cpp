// Bump and normal mapping (pbrt-v4's "displacement" and "normalmap" on every material), against
// the normals of the displaced surfaces themselves: a linear ramp on a plane, a displacement
// growing with v on a sphere (closed form in spherical coordinates, which needs the dn/dv term),
// a tilted normal-map texel, and a rendered quad whose brightness follows the tilted normal.
#include <gtest/gtest.h>

#include "materials/bump_mapping.h"
#include "renderer/render/render_scene.h"
#include "renderer/scene/parser.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

// d(u, v) = a u + b v + c.
class RampTexture final : public Texture {
  public:
    RampTexture(float a, float b, float c) : a_(a), b_(b), c_(c) {}
    RGB Evaluate(const TextureEvalContext &ctx) const override { return RGB(a_ * ctx.uv.x + b_ * ctx.uv.y + c_); }
    std::string ToString() const override { return "ramp"; }

  private:
    float a_, b_, c_;
};

void ExpectParallel(const Vector3f &a, const Vector3f &b, float tol) {
    Vector3f na = Normalize(a), nb = Normalize(b);
    EXPECT_NEAR(na.x, nb.x, tol);
    EXPECT_NEAR(na.y, nb.y, tol);
    EXPECT_NEAR(na.z, nb.z, tol);
}

TEST(BumpMapping, LinearRampOnAPlaneTiltsTheNormalExactly) {
    // P(u, v) = (2u, 3v, 0), displaced by d = a u + b v: S_u = (2, 0, a), S_v = (0, 3, b),
    // n = S_u x S_v = (-3a, -2b, 6).
    const float a = 0.7f, b = -0.4f;
    MaterialEvalContext ctx{TextureEvalContext{Point3f(0.6f, 0.9f, 0), Point2f(0.3f, 0.3f)}, Vector3f(0, 0, 1),
                            Frame::FromNormalTangent(Vector3f(0, 0, 1), Vector3f(2, 0, 0)),
                            SurfaceDifferentials{Normal3f(0, 0, 1), Vector3f(2, 0, 0), Vector3f(0, 3, 0), {}, {}}};
    Frame f = BumpedFrame(RampTexture(a, b, 0.1f), ctx);
    ExpectParallel(f.z, Vector3f(-3 * a, -2 * b, 6), 1e-4f);
    EXPECT_NEAR(Dot(f.x, f.z), 0, 1e-6);
    // A geometric normal pointing down flips the result to its side.
    ctx.geometry.n = Normal3f(0, 0, -1);
    ctx.shading = Frame::FromNormalTangent(Vector3f(0, 0, -1), Vector3f(2, 0, 0));
    EXPECT_LT(BumpedFrame(RampTexture(a, b, 0.1f), ctx).z.z, 0);
}

// The unit sphere displaced by d = c v, v = 1 - theta / pi (bendrt's and pbrt-v4's sphere
// parameterisation), is the surface R(theta) = 1 + c (1 - theta / pi); its normal is
// e_r - R'(theta) / R e_theta with R' = -c / pi. The d dn/dv term is what makes R, not 1, appear.
TEST(BumpMapping, DisplacedSphereMatchesTheRadialSurfacesNormal) {
    auto desc = ParseSceneString("WorldBegin\nShape \"sphere\" \"float radius\" 1\n", "s.pbrt", ".");
    test::CaptureDiagnostics quiet;
    RenderScene scene(desc, RenderOptions{});
    const float c = 0.5f;
    for (Vector3f d : {Vector3f(0.3f, 0.5f, 0.8f), Vector3f(-0.7f, 0.2f, -0.3f), Vector3f(0.1f, -0.9f, 0.2f)}) {
        d = Normalize(d);
        auto si = scene.Intersect(Ray(Point3f(d * 3), -d));
        ASSERT_TRUE(si);
        MaterialEvalContext ctx = MaterialContextAt(*si, si->ns);
        Frame f = BumpedFrame(RampTexture(0, c, 0), ctx);
        float theta = SafeACos(si->p.z), phi = std::atan2(si->p.y, si->p.x);
        ASSERT_NEAR(si->uv.y, 1 - theta / Pi, 1e-4f);
        float R = 1 + c * (1 - theta / Pi), dR = -c / Pi;
        Vector3f er(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
        Vector3f et(std::cos(theta) * std::cos(phi), std::cos(theta) * std::sin(phi), -std::sin(theta));
        ExpectParallel(f.z, er - et * (dR / R), 2e-3f);
    }
}

TEST(BumpMapping, NormalMapTexelSetsTheTangentSpaceNormal) {
    MaterialEvalContext ctx{TextureEvalContext{Point3f(), Point2f(0.5f, 0.5f)}, Vector3f(0, 0, 1),
                            Frame::FromNormalTangent(Vector3f(0, 1, 0), Vector3f(1, 0, 0)),
                            SurfaceDifferentials{Normal3f(0, 1, 0), Vector3f(1, 0, 0), Vector3f(0, 0, -1), {}, {}}};
    // Tangent space (+x = dp/du, +z = the normal): tilted 30 degrees towards +x.
    const float s = std::sin(Radians(30)), k = std::cos(Radians(30));
    Frame f = NormalMappedFrame(RGB(0.5f + 0.5f * s, 0.5f, 0.5f + 0.5f * k), ctx);
    ExpectParallel(f.z, ctx.shading.FromLocal(Vector3f(s, 0, k)), 1e-5f);
    // "Flat" (0.5, 0.5, 1) leaves the frame's normal alone.
    ExpectParallel(NormalMappedFrame(RGB(0.5f, 0.5f, 1), ctx).z, Vector3f(0, 1, 0), 1e-6f);
}

const char kHead[] =
    "LookAt 0 0 5  0 0 0  0 1 0\nCamera \"orthographic\" \"float screenwindow\" [-1 1 -1 1]\n"
    "Sampler \"zsobol\" \"integer pixelsamples\" 16\nIntegrator \"path\" \"integer maxdepth\" 1\nPixelFilter \"box\"\n"
    "Film \"rgb\" \"integer xresolution\" 16 \"integer yresolution\" 16\nWorldBegin\n"
    "LightSource \"distant\" \"point3 from\" [0 0 5] \"point3 to\" [0 0 0] \"rgb L\" [1 1 1]\n";
const char kQuad[] =
    "Shape \"trianglemesh\" \"point3 P\" [-2 -2 0 2 -2 0 2 2 0 -2 2 0] \"point2 uv\" [0 0 1 0 1 1 0 1] "
    "\"integer indices\" [0 1 2 0 2 3]\n";

// A diffuse quad facing a distant light reads R/pi cos(tilt) when its normal map tilts the
// shading normal, and when a displacement ramp of slope a along u (4 units of x per unit of u)
// tilts it: n = (-4a, 0, 16), cos = 4 / sqrt(a^2 + 16). Both through the scene file.
TEST(BumpMapping, RenderedBrightnessFollowsTheShadingNormal) {
    const std::string dir = test::TempDir("bump");
    const int q = 200;  // an 8-bit texel: the tilt is what the file stores
    std::vector<float> px;
    for (int i = 0; i < 4; ++i) px.insert(px.end(), {q / 255.f, 128 / 255.f, 1.f});
    test::WriteImagePixels(dir + "/tilt.png", 2, 2, 3, px);
    const Vector3f n = Normalize(Vector3f(2 * q / 255.f - 1, 2 * 128 / 255.f - 1, 1));
    // A float ramp 0.8 u: bilinear lookups between texel centres are exactly linear.
    const int w = 64;
    const float a = 0.8f;
    std::vector<float> ramp;
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < w; ++x) ramp.push_back(a * (x + 0.5f) / w);
    test::WriteImagePixels(dir + "/ramp.exr", w, 4, 1, ramp);
    auto mean = [&](const std::string &material) {
        auto img = test::RenderSceneText(std::string(kHead) + material + kQuad, 2, 0, dir);
        return img.Mean(0, 0, img.width, img.height).g;
    };
    const std::string grey = "Material \"diffuse\" \"rgb reflectance\" [0.5 0.5 0.5]";
    const double flat = mean(grey + "\n");
    EXPECT_NEAR(flat, 0.5 / Pi, 1e-3);
    EXPECT_NEAR(mean(grey + " \"string normalmap\" \"tilt.png\"\n") / flat, n.z, 2e-3);
    const std::string rampTexture = "Texture \"ramp\" \"float\" \"imagemap\" \"string filename\" \"ramp.exr\"\n";
    EXPECT_NEAR(mean(rampTexture + grey + " \"texture displacement\" \"ramp\"\n") / flat, 4 / std::sqrt(a * a + 16), 2e-3);
    // A constant displacement moves the surface without tilting it.
    EXPECT_EQ(mean(grey + " \"float displacement\" 0.3\n"), flat);
    // The layered material takes the normal map too (darker where the normal turns away).
    const std::string coated = "Material \"coateddiffuse\" \"rgb reflectance\" [0.5 0.5 0.5]";
    EXPECT_LT(mean(coated + " \"string normalmap\" \"tilt.png\"\n") / mean(coated + "\n"), 0.99);
}

TEST(BumpMapping, NormalMapErrorsNameTheFile) {
    const std::string dir = test::TempDir("bump-errors");
    test::WriteImagePixels(dir + "/grey.png", 2, 2, 1, std::vector<float>(4, 0.5f));
    auto errors = [&](const std::string &material) {
        return test::ErrorsOf([&] {
            RenderScene s(ParseSceneString(std::string(kHead) + material + kQuad, "b.pbrt", dir), RenderOptions{});
        });
    };
    auto e = errors("Material \"diffuse\" \"string normalmap\" \"grey.png\"\n");
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0], "b.pbrt:9:20: \"grey.png\": a normal map needs three channels (RGB)");
    e = errors("Material \"diffuse\" \"string normalmap\" \"missing.png\"\n");
    ASSERT_EQ(e.size(), 1u);
    EXPECT_NE(e[0].find("missing.png"), std::string::npos) << e[0];
}

}  // namespace
}  // namespace bendrt
