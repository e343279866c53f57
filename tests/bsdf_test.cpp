// Every BSDF: chi-square test of its sampling against its pdf, sample/pdf/f consistency,
// energy (albedo <= 1.01), reciprocity where it holds; delta lobes against Fresnel.
#include <gtest/gtest.h>

#include "materials/btf/dome1_sampling.h"
#include "materials/bxdfs/ashikhmin_shirley_bxdf.h"
#include "materials/bxdfs/btf_bxdf.h"
#include "materials/bxdfs/conductor_bxdf.h"
#include "materials/bxdfs/dielectric_bxdf.h"
#include "materials/bxdfs/hair_bxdf.h"
#include "materials/bxdfs/measured_bxdf.h"
#include "materials/bxdfs/diffuse_bxdf.h"
#include "materials/bxdfs/diffuse_transmission_bxdf.h"
#include "materials/fresnel.h"
#include "core/rng.h"
#include "tests/chi2.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

struct BxdfCase {
    std::string name;
    std::function<std::unique_ptr<BxDF>()> make;
    std::vector<Vector3f> wos;
    const char *whyNotReciprocal = nullptr;  // e.g. measured, interpolated data
};

Vector3f Dir(float thetaDeg, float phiDeg) {
    return SphericalDirection(std::sin(Radians(thetaDeg)), std::cos(Radians(thetaDeg)), Radians(phiDeg));
}

void PrintTo(const BxdfCase &c, std::ostream *os) { *os << c.name; }

// A measured-looking Lambertian BTF over the Dome 1 sampling: value = (rho/pi) cos(theta_l) with
// cosine_flag set, so the BSDF is rho/pi up to the angular interpolation.
const DfmfBtf &LambertianBtf() {
    static const DfmfBtf btf = [] {
        BtfFile b;
        b.views = b.lights = Dome1Directions();
        b.width = b.height = 2;
        b.colorModel = 0;
        b.meta.cosineFlag = 1;
        const float rho[3] = {0.8f, 0.5f, 0.3f};
        for (int c = 0; c < 3; ++c) {
            BtfFactors f;
            f.scalarSize = 4;
            f.k = 1;
            f.rows = 151 * 151;
            f.cols = 4;
            f.S = {1};
            f.SxV.assign(4, 1.f);
            for (uint32_t r = 0; r < f.rows; ++r) f.U.push_back(rho[c] * InvPi * std::cos(b.lights[r % 151].theta));
            b.channels.push_back(f);
        }
        return DfmfBtf(b);
    }();
    return btf;
}

// The RGL-format file tabulated from an analytic GGX conductor (tests/golden/make_measured_bsdf.py).
const MeasuredBrdf *GoldenMeasuredBrdf() {
    static const auto brdf = ReadMeasuredBrdf(test::SourceDir() + "/tests/golden/measured_ggx.bsdf");
    return brdf.get();
}

std::vector<BxdfCase> Cases() {
    using TR = TrowbridgeReitzDistribution;
    RGB gold_eta(0.143119f, 0.374957f, 1.44248f), gold_k(3.98316f, 2.38572f, 1.60322f);
    std::vector<Vector3f> up = {Dir(10, 20), Dir(45, 200), Dir(80, 300)};
    std::vector<Vector3f> both = {Dir(30, 20), Dir(75, 100), Dir(150, 250)};
    return {
        {"diffuse", [] { return std::make_unique<DiffuseBxDF>(FromRGB(RGB(0.5f, 0.8f, 1.f))); }, {Dir(10, 20), Dir(60, 90), Dir(120, 10)}},
        {"diffusetransmission", [] { return std::make_unique<DiffuseTransmissionBxDF>(FromRGB(RGB(0.3f, 0.5f, 0.1f)), FromRGB(RGB(0.6f, 0.2f, 0.4f))); }, both},
        {"diffusetransmission_no_t", [] { return std::make_unique<DiffuseTransmissionBxDF>(FromRGB(RGB(0.7f)), FromRGB(RGB(0.f))); }, {Dir(40, 0), Dir(130, 50)}},
        {"conductor_iso_0.3", [=] { return std::make_unique<ConductorBxDF>(TR(0.3f, 0.3f), FromRGB(gold_eta), FromRGB(gold_k)); }, up},
        {"conductor_aniso_0.1_0.5", [=] { return std::make_unique<ConductorBxDF>(TR(0.1f, 0.5f), FromRGB(gold_eta), FromRGB(gold_k)); }, up},
        {"conductor_aniso_0.7_0.2", [=] { return std::make_unique<ConductorBxDF>(TR(0.7f, 0.2f), FromRGB(RGB(1.f)), FromRGB(RGB(3.f))); }, up},
        {"dielectric_1.5_0.3", [] { return std::make_unique<DielectricBxDF>(1.5f, TR(0.3f, 0.3f)); }, both},
        {"dielectric_1.33_aniso", [] { return std::make_unique<DielectricBxDF>(1.33f, TR(0.2f, 0.6f)); }, both},
        {"dielectric_0.67_0.5", [] { return std::make_unique<DielectricBxDF>(1 / 1.5f, TR(0.5f, 0.5f)); }, both},
        // Ashikhmin-Shirley: isotropic, strongly anisotropic both ways, sharp; diffuse- and
        // specular-dominated mixes, R_d = 0 (steel); below-surface wo exercises two-sidedness.
        {"as_iso_10", [] { return std::make_unique<AshikhminShirleyBxDF>(FromRGB(RGB(0.5f)), FromRGB(RGB(0.05f)), 10, 10, 0.3f); }, both},
        {"as_aniso_100_5", [] { return std::make_unique<AshikhminShirleyBxDF>(FromRGB(RGB(0.3f, 0.2f, 0.1f)), FromRGB(RGB(0.4f)), 100, 5, 0.6f); }, up},
        {"as_aniso_3_400", [] { return std::make_unique<AshikhminShirleyBxDF>(FromRGB(RGB(0.1f)), FromRGB(RGB(0.6f, 0.5f, 0.4f)), 3, 400, 0.8f); }, up},
        {"as_steel_1000_50", [] { return std::make_unique<AshikhminShirleyBxDF>(FromRGB(RGB(0.f)), FromRGB(RGB(0.9f)), 1000, 50, 0.9f); }, up},
        // Hair: any wo (its frame is the fibre's), a rough and a sharp fibre (the sharp one takes
        // the small-variance branch of M_p). Not reciprocal in this parameterisation: h belongs
        // to the hit, and swapping wo and wi with h held fixed is not the reversed path.
        {"hair_rough", [] { return std::make_unique<HairBxDF>(0.3f, 1.55f, FromRGB(RGB(0.2f, 0.5f, 1.f)), 0.5f, 0.4f, 2.f); },
         {Dir(30, 20), Dir(90, 100), Dir(150, 250)}, "h is the hit's offset: swapping wo and wi at fixed h is not the reversed path"},
        {"hair_sharp", [] { return std::make_unique<HairBxDF>(-0.6f, 1.55f, FromRGB(RGB(0.05f, 0.1f, 0.3f)), 0.12f, 0.2f, 3.f); },
         {Dir(60, 80), Dir(120, 300)}, "h is the hit's offset: swapping wo and wi at fixed h is not the reversed path"},
        {"measured_ggx", [] { return std::make_unique<MeasuredBxDF>(GoldenMeasuredBrdf(), SampledWavelengths::RGB()); },
         {Dir(5, 20), Dir(50, 200), Dir(80, 300), Dir(130, 40)}, "tabulated per wo: reciprocal to interpolation error (measured_bxdf_test)"},
        {"btf_lambertian", [] { return std::make_unique<BtfBxDF>(&LambertianBtf(), Point2f(0.3f, 0.6f), SampledWavelengths::RGB()); }, up, "interpolated measured data is not exactly reciprocal"},
    };
}

int TotalChi2Tests() {
    int n = 0;
    for (const auto &c : Cases()) n += int(c.wos.size());
    return n;
}

class BxdfTest : public ::testing::TestWithParam<BxdfCase> {};

TEST_P(BxdfTest, SamplingMatchesPdfChi2) {
    auto bxdf = GetParam().make();
    for (const Vector3f &wo : GetParam().wos) {
        SCOPED_TRACE("wo = (" + std::to_string(wo.x) + ", " + std::to_string(wo.y) + ", " + std::to_string(wo.z) + ")");
        auto res = test::Chi2Test(
            [&](float u0, Point2f u) -> std::optional<test::DirectionSample> {
                auto s = bxdf->Sample_f(wo, u0, u);
                if (!s || s->pdf == 0) return std::nullopt;
                return test::DirectionSample{s->wi, s->pdf};
            },
            [&](const Vector3f &wi) { return bxdf->PDF(wo, wi); }, 1000000, TotalChi2Tests());
        EXPECT_TRUE(res.passed) << res.message;
        EXPECT_LE(res.pdfIntegral, 1.01);
        EXPECT_GE(res.pdfIntegral, 0.5);  // most mass lies in the sphere (the rest: absorbed/failed samples)
    }
}

TEST_P(BxdfTest, SampleAgreesWithPdfAndF) {
    auto bxdf = GetParam().make();
    RNG rng(7);
    for (const Vector3f &wo : GetParam().wos)
        for (int i = 0; i < 20000; ++i) {
            auto s = bxdf->Sample_f(wo, rng.Uniform(), {rng.Uniform(), rng.Uniform()});
            if (!s) continue;
            float pdf = bxdf->PDF(wo, s->wi);
            RGB f = ToRGB(bxdf->f(wo, s->wi));
            ASSERT_NEAR(pdf, s->pdf, 2e-3f * std::max(1.f, s->pdf));
            for (int c = 0; c < 3; ++c) ASSERT_NEAR(f[c], s->f[c], 2e-3f * std::max(1.f, s->f[c]));
        }
}

TEST_P(BxdfTest, AlbedoAtMostOne) {
    auto bxdf = GetParam().make();
    RNG rng(11);
    for (const Vector3f &wo : GetParam().wos) {
        RGB sum(0.f);
        const int n = 200000;
        for (int i = 0; i < n; ++i) {
            auto s = bxdf->Sample_f(wo, rng.Uniform(), {rng.Uniform(), rng.Uniform()});
            if (!s || s->pdf == 0) continue;
            // Radiance crossing an interface is scaled by 1/eta'^2; energy is conserved for
            // importance (flux), which undoes that factor.
            float toFlux = s->transmission ? Sqr(s->eta) : 1.f;
            sum += ToRGB(s->f) * (std::abs(s->wi.z) / s->pdf * toFlux);
        }
        RGB albedo = sum / float(n);
        EXPECT_LE(albedo.MaxComponent(), 1.01f) << "wo.z = " << wo.z;
        EXPECT_GT(albedo.MaxComponent(), 0.05f);
    }
}

TEST_P(BxdfTest, ReciprocityWhereItHolds) {
    // Both directions above the surface: reflection, which is reciprocal for every analytic BSDF
    // here (radiance transmission through an interface is not: it carries 1/eta'^2).
    if (GetParam().whyNotReciprocal) GTEST_SKIP() << GetParam().whyNotReciprocal;
    auto bxdf = GetParam().make();
    RNG rng(3);
    for (int i = 0; i < 1000; ++i) {
        Vector3f a = Dir(89 * rng.Uniform(), 360 * rng.Uniform()), b = Dir(89 * rng.Uniform(), 360 * rng.Uniform());
        RGB fab = ToRGB(bxdf->f(a, b)), fba = ToRGB(bxdf->f(b, a));
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(fab[c], fba[c], 1e-4f * std::max(1.f, fab[c]));
    }
}

INSTANTIATE_TEST_SUITE_P(AllBxdfs, BxdfTest, ::testing::ValuesIn(Cases()),
                         [](const auto &info) {
                             std::string n = info.param.name;
                             for (char &c : n) if (c == '.') c = 'p';
                             return n;
                         });

TEST(SmoothBxdfs, ConductorMirrorReflectsFresnel) {
    RGB eta(0.2f, 0.9f, 1.1f), k(3.9f, 2.4f, 2.1f);
    ConductorBxDF mirror(TrowbridgeReitzDistribution(0, 0), FromRGB(eta), FromRGB(k));
    ASSERT_TRUE(mirror.IsSpecular());
    Vector3f wo = Dir(40, 30);
    auto s = mirror.Sample_f(wo, 0.5f, {0.3f, 0.6f});
    ASSERT_TRUE(s);
    EXPECT_TRUE(s->specular);
    EXPECT_NEAR(s->wi.x, -wo.x, 1e-6);
    EXPECT_NEAR(s->wi.z, wo.z, 1e-6);
    RGB expected = ToRGB(FrComplex(wo.z, FromRGB(eta), FromRGB(k)));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(s->f[c] * s->wi.z / s->pdf, expected[c], 1e-5);
    EXPECT_EQ(mirror.f(wo, s->wi), SampledSpectrum(0.f));  // delta lobes have no finite value
}

TEST(SmoothBxdfs, DielectricSplitsByFresnelAndObeysSnell) {
    const float eta = 1.5f;
    DielectricBxDF glass(eta, TrowbridgeReitzDistribution(0, 0));
    Vector3f wo = Dir(50, 10);
    float R = FrDielectric(wo.z, eta);
    // Normal incidence: R = ((eta-1)/(eta+1))^2.
    EXPECT_NEAR(FrDielectric(1, eta), Sqr((eta - 1) / (eta + 1)), 1e-6);
    auto refl = glass.Sample_f(wo, R * 0.5f, {0.5f, 0.5f});
    auto refr = glass.Sample_f(wo, R + (1 - R) * 0.5f, {0.5f, 0.5f});
    ASSERT_TRUE(refl && refr);
    EXPECT_FALSE(refl->transmission);
    EXPECT_TRUE(refr->transmission);
    EXPECT_NEAR(refl->pdf, R, 1e-6);
    EXPECT_NEAR(refl->f[0] * refl->wi.z / refl->pdf, 1, 1e-5);  // weight R/R
    // Snell: sin(theta_o) = eta sin(theta_t); the transmitted weight is T/eta^2 / T.
    EXPECT_NEAR(SinTheta(wo), eta * SinTheta(refr->wi), 1e-5);
    EXPECT_LT(refr->wi.z, 0);
    EXPECT_NEAR(refr->f[0] * std::abs(refr->wi.z) / refr->pdf, 1 / Sqr(eta), 1e-5);
    // Beyond the critical angle from inside: total internal reflection only.
    Vector3f inside = Dir(180 - 60, 0);
    EXPECT_EQ(FrDielectric(inside.z, eta), 1.f);
}

// R + T reflect and transmit exactly their share: the albedo of each side, by sampling.
TEST(DiffuseTransmission, SidesCarryRAndT) {
    DiffuseTransmissionBxDF b(FromRGB(RGB(0.3f, 0.5f, 0.1f)), FromRGB(RGB(0.6f, 0.2f, 0.4f)));
    RNG rng(4);
    RGB up(0.f), down(0.f);
    const int n = 400000;
    Vector3f wo = Dir(35, 80);
    for (int i = 0; i < n; ++i) {
        auto s = b.Sample_f(wo, rng.Uniform(), {rng.Uniform(), rng.Uniform()});
        ASSERT_TRUE(s);
        EXPECT_EQ(s->transmission, s->wi.z < 0);
        (s->wi.z > 0 ? up : down) += ToRGB(s->f) * (std::abs(s->wi.z) / s->pdf);
    }
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(up[c] / n, (c == 0 ? 0.3f : c == 1 ? 0.5f : 0.1f), 0.005f);
        EXPECT_NEAR(down[c] / n, (c == 0 ? 0.6f : c == 1 ? 0.2f : 0.4f), 0.005f);
    }
    // Transmission is reciprocal too: f(a, b) = f(b, a) across the surface.
    EXPECT_EQ(b.f(Dir(20, 0), Dir(150, 40)), b.f(Dir(150, 40), Dir(20, 0)));
}

TEST(Chi2Harness, RejectsAWrongPdf) {
    // A sampler of the cosine lobe checked against the uniform pdf must fail: the test can fail.
    auto res = test::Chi2Test(
        [](float, Point2f u) -> std::optional<test::DirectionSample> {
            DiffuseBxDF d(FromRGB(RGB(1.f)));
            auto s = d.Sample_f(Vector3f(0, 0, 1), 0, u);
            return test::DirectionSample{s->wi, s->pdf};
        },
        [](const Vector3f &w) { return w.z > 0 ? Inv2Pi : 0.f; }, 200000);
    EXPECT_FALSE(res.passed);
    EXPECT_NEAR(test::GammaQ(1, 2), std::exp(-2.0), 1e-12);  // Q(1, x) = e^-x
}

}  // namespace
}  // namespace bendrt

namespace bendrt {
namespace {
// The conductor Fresnel term written out in real arithmetic against std::complex's evaluation of
// the same formula, and at normal incidence against ((n-1)^2 + k^2) / ((n+1)^2 + k^2).
TEST(Fresnel, ConductorMatchesTheComplexFormulaAndNormalIncidence) {
    using C = std::complex<double>;
    for (auto [n, k] : {std::pair{0.143, 3.98}, {0.2, 2.4}, {1.5, 0.0}, {1.1, 0.3}, {2.4, 1e-4}})
        for (double cosI : {1.0, 0.9, 0.6, 0.3, 0.05, 0.0}) {
            C eta(n, k);
            double sin2I = 1 - cosI * cosI;
            C cosT = std::sqrt(1.0 - sin2I / (eta * eta));
            double ref = (std::norm((eta * cosI - cosT) / (eta * cosI + cosT)) +
                          std::norm((cosI - eta * cosT) / (cosI + eta * cosT))) / 2;
            EXPECT_NEAR(FrComplex(float(cosI), std::complex<float>(float(n), float(k))), ref, 2e-5) << n << " " << k << " " << cosI;
        }
    double n = 0.143, k = 3.98;
    EXPECT_NEAR(FrComplex(1.f, std::complex<float>(float(n), float(k))), (Sqr(n - 1) + k * k) / (Sqr(n + 1) + k * k), 1e-6);
}
}  // namespace
}  // namespace bendrt

namespace bendrt {
namespace {

// Analytic identities of the Trowbridge-Reitz distribution, by quadrature over the hemisphere of
// microfacet normals: the projected normals cover the macro-surface once (the integral of
// D cos(theta_m) is 1), and Smith's Lambda is consistent with D (the visible normals'
// projected area from any w is w's own: the integral of G1(w) max(0, w.wm) D(wm) is cos(theta)).
TEST(TrowbridgeReitz, ProjectedNormalsAndVisibleNormalsIntegrateToTheirAreas) {
    const int nTheta = 4000, nPhi = 720;
    for (auto [ax, ay] : {std::pair{0.3f, 0.3f}, std::pair{0.12f, 0.5f}, std::pair{0.8f, 0.25f}}) {
        TrowbridgeReitzDistribution d(ax, ay);
        const Vector3f w = Normalize(Vector3f(std::sin(1.05f) * std::cos(0.5f), std::sin(1.05f) * std::sin(0.5f), std::cos(1.05f)));
        double projected = 0, visible = 0;
        for (int i = 0; i < nTheta; ++i) {
            const double theta = (i + 0.5) * (Pi / 2) / nTheta;
            for (int j = 0; j < nPhi; ++j) {
                const double phi = (j + 0.5) * 2 * Pi / nPhi;
                const Vector3f wm(float(std::sin(theta) * std::cos(phi)), float(std::sin(theta) * std::sin(phi)),
                                  float(std::cos(theta)));
                const double dOmega = std::sin(theta) * (Pi / 2 / nTheta) * (2 * Pi / nPhi);
                projected += d.D(wm) * wm.z * dOmega;
                visible += d.G1(w) * std::max(0.f, Dot(w, wm)) * d.D(wm) * dOmega;
            }
        }
        EXPECT_NEAR(projected, 1, 2e-3) << ax << " " << ay;
        EXPECT_NEAR(visible / w.z, 1, 2e-3) << ax << " " << ay;
    }
}

}  // namespace
}  // namespace bendrt
