// The spectral foundation against independent references: the CIE tables' published integrals
// and white points, the sRGB matrices of IEC 61966-2-1, round trips RGB -> spectrum -> RGB
// through the build-time fitted table (the fit's own definition of success), the visible
// wavelength density (a density: integral 1, inverse CDF consistent), Planck's locus.
#include <gtest/gtest.h>

#include <cmath>

#include "core/color_space.h"
#include "core/rng.h"
#include "core/spectra.h"
#include "materials/material_registry.h"
#include "renderer/scene/parser.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

RGB AlbedoUnderIlluminant(const RGBColorSpace &cs, const Spectrum &albedo) {
    // Reflected light of the space's illuminant (Y = 1), as RGB.
    double X = 0, Y = 0, Z = 0;
    for (int l = 360; l <= 830; ++l) {
        double e = albedo(float(l)) * cs.Illuminant(l);
        X += CieX(float(l)) * e;
        Y += CieY(float(l)) * e;
        Z += CieZ(float(l)) * e;
    }
    double n = CieYIntegral();
    return cs.ToRGB({X / n, Y / n, Z / n});
}

TEST(CieTables, IntegralsAndWhitePointAreTheCiesPublishedOnes) {
    // 106.856895 is the y-bar integral of CIE 015's 1 nm table (pbrt-v4's CIE_Y_integral).
    EXPECT_NEAR(CieYIntegral(), 106.856895, 0.02);
    PiecewiseLinearSpectrum flat(std::vector<float>{360, 1, 830, 1});
    auto e = SpectrumToXYZ(flat);  // the equal-energy white E: x = y = 1/3
    EXPECT_NEAR(e[0] / (e[0] + e[1] + e[2]), 1.0 / 3, 2e-4);
    EXPECT_NEAR(e[1] / (e[0] + e[1] + e[2]), 1.0 / 3, 2e-4);
    // D65 with the 2-degree observer: x = 0.31272, y = 0.32903 (CIE 015).
    double X = 0, Y = 0, Z = 0;
    for (int l = 360; l <= 830; ++l) {
        X += CieX(float(l)) * CieD65(float(l));
        Y += CieY(float(l)) * CieD65(float(l));
        Z += CieZ(float(l)) * CieD65(float(l));
    }
    EXPECT_NEAR(X / (X + Y + Z), 0.31272, 2e-4);
    EXPECT_NEAR(Y / (X + Y + Z), 0.32903, 2e-4);
}

TEST(ColorSpace, SrgbMatricesAreIec61966s) {
    const auto &m = RGBColorSpace::SRGB().XYZFromRGB();
    const double ref[9] = {0.4124, 0.3576, 0.1805, 0.2126, 0.7152, 0.0722, 0.0193, 0.1192, 0.9505};
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(m[size_t(i)], ref[i], 1.5e-3) << i;
    auto id = Multiply(m, RGBColorSpace::SRGB().RGBFromXYZ());
    for (int i = 0; i < 9; ++i) EXPECT_NEAR(id[size_t(i)], i % 4 == 0 ? 1 : 0, 1e-9);
}

TEST(RGBToSpectrum, TheTableRoundTripsReflectanceColours) {
    const auto &cs = RGBColorSpace::SRGB();
    RNG rng(5);
    double worst = 0, sum = 0;
    int n = 0;
    for (int k = 0; k < 2000; ++k) {
        RGB c(0.02f + 0.96f * rng.Uniform(), 0.02f + 0.96f * rng.Uniform(), 0.02f + 0.96f * rng.Uniform());
        RGBAlbedoSpectrum s(cs, c);
        for (int l = 360; l <= 830; l += 10) {
            ASSERT_GE(s(float(l)), 0.f);
            ASSERT_LE(s(float(l)), 1.f);
        }
        RGB back = AlbedoUnderIlluminant(cs, s);
        double err = std::max({std::abs(back.r - c.r), std::abs(back.g - c.g), std::abs(back.b - c.b)});
        worst = std::max(worst, err);
        sum += err;
        ++n;
    }
    EXPECT_LT(sum / n, 2e-3) << "mean error";
    EXPECT_LT(worst, 2e-2) << "worst error";
    // Greys are exact constants.
    RGBAlbedoSpectrum grey(cs, RGB(0.3f));
    for (int l = 360; l <= 830; l += 47) EXPECT_NEAR(grey(float(l)), 0.3f, 1e-6f);
}

TEST(RGBToSpectrum, AGaussNewtonFitReachesItsTarget) {
    // The fit itself (not the table): a fresh fit from zero for colours off the table's nodes.
    const auto &cs = RGBColorSpace::SRGB();
    for (RGB c : {RGB(0.8f, 0.3f, 0.1f), RGB(0.1f, 0.5f, 0.3f), RGB(0.2f, 0.25f, 0.7f)}) {
        std::array<double, 3> coeff{0, 0, 0};
        double residual = FitSigmoidPolynomial(cs.FitTarget(), {c.r, c.g, c.b}, &coeff);
        EXPECT_LT(residual, 1e-2);
        RGBSigmoidPolynomial p = ToNanometres(coeff);
        struct Poly : Spectrum {
            RGBSigmoidPolynomial p;
            float operator()(float l) const override { return p(l); }
            float MaxValue() const override { return p.MaxValue(); }
        } s;
        s.p = p;
        RGB back = AlbedoUnderIlluminant(cs, s);
        EXPECT_NEAR(back.r, c.r, 2e-3);
        EXPECT_NEAR(back.g, c.g, 2e-3);
        EXPECT_NEAR(back.b, c.b, 2e-3);
    }
}

TEST(RGBToSpectrum, IlluminantsAndUnboundedValuesKeepTheirRGB) {
    const auto &cs = RGBColorSpace::SRGB();
    for (RGB c : {RGB(1, 1, 1), RGB(5, 2, 1), RGB(0.2f, 0.4f, 3)}) {
        RGBIlluminantSpectrum e(cs, c);
        auto xyz = SpectrumToXYZ(e);
        RGB back = cs.ToRGB(xyz);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], c[i], 0.01f * c.MaxComponent()) << i;
        RGBUnboundedSpectrum u(cs, c);
        RGB backU = AlbedoUnderIlluminant(cs, u);
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(backU[i], c[i], 0.01f * c.MaxComponent()) << i;
    }
}

// A constant texture lifts its colour once (LiftedRGB); every kind, colour space and basis
// must give what the per-evaluation LiftRGB gives, greys, out-of-gamut and unbounded values too.
TEST(RGBToSpectrum, ALiftedColourIsLiftRGBOfIt) {
    RNG rng(7);
    std::vector<RGB> colours{RGB(0.f), RGB(0.5f), RGB(1.f), RGB(2000.f), RGB(0.4f, 0.2f, 0.2f), RGB(5, 2, 1),
                             RGB(-0.1f, 0.3f, 1.2f)};
    for (int i = 0; i < 20; ++i)
        colours.push_back(RGB(3 * rng.Uniform(), rng.Uniform(), rng.Uniform()));
    for (const RGBColorSpace *cs : RGBColorSpace::All())
        for (const RGB &c : colours) {
            const LiftedRGB lifted(c, *cs);
            for (SpectrumKind kind : {SpectrumKind::Albedo, SpectrumKind::Unbounded, SpectrumKind::Illuminant})
                for (const SampledWavelengths &lambda :
                     {SampledWavelengths::SampleVisibleHero(rng.Uniform()), SampledWavelengths::RGB()}) {
                    const SampledSpectrum want = LiftRGB(c, kind, lambda, *cs), got = lifted.Sample(kind, lambda);
                    for (int k = 0; k < kSpectrumSamples; ++k)
                        ASSERT_EQ(got[k], want[k]) << cs->Name() << " kind " << int(kind) << " sample " << k;
                }
        }
}

TEST(Blackbody, PeakIsOneAndColourIsOnPlancksLocus) {
    BlackbodySpectrum b(6500);
    float peak = 0;
    for (int l = 300; l <= 900; ++l) peak = std::max(peak, b(float(l)));
    EXPECT_NEAR(peak, 1.f, 1e-4f);
    auto xyz = SpectrumToXYZ(b);
    double s = xyz[0] + xyz[1] + xyz[2];
    // Planckian locus at 6500 K (Kim et al.'s cubic spline approximation: x 0.3135, y 0.3236).
    EXPECT_NEAR(xyz[0] / s, 0.3135, 1e-3);
    EXPECT_NEAR(xyz[1] / s, 0.3236, 1e-3);
    auto warm = SpectrumToXYZ(BlackbodySpectrum(2856));  // CIE illuminant A: x 0.44757, y 0.40745
    EXPECT_NEAR(warm[0] / (warm[0] + warm[1] + warm[2]), 0.44757, 1e-3);
    EXPECT_NEAR(warm[1] / (warm[0] + warm[1] + warm[2]), 0.40745, 1e-3);
}

TEST(SampledWavelengths, TheVisibleDensityIsADensityAndItsInverseCdf) {
    double integral = 0;
    for (double l = 360; l < 830; l += 0.01) integral += SampledWavelengths::VisiblePdf(float(l + 0.005)) * 0.01;
    EXPECT_NEAR(integral, 1.0, 2e-3);
    // The CDF at SampleVisible(u) is u.
    for (float u : {0.05f, 0.3f, 0.5f, 0.77f, 0.95f}) {
        float l = SampledWavelengths::SampleVisible(u);
        double cdf = 0;
        for (double x = 360; x < l; x += 0.01) cdf += SampledWavelengths::VisiblePdf(float(x + 0.005)) * 0.01;
        EXPECT_NEAR(cdf, u, 3e-3) << u;
    }
    // pbrt-v4's closed form in double precision, over the whole of [0, 1).
    for (int k = 0; k < 1000; ++k) {
        const double u = k / 1000.0;
        const double want = 538 - 138.888889 * std::atanh(0.85691062 - 1.82750197 * u);
        ASSERT_NEAR(SampledWavelengths::SampleVisible(float(u)), want, 2e-3) << u;
    }
    SampledWavelengths w = SampledWavelengths::SampleVisibleHero(0.1f);
    for (int i = 0; i < kSpectrumSamples; ++i) {
        EXPECT_GE(w[i], 360.f);
        EXPECT_LE(w[i], 830.f);
        EXPECT_NEAR(w.PDF()[i], SampledWavelengths::VisiblePdf(w[i]), 1e-7f);
    }
    w.TerminateSecondary();
    EXPECT_TRUE(w.SecondaryTerminated());
    EXPECT_EQ(w.PDF()[1], 0.f);
}

TEST(SampledWavelengths, MonteCarloXyzConvergesToTheProjection) {
    // The estimator the film uses: average of x-bar(l) s(l) / pdf(l) over the four wavelengths.
    BlackbodySpectrum s(3000);
    auto exact = SpectrumToXYZ(s);
    double sum[3] = {0, 0, 0};
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
        SampledWavelengths w = SampledWavelengths::SampleVisibleHero((k + 0.5f) / n);
        SampledSpectrum v = s.Sample(w) / w.PDF();
        for (int i = 0; i < kSpectrumSamples; ++i) {
            sum[0] += CieX(w[i]) * v[i] / kSpectrumSamples;
            sum[1] += CieY(w[i]) * v[i] / kSpectrumSamples;
            sum[2] += CieZ(w[i]) * v[i] / kSpectrumSamples;
        }
    }
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(sum[c] / n / CieYIntegral(), exact[size_t(c)], 2e-3 * exact[1]) << c;
}

}  // namespace
}  // namespace bendrt

namespace bendrt {
namespace {

// A white diffuse plane seen head-on, lit by a distant light of the given spectrum.
RGB LitPlane(const std::string &light) {
    test::CaptureDiagnostics quiet;
    auto img = test::RenderSceneText("LookAt 0 0 5 0 0 0 0 1 0\nCamera \"orthographic\"\nSampler \"halton\" "
                                     "\"integer pixelsamples\" 64\nFilm \"rgb\" \"integer xresolution\" 16 "
                                     "\"integer yresolution\" 16\nWorldBegin\nLightSource \"distant\" \"point3 from\" "
                                     "[0 0 1] \"point3 to\" [0 0 0] " + light +
                                     "\nMaterial \"diffuse\" \"rgb reflectance\" [1 1 1]\n"
                                     "Shape \"trianglemesh\" \"integer indices\" [0 1 2 0 2 3] \"point3 P\" "
                                     "[-9 -9 0 9 -9 0 9 9 0 -9 9 0]\n");
    return img.Mean(0, 0, 16, 16);
}

TEST(SpectralRender, RgbWhiteIsNeutralAndABlackbodyIsWarmAtLuminanceOne) {
    // pbrt-v4: "rgb L" [1 1 1] is the colour space's illuminant (D65): neutral in sRGB; a white
    // Lambertian plane under a unit distant light reads 1 / pi.
    RGB white = LitPlane("\"rgb L\" [1 1 1]");
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(white[c], InvPi, 0.01f * InvPi) << c;
    // A 3000 K blackbody is normalised to luminance 1 and keeps its colour (no white division):
    // its sRGB is that of Planck's spectrum, red over blue by ~2.6 (CIE 1931, D65 white).
    RGB warm = LitPlane("\"blackbody L\" [3000]");
    EXPECT_NEAR(warm.Luminance(), InvPi, 0.01f * InvPi);
    auto xyz = SpectrumToXYZ(BlackbodySpectrum(3000));
    RGB expected = RGBColorSpace::SRGB().ToRGB(xyz) * float(InvPi / xyz[1]);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(warm[c], expected[c], 0.015f * expected.MaxComponent()) << c;
    EXPECT_GT(warm.r, 2 * warm.b);
}

TEST(SpectralRender, AGlassWithSpectralEtaDispersesOnTheHeroWavelength) {
    NamedTextures textures;
    std::string dir = ".";
    ParameterDictionary params = ParseParameterList("\"spectrum eta\" \"glass-BK7\"", "m");
    auto glass = CreateMaterial("dielectric", MaterialCreateContext{params, FileLoc{}, textures, dir});
    ScratchBuffer scratch;
    MaterialEvalContext ctx{TextureEvalContext{}, Vector3f(0, 0, 1), Frame()};
    ctx.lambda = SampledWavelengths::SampleVisibleHero(0.3f);
    const float hero = ctx.lambda[0];
    const BxDF *bxdf = glass->GetBxDF(ctx, scratch);
    ASSERT_TRUE(bxdf);
    EXPECT_TRUE(ctx.lambda.SecondaryTerminated());
    EXPECT_EQ(ctx.lambda[0], hero);
    // The refracted direction follows BK7's index at the hero wavelength (Snell at 30 degrees).
    Vector3f wo(0.5f, 0, std::sqrt(0.75f));
    auto s = bxdf->Sample_f(wo, 0.99f, {0.5f, 0.5f});  // uc near 1: the transmitted lobe
    ASSERT_TRUE(s && s->transmission);
    float n = (*NamedSpectrum("glass-BK7"))(hero);
    EXPECT_NEAR(std::sqrt(s->wi.x * s->wi.x + s->wi.y * s->wi.y), 0.5f / n, 1e-5f);
    // A constant eta does not disperse; the RGB basis never does.
    ParameterDictionary constant = ParseParameterList("\"float eta\" 1.5", "m");
    auto plain = CreateMaterial("dielectric", MaterialCreateContext{constant, FileLoc{}, textures, dir});
    MaterialEvalContext ctx2{TextureEvalContext{}, Vector3f(0, 0, 1), Frame()};
    ctx2.lambda = SampledWavelengths::SampleVisibleHero(0.3f);
    plain->GetBxDF(ctx2, scratch);
    EXPECT_FALSE(ctx2.lambda.SecondaryTerminated());
    // The coats disperse the same way: coateddiffuse's eta, coatedconductor's interface.eta.
    for (const auto &[type, param] : {std::pair<std::string, std::string>{"coateddiffuse", "eta"},
                                      std::pair<std::string, std::string>{"coatedconductor", "interface.eta"}}) {
        ParameterDictionary p = ParseParameterList("\"spectrum " + param + "\" \"glass-BK7\"", "m");
        auto coat = CreateMaterial(type, MaterialCreateContext{p, FileLoc{}, textures, dir});
        MaterialEvalContext c{TextureEvalContext{}, Vector3f(0, 0, 1), Frame()};
        c.lambda = SampledWavelengths::SampleVisibleHero(0.3f);
        ASSERT_TRUE(coat->GetBxDF(c, scratch)) << type;
        EXPECT_TRUE(c.lambda.SecondaryTerminated()) << type;
        ParameterDictionary q = ParseParameterList("\"float " + param + "\" 1.5", "m");
        auto still = CreateMaterial(type, MaterialCreateContext{q, FileLoc{}, textures, dir});
        MaterialEvalContext c2{TextureEvalContext{}, Vector3f(0, 0, 1), Frame()};
        c2.lambda = SampledWavelengths::SampleVisibleHero(0.3f);
        still->GetBxDF(c2, scratch);
        EXPECT_FALSE(c2.lambda.SecondaryTerminated()) << type;
    }
}

TEST(NamedSpectra, MetalsReproducePbrtsRgbOfGold) {
    // The RGB projection bendrt used before spectra (metal-Au-eta at 650/550/450 nm) against the
    // tabulated spectrum at those wavelengths.
    auto eta = NamedSpectrum("metal-Au-eta"), k = NamedSpectrum("metal-Au-k");
    ASSERT_TRUE(eta && k);
    EXPECT_NEAR((*eta)(650), 0.166f, 0.01f);
    EXPECT_NEAR((*k)(650), 3.15f, 0.05f);
    EXPECT_NEAR((*eta)(450), 1.50f, 0.02f);
    EXPECT_EQ(NamedSpectrum("metal-CuZn-eta"), nullptr);  // no data: its RGB is lifted
}

}  // namespace
}  // namespace bendrt
