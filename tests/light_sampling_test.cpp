// Light selection and light sampling as pbrt-v4 does them: the BVH light sampler's
// probabilities (consistent between Sample and PMF, summing to one, zero where a light cannot
// reach), a sphere light sampled by its subtended cone (analytic mean and variance), and the
// per-sample variance of the path integrator on a disk-plus-distant-light scene against the
// variance computed by quadrature of its two estimators.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/rng.h"
#include "core/scratch_buffer.h"
#include "renderer/integrators/path_integrator.h"
#include "renderer/lights/bvh_light_sampler.h"
#include "renderer/render/render_scene.h"
#include "renderer/samplers/sampler.h"
#include "renderer/scene/parser.h"
#include "renderer/shapes/sphere.h"

namespace bendrt {
namespace {

// Every light SampleLight picks over a fine grid of u, with the share of u that picked it.
std::map<const Light *, double> SampledShares(const RenderScene &s, const LightSampleContext &ctx, int n = 20000) {
    std::map<const Light *, double> share;
    for (int i = 0; i < n; ++i) {
        auto l = s.SampleLight(ctx, (i + 0.5f) / n);
        if (!l) continue;
        EXPECT_NEAR(l->p, s.LightPMF(ctx, l->light), 1e-5f * l->p + 1e-7f);
        share[l->light] += 1.0 / n;
    }
    return share;
}

const char *kManyLights = R"(WorldBegin
AttributeBegin Translate 0 0 4 ReverseOrientation AreaLightSource "diffuse" "rgb L" [5 5 5] Shape "disk" "float radius" 1 AttributeEnd
AttributeBegin Translate 3 1 2 AreaLightSource "diffuse" "rgb L" [20 20 20] Shape "sphere" "float radius" 0.3 AttributeEnd
AttributeBegin AreaLightSource "diffuse" "rgb L" [2 2 2] "bool twosided" true
  Shape "trianglemesh" "point3 P" [-5 -5 6  -4 -5 6  -4 -4 6] "integer indices" [0 1 2] AttributeEnd
AttributeBegin AreaLightSource "diffuse" "rgb L" [9 9 9]
  Shape "trianglemesh" "point3 P" [6 0 0  6 1 0  6 0 1] "integer indices" [0 1 2] AttributeEnd
LightSource "point" "point3 from" [-2 2 1] "rgb I" [3 3 3]
LightSource "spot" "point3 from" [0 -3 3] "point3 to" [0 -3 0] "float coneangle" 20 "rgb I" [40 40 40]
LightSource "distant" "point3 from" [1 1 1] "point3 to" [0 0 0] "rgb L" [1 1 1]
)";

TEST(BvhLightSampler, PmfIsWhatSampleDrawsAndSumsToOne) {
    RenderScene s(ParseSceneString(kManyLights, "many.pbrt"), RenderOptions{});
    ASSERT_EQ(s.NumLights(), 7u);
    RNG rng(7);
    int reachable = 0;
    for (int k = 0; k < 60; ++k) {
        Point3f p(rng.Uniform() * 10 - 5, rng.Uniform() * 10 - 5, rng.Uniform() * 5);
        Normal3f n = Normalize(Vector3f(rng.Uniform() - 0.5f, rng.Uniform() - 0.5f, rng.Uniform() - 0.5f));
        LightSampleContext ctx{p, n, n};
        auto share = SampledShares(s, ctx);
        double total = 0;
        for (const auto &[light, sh] : share) {
            float pmf = s.LightPMF(ctx, light);
            EXPECT_NEAR(sh, pmf, 2e-4) << light->ToString();
            total += pmf;
        }
        // The distant light alone is half of every choice (pbrt-v4: infinite lights weigh as
        // much as the whole BVH); the BVH's half is all there unless no bounded light reaches p.
        EXPECT_GE(total, 0.5 - 1e-5);
        if (total > 0.5 + 1e-3) {
            ++reachable;
            EXPECT_NEAR(total, 1.0, 1e-4);
        }
        EXPECT_GT(share.size(), 1u);
    }
    EXPECT_GT(reachable, 50);
}

TEST(BvhLightSampler, AnUnknownLightSamplerIsAnErrorNamingTheKnownOnes) {
    try {
        RenderScene s(ParseSceneString("Integrator \"path\" \"string lightsampler\" \"exhaustiv\"\nWorldBegin\n", "x.pbrt"),
                      RenderOptions{});
        FAIL() << "accepted";
    } catch (const UserError &e) {
        EXPECT_NE(std::string(e.what()).find("x.pbrt:1:"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("\"exhaustiv\": unknown light sampler (bvh, power, uniform)"),
                  std::string::npos)
            << e.what();
    }
}

TEST(BvhLightSampler, AOneSidedLightCannotBeChosenBehindItsBack) {
    RenderScene s(ParseSceneString(R"(WorldBegin
AttributeBegin Translate 0 0 2 ReverseOrientation AreaLightSource "diffuse" "rgb L" [10 10 10] Shape "disk" "float radius" 1 AttributeEnd
LightSource "distant" "point3 from" [0.6 0 0.8] "point3 to" [0 0 0] "rgb L" [1 1 1]
)", "disk.pbrt"),
                  RenderOptions{});
    // Below the disk (it emits downwards): the disk and the distant light, half each.
    LightSampleContext below{Point3f(0, 0, 0), Normal3f(0, 0, 1), Normal3f(0, 0, 1)};
    auto share = SampledShares(s, below);
    ASSERT_EQ(share.size(), 2u);
    for (const auto &[light, sh] : share) EXPECT_NEAR(sh, 0.5, 1e-4) << light->ToString();
    // Above it: only the distant light; the BVH's half of u picks nothing.
    LightSampleContext above{Point3f(0, 0, 4), Normal3f(0, 0, 1), Normal3f(0, 0, 1)};
    share = SampledShares(s, above);
    ASSERT_EQ(share.size(), 1u);
    EXPECT_NEAR(share.begin()->second, 0.5, 1e-4);
    EXPECT_EQ(share.begin()->first->Type(), LightType::DeltaDirection);
}

TEST(BvhLightSampler, ANearLightIsChosenOverAFarBrighterOne) {
    // Two equal-power point lights; the one 10x nearer gets ~100x the importance (1/d^2).
    RenderScene s(ParseSceneString(R"(WorldBegin
LightSource "point" "point3 from" [0 0 1] "rgb I" [1 1 1]
LightSource "point" "point3 from" [0 0 10] "rgb I" [1 1 1]
)", "two.pbrt"),
                  RenderOptions{});
    LightSampleContext ctx{Point3f(0, 0, 0), Normal3f(0, 0, 1), Normal3f(0, 0, 1)};
    auto share = SampledShares(s, ctx);
    ASSERT_EQ(share.size(), 2u);
    double nearShare = 0;
    for (const auto &[light, sh] : share) nearShare = std::max(nearShare, sh);
    EXPECT_NEAR(nearShare, 100.0 / 101.0, 2e-3);
}

TEST(SphereLight, ConeSamplingSeesOnlyTheNearSideWithAnalyticVariance) {
    // A sphere of radius 1 at distance 4 from p, which faces it: irradiance E = pi L sin^2.
    Sphere sphere(Translate(Vector3f(0, 0, 4)), false, 1, -1, 1, 360);
    Point3f p(0, 0, 0);
    const double sin2 = 1.0 / 16, cosMax = std::sqrt(1 - sin2), solidAngle = 2 * M_PI * (1 - cosMax);
    RNG rng(3);
    const int n = 200000;
    double sum = 0, sum2 = 0;
    for (int i = 0; i < n; ++i) {
        float u0 = rng.Uniform();
        Point2f u(rng.Uniform(), rng.Uniform());
        auto ss = sphere.SampleSeenFrom(p, u0, u);
        ASSERT_TRUE(ss.has_value());
        Vector3f wi = Normalize(ss->p - p);
        ASSERT_GT(Dot(ss->n, -wi), -1e-4f) << "a sample on the far side";
        ASSERT_NEAR(Length(ss->p - Point3f(0, 0, 4)), 1.f, 1e-4f);
        ASSERT_NEAR(ss->pdf, 1 / solidAngle, 1e-3 / solidAngle);
        ASSERT_NEAR(sphere.PdfSeenFrom(p, wi, ss->p, ss->n), ss->pdf, 1e-3f * ss->pdf);
        double x = wi.z / ss->pdf;  // the irradiance estimator with L = 1
        sum += x;
        sum2 += x * x;
    }
    double mean = sum / n, var = sum2 / n - mean * mean;
    // cos(theta) is uniform on [cosMax, 1] under uniform cone sampling.
    double expectedVar = solidAngle * solidAngle * (1 - cosMax) * (1 - cosMax) / 12;
    EXPECT_NEAR(mean, M_PI * sin2, 4 * std::sqrt(expectedVar / n));
    EXPECT_NEAR(var, expectedVar, 0.03 * expectedVar);
    // Area sampling (half the samples on the far side) would have more than twice the variance.
    // From inside, SampleSeenFrom falls back to area sampling.
    auto inside = sphere.SampleSeenFrom(Point3f(0, 0, 4.5f), 0.5f, Point2f(0.3f, 0.7f));
    ASSERT_TRUE(inside.has_value());
    EXPECT_NEAR(Length(inside->p - Point3f(0, 0, 4)), 1.f, 1e-4f);
}

// Cone samples carry only the point and normal; they must be what the general path (the
// surface frame at a ray's hit) gives there, under every orientation: reversed, mirrored by
// a handedness-swapping scale, both.
TEST(SphereLight, ConeSamplesHaveTheSurfaceNormalOfARayHit) {
    const Transform base = Translate(Vector3f(1, -2, 6)) * Rotate(30, Vector3f(1, 1, 0));
    for (bool reverse : {false, true})
        for (float mirror : {1.f, -1.f}) {
            Sphere sphere(base * Scale(1.5f * mirror, 1.5f, 1.5f), reverse, 1, -1, 1, 360);
            const Point3f ref(0.5f, 0.2f, -1);
            RNG rng(11);
            for (int i = 0; i < 200; ++i) {
                Point2f u(rng.Uniform(), rng.Uniform());
                auto ss = sphere.SampleSeenFrom(ref, 0.5f, u);
                ASSERT_TRUE(ss.has_value());
                Ray ray(ref, ss->p - ref);
                SurfaceInteraction si = sphere.Interaction(ray, 1, 0, 0, 0);
                ASSERT_NEAR(Distance(si.p, ss->p), 0.f, 1e-4f);
                ASSERT_GT(Dot(Vector3f(si.n), Vector3f(ss->n)), 0.9999f) << "reverse " << reverse << " mirror " << mirror;
            }
        }
}

// The scene: a diffuse plane (reflectance 0.5) at z = 0; a one-sided disk light (L = 10,
// radius 1) facing down from z = 2; a distant light (L = 1) from (0.6, 0, 0.8). One bounce.
const char *kDiskAndDistant = R"(Integrator "path" "integer maxdepth" 1
WorldBegin
AttributeBegin Translate 0 0 2 ReverseOrientation AreaLightSource "diffuse" "rgb L" [10 10 10] Shape "disk" "float radius" 1 AttributeEnd
LightSource "distant" "point3 from" [0.6 0 0.8] "point3 to" [0 0 0] "rgb L" [1 1 1]
Material "diffuse" "rgb reflectance" [0.5 0.5 0.5]
Shape "trianglemesh" "point3 P" [-50 -50 0  50 -50 0  50 50 0  -50 50 0] "integer indices" [0 1 2 0 2 3]
)";

TEST(PathIntegrator, DiskAndDistantLightVarianceIsTheQuadratureOfItsEstimators) {
    RenderScene scene(ParseSceneString(kDiskAndDistant, "disk-distant.pbrt"), RenderOptions{});
    // Expected mean and variance at the origin. Next-event estimation: the distant light with
    // probability 1/2 (f L cos / (1/2)), else a uniform point of the disk with the power
    // heuristic against cosine BSDF sampling; BSDF sampling: rho L w_b where it meets the disk.
    // The two use independent sample dimensions, so their variances add.
    const double rho = 0.5, f = rho / M_PI, L = 10, h = 2, R = 1, pmf = 0.5;
    const double cosD = 0.8, Ld = 1;
    double mean = pmf * (f * Ld * cosD / pmf), second = pmf * std::pow(f * Ld * cosD / pmf, 2);
    double bsdfMean = 0, bsdfSecond = 0;
    const int nr = 600, nphi = 64;
    for (int i = 0; i < nr; ++i)
        for (int j = 0; j < nphi; ++j) {
            double r = (i + 0.5) * R / nr, dA = (R / nr) * r * (2 * M_PI / nphi);
            double d2 = r * r + h * h, cosT = h / std::sqrt(d2);  // cos at the plane = cos at the disk
            double dOmega = dA * cosT / d2;
            double pLight = pmf * d2 / (cosT * M_PI * R * R), pBsdf = cosT / M_PI;
            double wL = pLight * pLight / (pLight * pLight + pBsdf * pBsdf), wB = 1 - wL;
            double g = f * L * cosT;  // the integrand per solid angle
            // NEE (disk chosen with prob pmf, then uniform by area): value g wL / pLight, density pLight.
            mean += g * wL * dOmega;
            second += std::pow(g * wL / pLight, 2) * pLight * dOmega;
            bsdfMean += g * wB * dOmega;
            bsdfSecond += std::pow(g * wB / pBsdf, 2) * pBsdf * dOmega;
        }
    const double expectedMean = mean + bsdfMean;
    const double expectedVar = (second - mean * mean) + (bsdfSecond - bsdfMean * bsdfMean);

    IndependentSampler sampler(1, 11);
    ScratchBuffer scratch;
    RayCounter counter;
    const Point3f from(3, 0, 1);
    const int n = 400000;
    double sum = 0, sum2 = 0;
    for (int i = 0; i < n; ++i) {
        sampler.StartPixelSample(Point2i{0, 0}, i, 0);
        // The RGB basis: the scene is grey, so every channel is the quadrature's value.
        SampledWavelengths lambda = SampledWavelengths::RGB();
        RGB Lo = ToRGB(PathLi(scene, Ray(from, Normalize(Point3f(0, 0, 0) - from)), lambda, sampler, scratch, counter));
        scratch.Reset();
        sum += Lo.g;
        sum2 += double(Lo.g) * Lo.g;
    }
    double m = sum / n, v = sum2 / n - m * m;
    EXPECT_NEAR(m, expectedMean, 4 * std::sqrt(expectedVar / n));
    EXPECT_NEAR(v, expectedVar, 0.05 * expectedVar) << "mean " << m << " expected " << expectedMean;
}

}  // namespace
}  // namespace bendrt
