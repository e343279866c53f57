// pbrt-v4's named colour spaces against their published definitions: the RGB-to-XYZ matrices of
// ITU-R BT.2020, SMPTE ST 2065-1 (ACES AP0) and Display P3 (DCI-P3 primaries, D65), their
// whites, and each space's build-time table judged by what it is for (a colour of the space,
// lifted to a spectrum and seen under the space's illuminant, comes back as itself). Then the
// scene: ColorSpace scopes like pbrt-v4's graphics state, RGB values are read in it, the film
// writes in the space in effect at its directive, and the EXR says which.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/cie_data.h"
#include "core/color_space.h"
#include "core/image_file.h"
#include "core/rng.h"
#include "core/spectra.h"
#include "renderer/scene/parser.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

std::array<double, 2> WhiteXy(const RGBColorSpace &cs) {
    const auto w = cs.ToXYZ(RGB(1.f));
    return {w[0] / (w[0] + w[1] + w[2]), w[1] / (w[0] + w[1] + w[2])};
}

// XYZ from RGB, row-major, as the standards publish them (4 significant digits or more).
struct Published {
    const char *name;
    double xyzFromRGB[9];
    double whiteX, whiteY;
};
const Published kPublished[] = {
    // ITU-R BT.2020 (its Y row is the standard's luma weights 0.2627, 0.6780, 0.0593).
    {"rec2020", {0.6370, 0.1446, 0.1689, 0.2627, 0.6780, 0.0593, 0.0000, 0.0281, 1.0610}, 0.3127, 0.3290},
    // SMPTE ST 2065-1: ACES2065-1, white (0.32168, 0.33767).
    {"aces2065-1", {0.9525524, 0.0, 0.0000937, 0.3439664, 0.7281661, -0.0721325, 0.0, 0.0, 1.0088252}, 0.32168, 0.33767},
    // Display P3: DCI-P3's primaries with the D65 white (pbrt-v4's "dci-p3").
    {"dci-p3", {0.4866, 0.2657, 0.1982, 0.2290, 0.6917, 0.0793, 0.0000, 0.0451, 1.0439}, 0.3127, 0.3290},
};

TEST(ColorSpace, NamedSpacesHaveThePublishedMatricesAndWhites) {
    ASSERT_EQ(RGBColorSpace::All().size(), 4u);
    EXPECT_EQ(RGBColorSpace::Named("srgb"), &RGBColorSpace::SRGB());
    EXPECT_EQ(RGBColorSpace::Named("adobe-rgb"), nullptr);
    for (const Published &p : kPublished) {
        SCOPED_TRACE(p.name);
        const RGBColorSpace *cs = RGBColorSpace::Named(p.name);
        ASSERT_NE(cs, nullptr);
        // The white comes from integrating the illuminant spectrum, so it differs from the
        // standard's rounded chromaticity in the fourth decimal at most.
        const auto w = WhiteXy(*cs);
        EXPECT_NEAR(w[0], p.whiteX, 2e-4);
        EXPECT_NEAR(w[1], p.whiteY, 2e-4);
        for (int i = 0; i < 9; ++i) EXPECT_NEAR(cs->XYZFromRGB()[size_t(i)], p.xyzFromRGB[i], 2e-3) << i;
        // Chromaticities name the space back, and only it.
        EXPECT_EQ(RGBColorSpace::WithChromaticities(cs->Chromaticities()), cs);
    }
    auto c = RGBColorSpace::SRGB().Chromaticities();
    c[0] += 0.01f;
    EXPECT_EQ(RGBColorSpace::WithChromaticities(c), nullptr);
}

TEST(ColorSpace, ConvertKeepsXyzAndIsTheIdentityWithinASpace) {
    const RGBColorSpace &srgb = RGBColorSpace::SRGB(), &rec = *RGBColorSpace::Named("rec2020");
    const RGB c(0.2f, 0.5f, 0.8f);
    EXPECT_EQ(srgb.Convert(c, srgb).r, c.r);
    const RGB inRec = srgb.Convert(c, rec);
    const auto a = srgb.ToXYZ(c), b = rec.ToXYZ(inRec);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[size_t(i)], b[size_t(i)], 1e-5);
    // sRGB's primaries lie inside Rec.2020's: a saturated sRGB red is less saturated there.
    const RGB red = srgb.Convert(RGB(1, 0, 0), rec);
    EXPECT_GT(red.g, 0.01f);
    EXPECT_LT(red.r, 1.f);
}

// A reflectance under the space's own illuminant (Y = 1), as that space's RGB.
RGB SeenUnderOwnIlluminant(const RGBColorSpace &cs, const Spectrum &s) {
    std::array<double, 3> xyz{0, 0, 0};
    for (int l = 360; l <= 830; ++l) {
        const double e = s(float(l)) * cs.Illuminant(l);
        xyz[0] += CieX(float(l)) * e;
        xyz[1] += CieY(float(l)) * e;
        xyz[2] += CieZ(float(l)) * e;
    }
    for (double &v : xyz) v /= CieYIntegral();
    return cs.ToRGB(xyz);
}

TEST(ColorSpace, EachSpacesTableRoundTripsItsReflectances) {
    // Real surface colours: random sRGB albedos expressed in each space (AP0's corners are
    // imaginary colours no reflectance has). The space's own table must reproduce them.
    for (const RGBColorSpace *cs : RGBColorSpace::All()) {
        SCOPED_TRACE(cs->Name());
        RNG rng(11);
        double sum = 0, worst = 0;
        const int n = 800;
        for (int k = 0; k < n; ++k) {
            const RGB s(0.05f + 0.9f * rng.Uniform(), 0.05f + 0.9f * rng.Uniform(), 0.05f + 0.9f * rng.Uniform());
            const RGB c = RGBColorSpace::SRGB().Convert(s, *cs);
            if (std::min({c.r, c.g, c.b}) < 0 || c.MaxComponent() > 1) continue;
            const RGBAlbedoSpectrum albedo(*cs, c);
            const RGB back = SeenUnderOwnIlluminant(*cs, albedo);
            const double err = std::max({std::abs(back.r - c.r), std::abs(back.g - c.g), std::abs(back.b - c.b)});
            sum += err;
            worst = std::max(worst, err);
        }
        EXPECT_LT(sum / n, 2e-3);
        EXPECT_LT(worst, 2e-2);
        // Its white illuminant is its illuminant: rgb (1, 1, 1) has the space's white.
        const RGBIlluminantSpectrum white(*cs, RGB(1.f));
        const auto xyz = SpectrumToXYZ(white);
        const auto w = WhiteXy(*cs);
        EXPECT_NEAR(xyz[0] / (xyz[0] + xyz[1] + xyz[2]), w[0], 1e-3);
        EXPECT_NEAR(xyz[1] / (xyz[0] + xyz[1] + xyz[2]), w[1], 1e-3);
        EXPECT_NEAR(xyz[1], 1.0, 1e-2);
    }
    // Another space's table is another table: the sRGB table misreads a Rec.2020 colour.
    const RGBColorSpace &rec = *RGBColorSpace::Named("rec2020");
    const RGB c(0.7f, 0.2f, 0.1f);
    const RGB wrong = SeenUnderOwnIlluminant(rec, RGBAlbedoSpectrum(RGBColorSpace::SRGB(), c));
    EXPECT_GT(std::abs(wrong.r - c.r) + std::abs(wrong.g - c.g), 0.05);
}

// A white-lit plane of one reflectance, seen head-on, under the given head (ColorSpace, Film).
std::string PlaneScene(const std::string &head, const std::string &world) {
    return "LookAt 0 0 5 0 0 0 0 1 0\nCamera \"orthographic\"\nSampler \"halton\" \"integer pixelsamples\" 64\n" +
           head + "Film \"rgb\" \"integer xresolution\" 8 \"integer yresolution\" 8\nWorldBegin\n" + world +
           "Shape \"trianglemesh\" \"integer indices\" [0 1 2 0 2 3] \"point3 P\" [-9 -9 0 9 -9 0 9 9 0 -9 9 0]\n";
}

TEST(ColorSpace, SceneRgbValuesAreReadInTheColorSpaceInEffect) {
    test::CaptureDiagnostics quiet;
    const RGBColorSpace &srgb = RGBColorSpace::SRGB(), &rec = *RGBColorSpace::Named("rec2020");
    const RGB albedo(0.6f, 0.3f, 0.2f);
    const RGB inRec = srgb.Convert(albedo, rec);
    const std::string light = "LightSource \"distant\" \"point3 from\" [0 0 1] \"point3 to\" [0 0 0] \"rgb L\" [1 1 1]\n";
    auto material = [](const RGB &c) {
        return "Material \"diffuse\" \"rgb reflectance\" [" + std::to_string(c.r) + " " + std::to_string(c.g) + " " +
               std::to_string(c.b) + "]\n";
    };
    // The same colour, once as sRGB and once as its Rec.2020 coordinates under ColorSpace: the
    // same image (both lights are the D65 white of their spaces).
    const RGB a = test::RenderSceneText(PlaneScene("", light + material(albedo))).Mean(0, 0, 8, 8);
    const RGB b = test::RenderSceneText(PlaneScene("", "ColorSpace \"rec2020\"\n" + light + material(inRec))).Mean(0, 0, 8, 8);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(b[i], a[i], 0.01f * a.MaxComponent() + 2e-3f) << i;
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], albedo[i] * InvPi, 0.02f * albedo[i] * InvPi + 2e-3f) << i;
    // The Rec.2020 coordinates read as sRGB are another, more saturated colour.
    const RGB c = test::RenderSceneText(PlaneScene("", light + material(inRec))).Mean(0, 0, 8, 8);
    EXPECT_GT(std::abs(c.r - a.r) + std::abs(c.g - a.g), 0.02f);
    // In the RGB basis too, where the lift is a matrix.
    const RGB d = test::RenderSceneText(PlaneScene("", "ColorSpace \"rec2020\"\n" + light + material(inRec)), 2, 0,
                                        ".", true)
                      .Mean(0, 0, 8, 8);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(d[i], albedo[i] * InvPi, 1e-3f) << i;
    // AttributeEnd restores the colour space: the same text inside a block is read as sRGB
    // after it.
    const RGB e = test::RenderSceneText(PlaneScene("", "AttributeBegin\nColorSpace \"rec2020\"\nAttributeEnd\n" + light +
                                                           material(albedo)))
                      .Mean(0, 0, 8, 8);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(e[i], a[i], 0.01f * a.MaxComponent() + 2e-3f) << i;
}

TEST(ColorSpace, TheFilmWritesInItsColorSpaceAndSaysSoInTheExr) {
    test::CaptureDiagnostics quiet;
    const RGBColorSpace &srgb = RGBColorSpace::SRGB(), &aces = *RGBColorSpace::Named("aces2065-1");
    const std::string world = "LightSource \"distant\" \"point3 from\" [0 0 1] \"point3 to\" [0 0 0] \"rgb L\" [1 1 1]\n"
                              "Material \"diffuse\" \"rgb reflectance\" [0.6 0.3 0.2]\n";
    // The film follows the ColorSpace before it; the sRGB scene values stay sRGB after a
    // ColorSpace "srgb" in the world.
    const std::string dir = test::TempDir("colorspace_film");
    test::WriteFile(dir + "/aces.pbrt", PlaneScene("ColorSpace \"aces2065-1\"\n", "ColorSpace \"srgb\"\n" + world));
    test::WriteFile(dir + "/srgb.pbrt", PlaneScene("", world));
    for (const char *name : {"aces", "srgb"}) {
        const auto r = test::RunBendrt("render " + dir + "/" + name + ".pbrt --quiet -o " + dir + "/" + name + ".exr");
        ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    const ImageFile a = ReadImageFile(dir + "/aces.exr"), s = ReadImageFile(dir + "/srgb.exr");
    ASSERT_TRUE(a.chromaticities && s.chromaticities);
    EXPECT_EQ(RGBColorSpace::WithChromaticities(*a.chromaticities), &aces);
    EXPECT_EQ(RGBColorSpace::WithChromaticities(*s.chromaticities), &srgb);
    // The cie1931 sensor without white balance: the same XYZ, in AP0 coordinates.
    const RGB ps(s.At(4, 4, 0), s.At(4, 4, 1), s.At(4, 4, 2)), pa(a.At(4, 4, 0), a.At(4, 4, 1), a.At(4, 4, 2));
    const RGB expected = srgb.Convert(ps, aces);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(pa[i], expected[i], 0.02f * expected.MaxComponent()) << i;
    EXPECT_GT(std::abs(pa.r - ps.r), 0.01f);
}

TEST(ColorSpace, AnUnknownNameIsAnErrorAtItsLineListingTheKnownOnes) {
    const std::string dir = test::TempDir("colorspace_error");
    test::WriteFile(dir + "/s.pbrt", "Film \"rgb\"\nColorSpace \"adobe-rgb\"\nWorldBegin\n");
    const auto r = test::RunBendrt("render " + dir + "/s.pbrt --quiet -o " + dir + "/o.exr");
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("s.pbrt:2"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("\"adobe-rgb\": unknown colour space"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("\"aces2065-1\""), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/o.exr"));
}

}  // namespace
}  // namespace bendrt
