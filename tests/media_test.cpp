// Participating media: the majorant machinery against ground truth (every segment bounds the
// density it covers), chromatic media in the RGB basis against closed forms (transmittance,
// energy conservation, emission equilibrium: each channel is its own analytic case, so a wrong
// spectral-MIS weight shows in one channel), and the scene-file errors. The grey closed-form
// scenes (slab, grid, single scattering, furnace, emission) are scenes/tests/medium_*.pbrt.
#include <gtest/gtest.h>

#include <cmath>

#include "core/rng.h"
#include "renderer/media/medium_registry.h"
#include "core/perlin_noise.h"
#include "renderer/media/sampled_grid.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

TEST(SampledGrid, ReconstructsLinearFunctionsInsideAndFadesToZeroOutside) {
    // f(x, y, z) = 1 + 2x + 3y - z at the cell centres of a 4 x 5 x 6 grid.
    const int nx = 4, ny = 5, nz = 6;
    auto f = [](float x, float y, float z) { return 1 + 2 * x + 3 * y - z; };
    std::vector<float> v;
    for (int z = 0; z < nz; ++z)
        for (int y = 0; y < ny; ++y)
            for (int x = 0; x < nx; ++x) v.push_back(f((x + .5f) / nx, (y + .5f) / ny, (z + .5f) / nz));
    SampledGrid<float> g(v, nx, ny, nz);
    RNG rng(7);
    for (int i = 0; i < 200; ++i) {
        // Between the outermost sample centres the reconstruction is exact (trilinear of linear).
        const Point3f p(Lerp(rng.Uniform(), .125f, .875f), Lerp(rng.Uniform(), .1f, .9f), Lerp(rng.Uniform(), 1 / 12.f, 11 / 12.f));
        EXPECT_NEAR(g.Lookup(p), f(p.x, p.y, p.z), 1e-5f);
    }
    // At a face the missing outside neighbour is zero: half the nearest sample's value (pbrt-v4).
    const Point3f face(0, (2 + .5f) / ny, (3 + .5f) / nz);
    EXPECT_NEAR(g.Lookup(face), 0.5f * f(.5f / nx, face.y, face.z), 1e-5f);
    EXPECT_EQ(g.Lookup(Point3f(-0.2f, 0.5f, 0.5f)), 0.f);
    // MaxValue bounds every reconstructed value in the box.
    const Bounds3f b{Point3f(0.3f, 0.1f, 0.6f), Point3f(0.55f, 0.4f, 0.9f)};
    float seen = 0;
    for (int i = 0; i < 2000; ++i)
        seen = std::max(seen, g.Lookup(Point3f(Lerp(rng.Uniform(), b.pMin.x, b.pMax.x), Lerp(rng.Uniform(), b.pMin.y, b.pMax.y),
                                               Lerp(rng.Uniform(), b.pMin.z, b.pMax.z))));
    EXPECT_GE(g.MaxValue(b), seen);
    EXPECT_LT(g.MaxValue(b), seen + 1.5f);  // and is not a vacuous bound
}

// A density grid with random values; majorant voxels from it as the grid media make them.
struct RandomGrid {
    SampledGrid<float> density;
    MajorantGrid majorants;
    explicit RandomGrid(const Bounds3f &box) : majorants(box, 16, 16, 16) {
        RNG rng(3);
        std::vector<float> v(9 * 7 * 11);
        for (float &x : v) x = rng.Uniform() < 0.3f ? 0.f : 5 * rng.Uniform();
        density = SampledGrid<float>(v, 9, 7, 11);
        for (int z = 0; z < 16; ++z)
            for (int y = 0; y < 16; ++y)
                for (int x = 0; x < 16; ++x) majorants.Set(x, y, z, density.MaxValue(majorants.VoxelBounds(x, y, z)));
    }
};

TEST(MajorantIterator, DdaSegmentsTileTheOverlapAndBoundTheDensityTheyCover) {
    const Bounds3f box{Point3f(-1, 0, 2), Point3f(3, 2, 3)};
    RandomGrid grid(box);
    RNG rng(11);
    int rays = 0, segments = 0;
    for (int i = 0; i < 300; ++i) {
        Point3f o(Lerp(rng.Uniform(), -3.f, 5.f), Lerp(rng.Uniform(), -2.f, 4.f), Lerp(rng.Uniform(), 0.f, 5.f));
        const Point3f target(Lerp(rng.Uniform(), -1.f, 3.f), Lerp(rng.Uniform(), 0.f, 2.f), Lerp(rng.Uniform(), 2.f, 3.f));
        if (i % 10 == 0) o.y = target.y;  // axis-parallel components take the DDA's zero-direction branch
        Vector3f d = target - o;
        d = Normalize(d) * 2.5f;   // not unit: t is in units of d
        const Ray ray(o, d);
        float t0, t1;
        if (!IntersectBounds(box, ray, 10, &t0, &t1)) continue;
        ++rays;
        MajorantIterator it(ray, t0, t1, &grid.majorants, SampledSpectrum(2.f));
        float t = t0;
        while (auto seg = it.Next()) {
            ++segments;
            EXPECT_NEAR(seg->tMin, t, 1e-4f);
            EXPECT_GE(seg->tMax, seg->tMin);
            for (int k = 0; k < 8; ++k) {
                const Point3f p = ray(Lerp((k + .5f) / 8, seg->tMin, seg->tMax));
                const Point3f u((p.x - box.pMin.x) / 4, (p.y - box.pMin.y) / 2, (p.z - box.pMin.z) / 1);
                EXPECT_GE(seg->sigma_maj[0] * (1 + 1e-4f) + 1e-5f, 2 * grid.density.Lookup(u)) << "ray " << i;
            }
            t = seg->tMax;
        }
        EXPECT_NEAR(t, t1, 1e-4f) << "ray " << i;
    }
    EXPECT_GT(rays, 250);
    EXPECT_GT(segments, 10 * rays);  // the walk crosses many voxels, it is not one big segment
}

TEST(MajorantIterator, SingleSegmentAndMisses) {
    auto it = MajorantIterator::Single(0.5f, 4, SampledSpectrum(3.f));
    auto seg = it.Next();
    ASSERT_TRUE(seg);
    EXPECT_EQ(seg->tMin, 0.5f);
    EXPECT_EQ(seg->tMax, 4.f);
    EXPECT_FALSE(it.Next());
    EXPECT_FALSE(MajorantIterator().Next());
    float t0, t1;
    EXPECT_FALSE(IntersectBounds(Bounds3f{Point3f(0, 0, 0), Point3f(1, 1, 1)}, Ray(Point3f(2, 2, 2), Vector3f(1, 0, 0)), 10, &t0, &t1));
}

// Delta tracking samples free-flight distances with density sigma_maj exp(-sigma_maj t): the
// collisions SampleT_maj reports in a homogeneous medium have mean 1 / sigma_t.
TEST(SampleTMaj, FreeFlightsAreExponentialWithTheMajorant) {
    SceneDescription desc;
    ParameterDictionary params(ParseParameterList("\"rgb sigma_a\" [ 0.5 0.5 0.5 ] \"rgb sigma_s\" [ 1.5 1.5 1.5 ]", "t"));
    Transform identity;
    std::string dir = ".";
    auto medium = CreateMedium("homogeneous", MediumCreateContext{params, FileLoc{}, identity, dir});
    const SampledWavelengths lambda = SampledWavelengths::RGB();
    RNG rng(5);
    double sum = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        Ray ray(Point3f(0, 0, 0), Vector3f(0, 0, 4), medium.get());  // |d| = 4: t comes back in units of d
        float tHit = -1;
        SampleT_maj(ray, Infinity, rng.Uniform(), rng, lambda, 0,
                    [&](const Point3f &p, const MediumProperties &mp, const SampledSpectrum &sigma_maj, const SampledSpectrum &) {
                        EXPECT_NEAR(sigma_maj[0], 2.f, 1e-6f);
                        EXPECT_NEAR(mp.sigma_s[1], 1.5f, 1e-6f);
                        tHit = p.z;  // render-space distance along the unit direction
                        return false;
                    });
        sum += tHit;
    }
    EXPECT_NEAR(sum / n, 0.5, 4 * 0.5 / std::sqrt(double(n)));  // mean 1/sigma_t, std 1/sigma_t
}

// Renders `text` in the RGB basis and returns the mean of the central 8x8 pixels.
RGB RenderRgbBasis(const std::string &text) {
    test::CaptureDiagnostics quiet;
    auto img = test::RenderSceneText(text, 2, 0, ".", true);
    EXPECT_EQ(img.stats.nonFiniteSamples, 0u);
    return img.Mean(4, 4, 12, 12);
}

const char kOrthoHead[] = R"(LookAt 0 0 5   0 0 0   0 1 0
Camera "orthographic" "float screenwindow" [ -0.04 0.04 -0.04 0.04 ]
Sampler "zsobol" "integer pixelsamples" 256
PixelFilter "box"
Film "rgb" "integer xresolution" 16 "integer yresolution" 16 "string filename" "m.exr"
)";

// A slab between interfaces (1.8 thick) in front of an emitter of radiance 1; `integrator`: its
// Integrator directive ("": none, pbrt-v4's default).
std::string SlabScene(const std::string &medium, const std::string &integrator = "Integrator \"volpath\"\n") {
    return std::string(kOrthoHead) + integrator + "WorldBegin\nMakeNamedMedium \"m\" " + medium + R"(
AttributeBegin
  Material "interface"
  MediumInterface "m" ""
  Shape "disk" "float height" 2 "float radius" 50
  MediumInterface "" "m"
  Shape "disk" "float height" 0.2 "float radius" 50
AttributeEnd
AttributeBegin
  Material "diffuse" "rgb reflectance" [ 0 0 0 ]
  AreaLightSource "diffuse" "rgb L" [ 1 1 1 ]
  Shape "disk" "float height" 0 "float radius" 50
AttributeEnd
)";
}

TEST(ChromaticMedia, EachChannelIsAttenuatedByItsOwnCoefficient) {
    // Homogeneous, thickness 1.8 between the interfaces: exp(-sigma_a 1.8) per channel.
    const RGB sa(0.2f, 0.7f, 1.5f);
    RGB m = RenderRgbBasis(SlabScene("\"string type\" \"homogeneous\" \"rgb sigma_a\" [ 0.2 0.7 1.5 ] \"rgb sigma_s\" [ 0 0 0 ]"));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(m[c], std::exp(-sa[c] * 1.8f), 0.02f) << c;
    // An rgbgrid of 3 x 3 x 3 equal voxels over the box [-.5, .5]^2 x [.5, 1.5]: constant about
    // the centre in x and y; along z the faces fade to half (cell-centred samples, zero outside),
    // so the optical depth is sigma_a (1 - 2 * 0.25 * (1/6)) = sigma_a 11/12.
    std::string absorption, scattering;
    for (int i = 0; i < 27; ++i) absorption += " 0.2 0.7 1.5", scattering += " 0 0 0";
    RGB g = RenderRgbBasis(SlabScene("\"string type\" \"rgbgrid\" \"integer nx\" 3 \"integer ny\" 3 \"integer nz\" 3 "
                                     "\"point3 p0\" [ -0.5 -0.5 0.5 ] \"point3 p1\" [ 0.5 0.5 1.5 ] \"rgb sigma_s\" [" +
                                     scattering + " ] \"rgb sigma_a\" [" + absorption + " ]"));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(g[c], std::exp(-sa[c] * 11.f / 12.f), 0.02f) << c;
}

TEST(ChromaticMedia, ScatteringConservesEnergyInEveryChannel) {
    // A furnace whose scattering differs by channel: distances are sampled by one channel's
    // majorant, the others are re-weighted (spectral MIS); every channel must still read 1.
    RGB m = RenderRgbBasis(std::string(kOrthoHead) + R"(Integrator "volpath" "integer maxdepth" 1000
WorldBegin
LightSource "infinite" "rgb L" [ 1 1 1 ]
MakeNamedMedium "fog" "string type" "homogeneous" "rgb sigma_a" [ 0 0 0 ] "rgb sigma_s" [ 0.3 2 6 ] "float g" -0.4
Material "interface"
MediumInterface "fog" ""
Shape "sphere" "float radius" 1
)");
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(m[c], 1.f, 0.02f) << c;
}

TEST(ChromaticMedia, AnEmittingMediumReachesItsEquilibriumInEveryChannel) {
    // L = Le wherever sigma_a > 0, whatever sigma_s: per channel, with chromatic sigma_a and
    // sigma_s so that the hero's free flights are the wrong length for the other channels.
    RGB m = RenderRgbBasis(R"(MakeNamedMedium "glow" "string type" "homogeneous" "rgb sigma_a" [ 0.2 0.5 1 ]
  "rgb sigma_s" [ 1.5 0.3 0.8 ] "rgb Le" [ 1 2 3 ]
MediumInterface "" "glow"
)" + std::string(kOrthoHead) + "Integrator \"volpath\" \"integer maxdepth\" 400\nWorldBegin\n");
    const RGB Le(1, 2, 3);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(m[c], Le[c], 0.04f * Le[c]) << c;
}

std::vector<std::string> SceneErrors(const std::string &body) {
    const std::string dir = test::TempDir("media-errors");
    test::WriteFile(dir + "/e.pbrt", std::string(kOrthoHead) + "WorldBegin\n" + body);
    test::CaptureDiagnostics quiet;
    return test::ErrorsOf([&] { test::RenderSceneFile(dir + "/e.pbrt"); });
}

bool Contains(const std::vector<std::string> &errors, const std::string &what) {
    for (const auto &e : errors)
        if (e.find(what) != std::string::npos) return true;
    return false;
}

TEST(MediaErrors, NameTheDirectiveAndTheParameter) {
    auto e = SceneErrors("MediumInterface \"fog\" \"\"\nShape \"sphere\"\n");
    EXPECT_TRUE(Contains(e, "e.pbrt:7:1: \"fog\": medium not defined")) << ::testing::PrintToString(e);
    e = SceneErrors("MakeNamedMedium \"a\" \"string type\" \"homogeneous\"\nMakeNamedMedium \"a\" \"string type\" \"homogeneous\"\n");
    EXPECT_TRUE(Contains(e, "e.pbrt:8:1: \"a\": named medium redefined")) << ::testing::PrintToString(e);
    e = SceneErrors("MakeNamedMedium \"a\" \"string type\" \"smoke\"\n");
    EXPECT_TRUE(Contains(e, "\"smoke\": medium type unknown (homogeneous, uniformgrid, rgbgrid")) << ::testing::PrintToString(e);
    e = SceneErrors("MakeNamedMedium \"a\" \"string type\" \"nanovdb\" \"string filename\" \"x.nvdb\"\n");
    EXPECT_TRUE(Contains(e, "x.nvdb: cannot open NanoVDB file")) << ::testing::PrintToString(e);
    e = SceneErrors("MakeNamedMedium \"a\" \"string type\" \"uniformgrid\" \"integer nx\" 2 \"float density\" [ 1 2 3 ]\n");
    EXPECT_TRUE(Contains(e, "\"density\": 3 values; expected nx*ny*nz = 2")) << ::testing::PrintToString(e);
    EXPECT_TRUE(Contains(e, "e.pbrt:7:")) << ::testing::PrintToString(e);
    e = SceneErrors("MakeNamedMedium \"a\" \"string type\" \"rgbgrid\" \"rgb Le\" [ 1 1 1 ] \"rgb sigma_s\" [ 1 1 1 ]\n");
    EXPECT_TRUE(Contains(e, "\"Le\" needs \"sigma_a\" values")) << ::testing::PrintToString(e);
    e = SceneErrors("MakeNamedMedium \"a\" \"string type\" \"homogeneous\" \"string preset\" \"Milk\"\n");
    EXPECT_TRUE(Contains(e, "\"Milk\": unknown measured medium (\"Apple\"")) << ::testing::PrintToString(e);
    e = SceneErrors("MakeNamedMedium \"a\" \"string type\" \"homogeneous\" \"float sigma\" 2\n");
    EXPECT_TRUE(Contains(e, "\"sigma\": unused parameter")) << ::testing::PrintToString(e);
}

TEST(MediaScenes, PathIgnoresMediaAndSaysSoWhileVolpathRendersThem) {
    const std::string absorber = "\"string type\" \"homogeneous\" \"rgb sigma_a\" [ 2 2 2 ] \"rgb sigma_s\" [ 0 0 0 ]";
    test::CaptureDiagnostics diagnostics;
    auto img = test::RenderSceneText(SlabScene(absorber, "Integrator \"path\"\n"), 2, 16, ".", true);
    EXPECT_NEAR(img.Mean(0, 0, 16, 16).g, 1.f, 1e-4f);  // straight through
    EXPECT_TRUE(Contains(diagnostics.lines, "participating media, which the \"path\" integrator ignores"))
        << ::testing::PrintToString(diagnostics.lines);
    // pbrt-v4's default integrator is volpath: no Integrator directive renders the medium.
    img = test::RenderSceneText(SlabScene(absorber, ""), 2, 64, ".", true);
    EXPECT_NEAR(img.Mean(0, 0, 16, 16).g, std::exp(-2 * 1.8f), 0.01f);
}

TEST(PerlinNoise, VanishesOnTheLatticeIsBoundedAndSmooth) {
    for (int x = -3; x <= 3; ++x)
        for (int y = 0; y <= 2; ++y) EXPECT_EQ(PerlinNoise(Point3f(float(x), float(y), 5.f)), 0.f);
    RNG rng(17);
    double sum = 0, sum2 = 0;
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
        const Point3f p(100 * rng.Uniform(), 100 * rng.Uniform(), 100 * rng.Uniform());
        const float v = PerlinNoise(p);
        EXPECT_LE(std::abs(v), 1.1f);
        sum += v, sum2 += v * v;
        // Continuous: a tiny step changes it by at most the largest gradient times the step.
        EXPECT_NEAR(PerlinNoise(p + Vector3f(1e-3f, 0, 0)), v, 0.01f);
    }
    EXPECT_NEAR(sum / n, 0, 0.01);
    EXPECT_GT(sum2 / n, 0.01);  // not constant
    // The gradient is the forward difference it claims to be, and matches a central difference.
    const Point3f p(3.3f, 1.7f, 8.2f);
    const Vector3f g = PerlinNoiseGradient(p);
    const float h = 1e-3f;
    EXPECT_NEAR(g.y, (PerlinNoise(p + Vector3f(0, h, 0)) - PerlinNoise(p - Vector3f(0, h, 0))) / (2 * h), 0.1f);
}

TEST(CloudMedium, DensityStaysUnderItsMajorantAndIsSolidAtTheBottom) {
    ParameterDictionary params(ParseParameterList("\"rgb sigma_a\" [ 0.5 0.5 0.5 ] \"rgb sigma_s\" [ 2 2 2 ] \"float density\" 3", "t"));
    Transform identity;
    std::string dir = ".";
    auto cloud = CreateMedium("cloud", MediumCreateContext{params, FileLoc{}, identity, dir});
    const SampledWavelengths lambda = SampledWavelengths::RGB();
    auto seg = cloud->SampleRay(Ray(Point3f(-1, 0.5f, 0.5f), Vector3f(1, 0, 0)), 10, lambda).Next();
    ASSERT_TRUE(seg);
    EXPECT_NEAR(seg->tMin, 1, 1e-5f);  // the box's faces
    EXPECT_NEAR(seg->tMax, 2, 1e-5f);
    RNG rng(2);
    int thin = 0;
    for (int i = 0; i < 5000; ++i) {
        const Point3f p(rng.Uniform(), rng.Uniform(), rng.Uniform());
        const MediumProperties mp = cloud->SamplePoint(p, lambda);
        EXPECT_LE(mp.sigma_a[0] + mp.sigma_s[0], seg->sigma_maj[0] + 1e-5f);
        thin += mp.sigma_s[0] < 1;
    }
    EXPECT_GT(thin, 100);  // it is a cloud, not a block
    // Towards the bottom the density is at least 2 (0.5 - y), whatever the noise.
    for (float x : {0.1f, 0.3f, 0.7f})
        EXPECT_GE(cloud->SamplePoint(Point3f(x, 0.01f, 0.6f), lambda).sigma_s[0], 2.f * 2 * (0.5f - 0.01f) - 1e-5f);
}

}  // namespace
}  // namespace bendrt
