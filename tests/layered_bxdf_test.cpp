// The layered BSDF (coateddiffuse, coatedconductor): closed forms for a smooth coat over a
// Lambertian base and over a mirror, the identity of an index-matched coat, sampled weights
// against f (the chi-square harness for stochastic BSDFs), energy, reciprocity, and the
// building blocks (Henyey-Greenstein sampling, lobe-restricted dielectric sampling) through the
// ordinary chi-square test.
#include <gtest/gtest.h>

#include <cstdio>

#include <complex>

#include "materials/bxdfs/conductor_bxdf.h"
#include "materials/bxdfs/dielectric_bxdf.h"
#include "materials/bxdfs/diffuse_bxdf.h"
#include "materials/bxdfs/hg_phase_function.h"
#include "materials/bxdfs/layered_bxdf.h"
#include "core/rng.h"
#include "core/sampling.h"
#include "tests/chi2.h"

namespace bendrt {
namespace {

using TR = TrowbridgeReitzDistribution;

Vector3f Dir(float thetaDeg, float phiDeg) {
    return SphericalDirection(std::sin(Radians(thetaDeg)), std::cos(Radians(thetaDeg)), Radians(phiDeg));
}

// Textbook Fresnel reflectance of unpolarised light from a medium of index n1 into n2,
// written independently of materials/fresnel.h.
double Fresnel(double cosI, double n1, double n2) {
    double sinT = n1 / n2 * std::sqrt(std::max(0.0, 1 - cosI * cosI));
    if (sinT >= 1) return 1;
    double cosT = std::sqrt(1 - sinT * sinT);
    double rs = (n1 * cosI - n2 * cosT) / (n1 * cosI + n2 * cosT);
    double rp = (n2 * cosI - n1 * cosT) / (n2 * cosI + n1 * cosT);
    return (rs * rs + rp * rp) / 2;
}

// Cosine-weighted hemispherical average 2 ∫ F(mu) mu dmu, by the midpoint rule.
double HemisphericalFresnel(double n1, double n2) {
    const int n = 200000;
    double s = 0;
    for (int i = 0; i < n; ++i) {
        double mu = (i + 0.5) / n;
        s += Fresnel(mu, n1, n2) * mu;
    }
    return 2 * s / n;
}

struct Layers {
    std::unique_ptr<BxDF> top, bottom, layered;
};

Layers CoatedDiffuse(float eta, float coatAlpha, float rho, LayerSlab slab) {
    Layers l;
    l.top = std::make_unique<DielectricBxDF>(eta, TR(coatAlpha, coatAlpha));
    l.bottom = std::make_unique<DiffuseBxDF>(FromRGB(RGB(rho)));
    l.layered = std::make_unique<LayeredBxDF>(l.top.get(), l.bottom.get(), slab);
    return l;
}

Layers CoatedConductor(float eta, float coatAlpha, float metalAlpha, RGB metalEta, RGB metalK, LayerSlab slab) {
    Layers l;
    l.top = std::make_unique<DielectricBxDF>(eta, TR(coatAlpha, coatAlpha));
    l.bottom = std::make_unique<ConductorBxDF>(TR(metalAlpha, metalAlpha), FromRGB(metalEta / eta), FromRGB(metalK / eta));
    l.layered = std::make_unique<LayeredBxDF>(l.top.get(), l.bottom.get(), slab);
    return l;
}

LayerSlab ThinClearSlab(int maxDepth, int nSamples) {
    LayerSlab s;
    s.thickness = 1e-6f;  // no attenuation to speak of
    s.albedo = SampledSpectrum(0.f);
    s.maxDepth = maxDepth;
    s.nSamples = nSamples;
    return s;
}

RGB Albedo(const BxDF &b, const Vector3f &wo, int n, uint64_t seed = 1) {
    RNG rng(seed);
    RGB sum(0.f);
    for (int i = 0; i < n; ++i) {
        auto s = b.Sample_f(wo, rng.Uniform(), {rng.Uniform(), rng.Uniform()});
        if (!s || s->pdf == 0) continue;
        sum += ToRGB(s->f) * (std::abs(s->wi.z) / s->pdf);
    }
    return sum / float(n);
}

// A smooth coat of index eta over a Lambertian base rho, no absorption between them: light
// enters with 1 - F(theta_o), the base and the coat's inside exchange it (internal diffuse
// reflectance Fi), and it leaves with 1 - F(theta_i). Radiance gains 1/eta^2 entering the
// denser medium:  f = (1 - F_o)(1 - F_i) rho / (pi eta^2 (1 - rho Fi)).
TEST(CoatedDiffuse, SmoothClearCoatMatchesTheClosedForm) {
    const float eta = 1.5f, rho = 0.7f;
    const double Fi = HemisphericalFresnel(eta, 1);
    Layers l = CoatedDiffuse(eta, 0, rho, ThinClearSlab(200, 65536));
    for (auto [to, ti] : {std::pair{0.f, 30.f}, {40.f, 60.f}, {75.f, 10.f}, {60.f, 85.f}}) {
        Vector3f wo = Dir(to, 30), wi = Dir(ti, 200);
        double expected = (1 - Fresnel(wo.z, 1, eta)) * (1 - Fresnel(wi.z, 1, eta)) * rho /
                          (Pi * eta * eta * (1 - rho * Fi));
        RGB f = ToRGB(l.layered->f(wo, wi));
        EXPECT_NEAR(f.g, expected, 0.01 * expected) << "theta_o " << to << " theta_i " << ti;
        // Two-sided: the same from below.
        EXPECT_NEAR(l.layered->f(-wo, -wi)[1], expected, 0.01 * expected);
        EXPECT_EQ(l.layered->f(wo, -wi), SampledSpectrum(0.f));  // an opaque base transmits nothing
    }
    // Directional albedo, specular coat reflection included:
    // A = F_o + (1 - F_o) rho (1 - Fi) / (1 - rho Fi).
    for (float to : {0.f, 50.f, 80.f}) {
        Vector3f wo = Dir(to, 10);
        double Fo = Fresnel(wo.z, 1, eta);
        double expected = Fo + (1 - Fo) * rho * (1 - Fi) / (1 - rho * Fi);
        Layers one = CoatedDiffuse(eta, 0, rho, ThinClearSlab(200, 1));
        EXPECT_NEAR(Albedo(*one.layered, wo, 400000).g, expected, 0.006) << "theta_o " << to;
    }
}

TEST(CoatedDiffuse, WhiteBaseUnderAClearCoatConservesEnergy) {
    Layers l = CoatedDiffuse(1.5f, 0, 1, ThinClearSlab(1000, 1));
    for (float to : {5.f, 45.f, 85.f}) EXPECT_NEAR(Albedo(*l.layered, Dir(to, 0), 300000).g, 1, 0.01);
    // A rough coat loses what its single-scattering microfacets lose, more the rougher it is
    // (light inside meets the coat's rough underside many times), and never gains.
    Layers slightly = CoatedDiffuse(1.5f, 0.05f, 1, ThinClearSlab(1000, 1));
    Layers rough = CoatedDiffuse(1.5f, 0.5f, 1, ThinClearSlab(1000, 1));
    for (float to : {5.f, 45.f, 85.f}) {
        float a = Albedo(*slightly.layered, Dir(to, 0), 300000).g, b = Albedo(*rough.layered, Dir(to, 0), 300000).g;
        EXPECT_LE(a, 1.01f);
        EXPECT_GT(a, 0.9f);
        EXPECT_LT(b, a - 0.1f);
        EXPECT_GT(b, 0.3f);
    }
}

// A smooth coat over a smooth metal: one specular direction, and the coat and the metal
// exchange light along it: A = F + (1 - F)^2 Rm / (1 - F Rm), Rm at the refracted angle.
TEST(CoatedConductor, SmoothCoatOverMirrorMatchesTheGeometricSeries) {
    const float eta = 1.5f;
    RGB metalEta(0.2f, 0.9f, 1.1f), metalK(3.9f, 2.4f, 2.1f);
    Layers l = CoatedConductor(eta, 0, 0, metalEta, metalK, ThinClearSlab(200, 1));
    for (float to : {0.f, 45.f, 70.f}) {
        Vector3f wo = Dir(to, 70);
        double F = Fresnel(wo.z, 1, eta);
        double cosT = std::sqrt(1 - Sqr(std::sin(Radians(to)) / eta));
        RGB rgb = Albedo(*l.layered, wo, 200000);
        for (int c = 0; c < 3; ++c) {
            // The metal under the coat: its IOR relative to the coat's, textbook complex Fresnel.
            std::complex<double> n2(metalEta[c] / eta, metalK[c] / eta);
            std::complex<double> sinT2 = (1 - cosT * cosT) / (n2 * n2), cos2 = std::sqrt(1.0 - sinT2);
            double rs = std::norm((cosT - n2 * cos2) / (cosT + n2 * cos2));
            double rp = std::norm((n2 * cosT - cos2) / (n2 * cosT + cos2));
            double Rm = (rs + rp) / 2;
            double expected = F + Sqr(1 - F) * Rm / (1 - F * Rm);
            EXPECT_NEAR(rgb[c], expected, 0.006) << "theta_o " << to << " channel " << c;
        }
        auto s = l.layered->Sample_f(wo, 0.9f, {0.3f, 0.3f});
        ASSERT_TRUE(s);
        EXPECT_TRUE(s->specular);
        EXPECT_NEAR(s->wi.z, wo.z, 1e-5);
    }
}

// An index-matched coat (eta = 1) is no interface: the layered BSDF is the metal's.
TEST(CoatedConductor, IndexMatchedCoatIsTheBareMetal) {
    RGB metalEta(0.143119f, 0.374957f, 1.44248f), metalK(3.98316f, 2.38572f, 1.60322f);
    Layers l = CoatedConductor(1, 0, 0.3f, metalEta, metalK, ThinClearSlab(50, 64));
    ConductorBxDF bare(TR(0.3f, 0.3f), FromRGB(metalEta), FromRGB(metalK));
    for (auto [to, ti] : {std::pair{10.f, 20.f}, {45.f, 50.f}, {60.f, 30.f}, {30.f, 70.f}}) {
        Vector3f wo = Dir(to, 10), wi = Dir(ti, 170);
        RGB a = ToRGB(l.layered->f(wo, wi)), b = ToRGB(bare.f(wo, wi));
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], 0.01f * b[c]) << to << " " << ti << " channel " << c;
    }
}

struct StochasticCase {
    std::string name;
    std::function<Layers(int nSamples)> make;
    std::vector<Vector3f> wos;
};

std::vector<StochasticCase> StochasticCases() {
    LayerSlab hazy;
    hazy.thickness = 0.3f;
    hazy.albedo = FromRGB(RGB(0.8f, 0.5f, 0.2f));
    hazy.g = 0.4f;
    auto with = [](LayerSlab s, int n) {
        s.nSamples = n;
        return s;
    };
    return {
        {"rough_coat_diffuse", [](int n) { return CoatedDiffuse(1.5f, 0.4f, 0.6f, ThinClearSlab(10, n)); },
         {Dir(20, 30), Dir(70, 100)}},
        {"rough_coat_hazy_diffuse", [=](int n) { return CoatedDiffuse(1.33f, 0.3f, 0.5f, with(hazy, n)); },
         {Dir(35, 0), Dir(80, 250)}},
        {"rough_coat_rough_gold",
         [](int n) {
             return CoatedConductor(1.5f, 0.35f, 0.4f, RGB(0.143119f, 0.374957f, 1.44248f),
                                    RGB(3.98316f, 2.38572f, 1.60322f), ThinClearSlab(10, n));
         },
         {Dir(15, 60), Dir(65, 300)}},
        {"rough_coat_hazy_metal",
         [=](int n) { return CoatedConductor(1.5f, 0.5f, 0.2f, RGB(1.f), RGB(3.f), with(hazy, n)); }, {Dir(50, 10)}},
    };
}

void PrintTo(const StochasticCase &c, std::ostream *os) { *os << c.name; }

class StochasticLayered : public ::testing::TestWithParam<StochasticCase> {};

TEST_P(StochasticLayered, SampledWeightsAgreeWithF) {
    Layers sampler = GetParam().make(1), evaluator = GetParam().make(8);
    for (const Vector3f &wo : GetParam().wos) {
        SCOPED_TRACE("wo.z = " + std::to_string(wo.z));
        auto r = test::Chi2WeightTest(
            [&](float u0, Point2f u) -> std::optional<test::WeightedSample> {
                auto s = sampler.layered->Sample_f(wo, u0, u);
                if (!s || s->pdf == 0) return std::nullopt;
                EXPECT_TRUE(s->pdfIsProportional);
                return test::WeightedSample{s->wi, double(s->f.Average()) * std::abs(s->wi.z) / s->pdf};
            },
            [&](const Vector3f &wi) { return double(evaluator.layered->f(wo, wi).Average()) * std::abs(wi.z); },
            400000, 48, 7);
        EXPECT_TRUE(r.passed) << r.message;
        EXPECT_LE(r.sampledAlbedo, 1.01);
        EXPECT_GT(r.sampledAlbedo, 0.05);
    }
}

TEST_P(StochasticLayered, PdfIsADensityPositiveWhereFIs) {
    Layers l = GetParam().make(4);
    for (const Vector3f &wo : GetParam().wos) {
        // The estimate is not Sample_f's density (that has no closed form), so the chi-square
        // test does not apply: it must be positive everywhere (MIS stays unbiased) and
        // integrate to about one. Monte Carlo over the uniform sphere.
        double integral = 0;
        const int n = 200000;
        RNG rng(9);
        for (int i = 0; i < n; ++i) {
            Vector3f w = SampleUniformSphere({rng.Uniform(), rng.Uniform()});
            float pdf = l.layered->PDF(wo, w);
            ASSERT_TRUE(std::isfinite(pdf) && pdf > 0);
            integral += pdf / Inv4Pi;
        }
        integral /= n;
        // pbrt-v4's estimate counts the inside densities of the refracted directions without
        // the refraction's Jacobian, which inflates it a little; restricting the entrance's
        // reflection to its own lobe (as pbrt-v4 does) would add about 1 more for rough coats.
        EXPECT_GT(integral, 0.9) << "wo.z = " << wo.z;
        EXPECT_LT(integral, 1.5) << "wo.z = " << wo.z;
    }
}

TEST_P(StochasticLayered, ReciprocalWithinItsNoise) {
    // f is a random walk seeded by its two directions, so one pair always gives the same
    // estimate; directions moved by 1e-5 rad give independent ones of practically the same f.
    // Both orders' means are compared against 4 standard errors of their difference.
    Layers l = GetParam().make(512);
    RNG rng(5);
    auto estimate = [&](const Vector3f &a, const Vector3f &b, double *se) {
        const int k = 16;
        double sum = 0, sum2 = 0;
        for (int j = 0; j < k; ++j) {
            Vector3f nudge(1e-5f * std::cos(float(j)), 1e-5f * std::sin(float(j)), 0);
            double f = l.layered->f(Normalize(a + nudge), Normalize(b - nudge)).Average();
            sum += f;
            sum2 += f * f;
        }
        double mean = sum / k;
        *se = std::sqrt(std::max(0.0, sum2 / k - mean * mean) / (k - 1));
        return mean;
    };
    for (int i = 0; i < 6; ++i) {
        Vector3f a = Dir(80 * rng.Uniform(), 360 * rng.Uniform()), b = Dir(80 * rng.Uniform(), 360 * rng.Uniform());
        double seAB, seBA;
        double fab = estimate(a, b, &seAB), fba = estimate(b, a, &seBA);
        if (i == 0) std::printf("f(a, b) %.4f +- %.4f, f(b, a) %.4f +- %.4f\n", fab, seAB, fba, seBA);
        EXPECT_NEAR(fab, fba, 4 * std::sqrt(seAB * seAB + seBA * seBA) + 1e-4) << "standard errors " << seAB << ", " << seBA;
    }
}

INSTANTIATE_TEST_SUITE_P(Layered, StochasticLayered, ::testing::ValuesIn(StochasticCases()),
                         [](const auto &info) { return info.param.name; });

TEST(LayerBuildingBlocks, HenyeyGreensteinSamplingMatchesItsDensity) {
    for (float g : {-0.7f, 0.f, 0.3f, 0.9f}) {
        HGPhaseFunction hg(g);
        Vector3f wo = Normalize(Vector3f(0.3f, -0.2f, 0.8f));
        auto r = test::Chi2Test(
            [&](float, Point2f u) -> std::optional<test::DirectionSample> {
                auto s = hg.Sample_p(wo, u);
                return test::DirectionSample{s->wi, s->pdf};
            },
            [&](const Vector3f &wi) { return hg.PDF(wo, wi); }, 500000, 4);
        EXPECT_TRUE(r.passed) << "g = " << g << "\n" << r.message;
        EXPECT_NEAR(r.pdfIntegral, 1, 0.01) << "g = " << g;
    }
    // Forward scattering continues the path: wi near -wo.
    EXPECT_GT(HenyeyGreenstein(-1, 0.8f), 100 * HenyeyGreenstein(1, 0.8f));
}

TEST(LayerBuildingBlocks, RestrictedDielectricLobesMatchTheirPdfs) {
    DielectricBxDF rough(1.5f, TR(0.3f, 0.3f));
    int i = 0;
    for (ReflTrans lobes : {ReflTrans::Reflection, ReflTrans::Transmission})
        for (TransportMode mode : {TransportMode::Radiance, TransportMode::Importance})
            for (const Vector3f &wo : {Dir(30, 20), Dir(140, 200)}) {
                SCOPED_TRACE("case " + std::to_string(i++));
                auto r = test::Chi2Test(
                    [&](float u0, Point2f u) -> std::optional<test::DirectionSample> {
                        auto s = rough.Sample_f(wo, u0, u, mode, lobes);
                        if (!s || s->pdf == 0) return std::nullopt;
                        EXPECT_EQ(s->transmission, lobes == ReflTrans::Transmission);
                        float pdf = rough.PDF(wo, s->wi, mode, lobes);
                        EXPECT_NEAR(pdf, s->pdf, 2e-3f * std::max(1.f, pdf));
                        return test::DirectionSample{s->wi, s->pdf};
                    },
                    [&](const Vector3f &wi) { return rough.PDF(wo, wi, mode, lobes); }, 300000, 8);
                EXPECT_TRUE(r.passed) << r.message;
            }
    // Importance is not scaled by 1/eta'^2 on refraction; radiance is.
    Vector3f wo = Dir(30, 20), wi = Dir(160, 190);
    float fr = rough.f(wo, wi, TransportMode::Radiance)[1], fi = rough.f(wo, wi, TransportMode::Importance)[1];
    ASSERT_GT(fr, 0);
    EXPECT_NEAR(fi / fr, 1.5f * 1.5f, 1e-4f);
    DielectricBxDF smooth(1.5f, TR(0, 0));
    auto refl = smooth.Sample_f(wo, 0.99f, {0.5f, 0.5f}, TransportMode::Radiance, ReflTrans::Reflection);
    ASSERT_TRUE(refl);
    EXPECT_FALSE(refl->transmission);
    EXPECT_FLOAT_EQ(refl->pdf, 1);
    auto none = DiffuseBxDF(FromRGB(RGB(0.5f))).Sample_f(wo, 0.5f, {0.5f, 0.5f}, TransportMode::Radiance, ReflTrans::Transmission);
    EXPECT_FALSE(none);
}

}  // namespace
}  // namespace bendrt
