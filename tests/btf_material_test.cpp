// The btf texture and material in scenes, and edits of BTF eigen-textures (scene Edit and
// `bendrt btf edit`): a band removed from the Y eigen-textures removes it from every decoded
// texture, exactly, because decompression is linear.
#include <gtest/gtest.h>

#include <filesystem>

#include "editops/appearance_bending.h"
#include "materials/btf/dome1_sampling.h"
#include "materials/btf/dfmf_btf.h"
#include "renderer/edits/edit_registry.h"
#include "renderer/scene/parser.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

// Colour model 11, rank 2 in Y: a constant component plus a 4-texel stripe (0.25 cycles/texel).
BtfFile StripedBtf() {
    BtfFile b;
    b.views = b.lights = Dome1Directions();
    b.width = b.height = 16;
    b.colorModel = 11;
    b.meta.ppmm = 10;
    const uint32_t rows = 151 * 151, cols = 256;
    for (int c = 0; c < 3; ++c) {
        BtfFactors f;
        f.scalarSize = 2;
        f.k = c == 0 ? 2 : 1;
        f.rows = rows;
        f.cols = cols;
        f.S.assign(f.k, 1.f);
        for (uint32_t r = 0; r < rows; ++r) {
            f.U.push_back(c == 0 ? -1.f : 0.02f);
            if (c == 0) f.U.push_back(0.5f);
        }
        for (uint32_t t = 0; t < cols; ++t) {
            f.SxV.push_back(1.f);
            if (c == 0) f.SxV.push_back(HalfToFloat(FloatToHalf(float(std::cos(2 * M_PI * (t % 16) / 4.0)))));
        }
        b.channels.push_back(f);
    }
    return b;
}

std::shared_ptr<const DfmfBtf> Edit(const DfmfBtf &btf, const ParameterDictionary &params) {
    return std::dynamic_pointer_cast<const DfmfBtf>(EditMaterialData(btf, "bend", params, FileLoc{}, {}).data);
}

float StripeContrast(const DfmfBtf &btf) {
    float lo = 1e9f, hi = -1e9f;
    for (int x = 0; x < 16; ++x) {
        float v = btf.Sample(10, 20, x, 3).g;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    return hi - lo;
}

TEST(BtfEdit, BandRemovedFromTheYEigenTexturesIsGoneFromEveryTexture) {
    DfmfBtf btf(StripedBtf());
    ASSERT_GT(StripeContrast(btf), 0.05f);
    std::vector<ParsedParameter> pp(3);
    pp[0].type = "float"; pp[0].name = "cycles_per_texel"; pp[0].numbers = {0.2, 0.3};
    pp[1].type = "float"; pp[1].name = "gain"; pp[1].numbers = {0};
    pp[2].type = "string"; pp[2].name = "group"; pp[2].strings = {"Y"};
    ParameterDictionary params(pp);
    auto edited = Edit(btf, params);
    EXPECT_LT(StripeContrast(*edited), 1e-3f);
    // The constant component is untouched: the mean level stays.
    EXPECT_NEAR(edited->Sample(10, 20, 0, 0).g, std::exp(-1.f) * 1.f, 0.05f);
}

TEST(BtfEdit, SceneAndCliEditTheSameWay) {
    std::string dir = test::TempDir("btf-edit");
    WriteDfmfFile(dir + "/s.btf", StripedBtf());
    auto desc = ParseSceneString(R"(WorldBegin
Texture "b" "spectrum" "btf" "string filename" "s.btf"
Edit "b" "bend" "float cycles_per_texel" [0.2 0.3] "float gain" 0
MakeNamedMaterial "m" "string type" "btf" "texture btf" "b"
Shape "sphere"
)", "b.pbrt", dir);
    RenderScene scene(desc, RenderOptions{});
    EXPECT_NE(scene.FindNamedMaterial("m")->ToString().find("(edited)"), std::string::npos);
    auto r = test::RunBendrt("btf edit '" + dir + "/s.btf' '" + dir + "/e.btf' bend '\"float cycles_per_texel\" [0.2 0.3] "
                             "\"float gain\" 0'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    DfmfBtf edited(ReadBtfFile(dir + "/e.btf"));
    EXPECT_LT(StripeContrast(edited), 2e-3f);  // half-precision storage of the edited factors
    auto bad = test::RunBendrt("btf edit '" + dir + "/s.btf' '" + dir + "/x.btf' bend '\"float gain\" 2 "
                               "\"string group\" \"W\"'");
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_NE(bad.err.find("\"group\": \"W\" is not a group of this BTF (Y, U, V)"), std::string::npos) << bad.err;
}

// Between the lowest measured ring and the horizon the BTF fades to zero in linear RGB: a
// constant log-encoded BTF never gets brighter towards grazing light (it did when the fade
// acted on the stored ln(Y + eps), which decodes towards Y = 1).
TEST(BtfMaterial, GrazingFadeDarkensTheDecodedValue) {
    BtfFile file = StripedBtf();
    for (uint32_t t = 0; t < 256; ++t) file.channels[0].SxV[t * 2 + 1] = 0;
    DfmfBtf btf(file);
    const Vector3f up(0, 0, 1);
    const float at75 = btf.Eval(Point2f(0.3f, 0.3f), Vector3f(std::sin(1.30f), 0, std::cos(1.30f)), up).g;
    EXPECT_NEAR(at75, btf.Eval(Point2f(0.3f, 0.3f), up, up).g, 1e-5f);
    float previous = at75;
    for (float deg = 76; deg < 90; deg += 0.5f) {
        const float th = deg * float(M_PI) / 180;
        for (float phi : {0.f, 1.f, 2.5f}) {
            Vector3f w(std::sin(th) * std::cos(phi), std::sin(th) * std::sin(phi), std::cos(th));
            EXPECT_LE(btf.Eval(Point2f(0.3f, 0.3f), w, up).g, at75 * (1 + 1e-5f)) << deg << " deg";
        }
        float v = btf.Eval(Point2f(0.3f, 0.3f), Vector3f(std::sin(th), 0, std::cos(th)), up).g;
        EXPECT_LE(v, previous * (1 + 1e-5f)) << deg << " deg";
        previous = v;
    }
    EXPECT_LT(previous, 0.1f * at75);  // nearly gone at 89.5 degrees
}

// A direction-independent BTF (no cosine in the data) is a Lambertian-like f = V down to the
// lowest measured ring (75 degrees), fading to 0 at the horizon: under a uniform white
// environment (L = 1) a convex sphere reflects, in every pixel, between pi V sin^2(75 deg) (no
// light from below 75 degrees) and pi V (no fade). A fade applied to the stored ln Y instead
// of the decoded value brightens grazing light and ends above pi V.
TEST(BtfMaterial, RendersTheAnalyticRadianceUnderAUniformSky) {
    std::string dir = test::TempDir("btf-render");
    BtfFile file = StripedBtf();
    for (uint32_t t = 0; t < 256; ++t) file.channels[0].SxV[t * 2 + 1] = 0;  // no stripe: constant texture
    WriteDfmfFile(dir + "/s.btf", file);
    auto img = test::RenderSceneText(R"(Film "rgb" "integer xresolution" 16 "integer yresolution" 16
Sampler "independent" "integer pixelsamples" 256
WorldBegin
LightSource "infinite" "rgb L" [1 1 1]
Texture "b" "spectrum" "btf" "string filename" "s.btf"
Material "btf" "texture btf" "b"
Translate 0 0 1.5
Shape "sphere"
)", 2, 0, dir);
    // The sphere covers the image's centre (angular radius 41.8 degrees, fov 90). Colour model 11 decoded by hand (BT.601): Y = e^-1 - eps, U = V = 0.02 (Y + eps).
    const double Y = std::exp(-1.0) - 1e-5, U = 0.02 * std::exp(-1.0), V = U;
    const double expect[3] = {M_PI * (Y + 1.13983 * V), M_PI * (Y - 0.39465 * U - 0.58060 * V), M_PI * (Y + 2.03211 * U)};
    RGB centre = img.Mean(6, 6, 10, 10);
    const double lower = std::pow(std::sin(75 * M_PI / 180), 2);
    for (int c = 0; c < 3; ++c) {
        EXPECT_GT(centre[c], 0.99 * lower * expect[c]) << "channel " << c;
        EXPECT_LT(centre[c], 1.01 * expect[c]) << "channel " << c;
    }
    // Colour: the channel ratios are V's (the fade is achromatic).
    EXPECT_NEAR(centre[0] / centre[1], expect[0] / expect[1], 0.01);
    EXPECT_NEAR(centre[2] / centre[1], expect[2] / expect[1], 0.01);
    EXPECT_EQ(img.stats.nonFiniteSamples, 0u);
}

}  // namespace
}  // namespace bendrt

namespace bendrt {
namespace {

// Linearity: bending the Y eigen-textures and decoding a slice equals decoding the slice and
// bending its ln(Y + eps) plane, for both bases (to float precision: the factors stay float).
TEST(BtfEdit, BendingEigenTexturesEqualsBendingTheDecodedLogPlane) {
    BtfFile file = StripedBtf();
    // Add texture detail at several frequencies to the second Y component.
    for (uint32_t t = 0; t < 256; ++t)
        file.channels[0].SxV[t * 2 + 1] = float(std::cos(2 * M_PI * (t % 16) / 4.0) + 0.5 * std::sin(2 * M_PI * (t / 16) / 8.0) +
                                                 0.25 * std::cos(2 * M_PI * (t % 16 + t / 16) / 16.0));
    DfmfBtf btf(file);
    for (const char *basis : {"fourier", "wavelet"}) {
        std::vector<ParsedParameter> pp(3);
        pp[0].type = "string"; pp[0].name = "basis"; pp[0].strings = {basis};
        pp[1].type = "float"; pp[1].name = "cycles_per_texel"; pp[1].numbers = {0.1, 0.3};
        pp[2].type = "float"; pp[2].name = "gain"; pp[2].numbers = {1.8};
        ParameterDictionary params(pp);
        auto edited = Edit(btf, params);
        for (auto [l, v] : {std::pair{0, 0}, {17, 40}, {120, 3}}) {
            TextureStack plane(16, 16, btf.MmPerTexel());
            std::vector<float> d0(256);
            for (int t = 0; t < 256; ++t) {
                float d[3];
                btf.Stored(l, v, t % 16, t / 16, d);
                d0[t] = d[0];
            }
            plane.AddPlane("Y", d0, PlaneEncoding::Log);  // ln(Y + eps): no further range transform
            BendSettings s;
            s.basis = std::string(basis) == "wavelet" ? BendBasis::Wavelet : BendBasis::Fourier;
            s.cyclesPerTexel = std::make_pair(0.1, 0.3);
            s.gain = 1.8;
            ApplyBend(plane, {0}, s);
            for (int t = 0; t < 256; ++t) {
                float d[3];
                edited->Stored(l, v, t % 16, t / 16, d);
                ASSERT_NEAR(d[0], plane.Plane(0)[t], 1e-4f) << basis << " l " << l << " v " << v << " texel " << t;
            }
        }
    }
}

TEST(BtfEdit, SceneEditErrorsThroughTheCli) {
    std::string dir = test::TempDir("btf-edit-cli");
    WriteDfmfFile(dir + "/s.btf", StripedBtf());
    test::WriteFile(dir + "/s.pbrt", "Film \"rgb\" \"integer xresolution\" 4 \"integer yresolution\" 4\nWorldBegin\n"
                                     "Texture \"b\" \"spectrum\" \"btf\" \"string filename\" \"s.btf\"\n"
                                     "Edit \"b\" \"bend\" \"string band\" \"roughen\" \"float gain\" 2\n"
                                     "Edit \"b\" \"bend\" \"string basis\" \"wavelet\" \"integer octaves\" [7]\n"
                                     "Edit \"nothere\" \"bend\" \"float gain\" 2\n");
    auto r = test::RunBendrt("render --quiet '" + dir + "/s.pbrt' -o '" + dir + "/o.exr'");
    EXPECT_EQ(r.exitCode, 1);
    // roughen at 0.1 mm/texel is inside (0, 0.5]; octave 7 is too deep for 16 texels; the
    // third edit names a missing texture: all reported, each with its location.
    EXPECT_NE(r.err.find(dir + "/s.pbrt:5:42: \"octaves\": octave 7 outside 1..4 for a 16x16 plane"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(dir + "/s.pbrt:6:1: \"nothere\": no spectrum texture of that name to edit"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/o.exr"));
}

}  // namespace
}  // namespace bendrt
