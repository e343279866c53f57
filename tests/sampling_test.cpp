// Sampling warps and distributions: each pdf integrates to 1 and matches a histogram.
#include <gtest/gtest.h>

#include "core/distribution.h"
#include "core/rng.h"
#include "core/sampling.h"
#include "renderer/film/filter.h"
#include "renderer/samplers/sampler.h"
#include "tests/chi2.h"

namespace bendrt {
namespace {

using test::Chi2Test;
using test::DirectionSample;

constexpr int kWarpTests = 4;

TEST(Warps, UniformHemisphere) {
    auto r = Chi2Test([](float, Point2f u) { return std::optional(DirectionSample{SampleUniformHemisphere(u), UniformHemispherePDF()}); },
                      [](const Vector3f &w) { return w.z > 0 ? UniformHemispherePDF() : 0.f; }, 500000, kWarpTests);
    EXPECT_TRUE(r.passed) << r.message;
    EXPECT_NEAR(r.pdfIntegral, 1, 1e-3);
}

TEST(Warps, UniformSphere) {
    auto r = Chi2Test([](float, Point2f u) { return std::optional(DirectionSample{SampleUniformSphere(u), UniformSpherePDF()}); },
                      [](const Vector3f &) { return UniformSpherePDF(); }, 500000, kWarpTests);
    EXPECT_TRUE(r.passed) << r.message;
    EXPECT_NEAR(r.pdfIntegral, 1, 1e-3);
}

TEST(Warps, CosineHemisphere) {
    auto r = Chi2Test(
        [](float, Point2f u) {
            Vector3f w = SampleCosineHemisphere(u);
            return std::optional(DirectionSample{w, CosineHemispherePDF(w.z)});
        },
        [](const Vector3f &w) { return w.z > 0 ? CosineHemispherePDF(w.z) : 0.f; }, 500000, kWarpTests);
    EXPECT_TRUE(r.passed) << r.message;
    EXPECT_NEAR(r.pdfIntegral, 1, 1e-3);
}

TEST(Warps, UniformCone) {
    const float cosMax = std::cos(Radians(50));
    auto r = Chi2Test([&](float, Point2f u) { return std::optional(DirectionSample{SampleUniformCone(u, cosMax), UniformConePDF(cosMax)}); },
                      [&](const Vector3f &w) { return w.z >= cosMax ? UniformConePDF(cosMax) : 0.f; }, 500000, kWarpTests);
    EXPECT_TRUE(r.passed) << r.message;
    EXPECT_NEAR(r.pdfIntegral, 1, 5e-3);  // the cone's rim cuts through cells
}

// Chi-square of points in [0,1)^2 against a density, on an n x n grid.
double Grid2DPValue(const std::function<Point2f(Point2f)> &sample, const std::function<double(double, double)> &pdf,
                    int n = 16, int count = 400000, double *integral = nullptr) {
    std::vector<double> obs(n * n, 0), exp(n * n, 0);
    RNG rng(99);
    for (int i = 0; i < count; ++i) {
        Point2f p = sample({rng.Uniform(), rng.Uniform()});
        int x = std::clamp(int(p.x * n), 0, n - 1), y = std::clamp(int(p.y * n), 0, n - 1);
        obs[y * n + x] += 1;
    }
    double total = 0;
    const int sub = 64;  // midpoint rule: fine enough for cells cut by a discontinuity
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            double s = 0;
            for (int j = 0; j < sub; ++j)
                for (int i = 0; i < sub; ++i) s += pdf((x + (i + 0.5) / sub) / n, (y + (j + 0.5) / sub) / n);
            double cell = s / (sub * sub) / (n * n);
            exp[y * n + x] = cell * count;
            total += cell;
        }
    if (integral) *integral = total;
    double chsq = 0;
    int dof = -1;
    for (int i = 0; i < n * n; ++i)
        if (exp[i] > 5) {
            chsq += Sqr(obs[i] - exp[i]) / exp[i];
            ++dof;
        } else if (obs[i] > 0 && exp[i] == 0) {
            return 0;
        }
    return test::GammaQ(dof / 2.0, chsq / 2.0);
}

TEST(Warps, UniformTriangleIsUniformOverItsArea) {
    // The triangle (0,0) (1,0) (0,1) in barycentric form: pdf 2 inside, 0 outside.
    double integral;
    double p = Grid2DPValue(
        [](Point2f u) {
            float b[3];
            SampleUniformTriangle(u, b);
            return Point2f(b[1], b[2]);
        },
        [](double x, double y) { return x + y < 1 ? 2.0 : 0.0; }, 16, 400000, &integral);
    EXPECT_GT(p, 1e-3);
    EXPECT_NEAR(integral, 1, 1e-2);
}

TEST(Warps, TentMatchesItsDensity) {
    const float r = 2;
    RNG rng(5);
    std::vector<int> h(20, 0);
    const int n = 200000;
    for (int i = 0; i < n; ++i) {
        float x = SampleTent(rng.Uniform(), r);
        ASSERT_GE(x, -r);
        ASSERT_LE(x, r);
        h[std::min(int((x + r) / (2 * r) * 20), 19)]++;
    }
    double chsq = 0;
    for (int i = 0; i < 20; ++i) {
        double a = -r + 2 * r * i / 20, b = a + 2 * r / 20;
        auto cdf = [&](double x) { return x < 0 ? Sqr(x + r) / (2 * r * r) : 1 - Sqr(r - x) / (2 * r * r); };
        double e = (cdf(b) - cdf(a)) * n;
        chsq += Sqr(h[i] - e) / e;
    }
    EXPECT_GT(test::GammaQ(19 / 2.0, chsq / 2.0), 1e-3);
}

TEST(Distributions, PiecewiseConstant1DSamplesItsFunction) {
    std::vector<float> f = {1, 0, 3, 0.5f, 2, 0, 0, 7};
    PiecewiseConstant1D d(f);
    EXPECT_NEAR(d.Integral(), (1 + 3 + 0.5 + 2 + 7) / 8.0, 1e-6);
    float sum = 0;
    for (int i = 0; i < 8; ++i) sum += d.DiscretePMF(i);
    EXPECT_NEAR(sum, 1, 1e-6);
    RNG rng(1);
    std::vector<int> h(8, 0);
    for (int i = 0; i < 100000; ++i) {
        float pdf;
        int off;
        float x = d.Sample(rng.Uniform(), &pdf, &off);
        ASSERT_EQ(int(x * 8), off);
        ASSERT_NEAR(pdf, d.PDF(x), 1e-5);
        ASSERT_GT(pdf, 0);  // never lands in a zero cell
        h[off]++;
    }
    double chsq = 0;
    int dof = -1;
    for (int i = 0; i < 8; ++i)
        if (f[i] > 0) {
            double e = d.DiscretePMF(i) * 100000;
            chsq += Sqr(h[i] - e) / e;
            ++dof;
        } else {
            EXPECT_EQ(h[i], 0);
        }
    EXPECT_GT(test::GammaQ(dof / 2.0, chsq / 2.0), 1e-3);
}

// The inversion against one done in double precision here, at every table size from 1 to 70
// (the bisection's odd and even halvings) with zero cells among the others: the sample is
// the inverse CDF at u, so it rises with u and never lands in a zero cell.
TEST(Distributions, PiecewiseConstant1DInvertsItsCdfAtEverySize) {
    RNG rng(3);
    for (int n = 1; n <= 70; ++n) {
        std::vector<float> f(static_cast<size_t>(n));
        for (float &v : f) v = rng.Uniform() < 0.3f ? 0.f : rng.Uniform();
        f[size_t(rng.Uniform() * n)] = 1;
        std::vector<double> cdf(size_t(n) + 1, 0.0);
        for (int i = 0; i < n; ++i) cdf[size_t(i) + 1] = cdf[size_t(i)] + f[size_t(i)];
        PiecewiseConstant1D d(f);
        float last = 0;
        for (int k = 0; k <= 4096; ++k) {
            const float u = std::min(k / 4096.f, OneMinusEpsilon);
            int off;
            const float x = d.Sample(u, nullptr, &off);
            ASSERT_GT(f[size_t(off)], 0) << "n " << n << " u " << u;
            ASSERT_GE(x, last) << "n " << n << " u " << u;
            last = x;
            const double target = u * cdf[size_t(n)];
            int cell = 0;
            while (cell < n - 1 && (cdf[size_t(cell) + 1] <= target || f[size_t(cell)] == 0)) ++cell;
            const double want = (cell + (target - cdf[size_t(cell)]) / f[size_t(cell)]) / n;
            ASSERT_NEAR(x, want, 2e-5) << "n " << n << " u " << u;
        }
    }
}

TEST(Distributions, PiecewiseConstant2DMatchesHistogramAndIntegratesToOne) {
    const int nu = 12, nv = 7;
    std::vector<float> f(nu * nv);
    for (int v = 0; v < nv; ++v)
        for (int u = 0; u < nu; ++u) f[v * nu + u] = (u * 7 + v * 3) % 5 + (u == 3 ? 10.f : 0.f);
    PiecewiseConstant2D d(f, nu, nv);
    double integral;
    double p = Grid2DPValue([&](Point2f u) { return d.Sample(u); },
                            [&](double x, double y) { return d.PDF(Point2f(float(x), float(y))); }, 24, 400000, &integral);
    EXPECT_GT(p, 1e-3);
    EXPECT_NEAR(integral, 1, 1e-3);
    RNG rng(3);
    for (int i = 0; i < 1000; ++i) {
        float pdf;
        Point2f s = d.Sample({rng.Uniform(), rng.Uniform()}, &pdf);
        ASSERT_NEAR(pdf, d.PDF(s), 1e-3f * pdf);
    }
}

TEST(Samplers, DeterministicAndStratified) {
    Point2i res{64, 64};
    for (auto make : {+[] { return std::unique_ptr<Sampler>(new IndependentSampler(16, 3)); },
                      +[] { return std::unique_ptr<Sampler>(new StratifiedSampler(4, 4, true, 3)); },
                      +[] { return std::unique_ptr<Sampler>(new ZSobolSampler(16, Point2i{64, 64}, 3)); }}) {
        auto a = make(), b = make();
        SCOPED_TRACE(a->ToString());
        // Same (pixel, index, dimension) -> the same values, whatever was drawn before.
        b->StartPixelSample({5, 7}, 2);
        b->Get2D();
        a->StartPixelSample({5, 7}, 3);
        b->StartPixelSample({5, 7}, 3);
        for (int d = 0; d < 6; ++d) ASSERT_EQ(a->Get1D(), b->Get1D());
        // Stratification of the first 2D dimension over a pixel's 16 samples (not for independent).
        if (a->ToString().rfind("independent", 0) == 0) continue;
        std::vector<int> cells(16, 0);
        for (int i = 0; i < 16; ++i) {
            a->StartPixelSample({9, 1}, i);
            Point2f p = a->Get2D();
            cells[int(p.y * 4) * 4 + int(p.x * 4)]++;
        }
        for (int c : cells) EXPECT_EQ(c, 1);
    }
    (void)res;
}

TEST(Samplers, ZSobolIsUniformOverManyPixels) {
    ZSobolSampler s(4, {32, 32}, 0);
    double sum = 0, sum2 = 0;
    int n = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = 0; x < 32; ++x)
            for (int i = 0; i < 4; ++i) {
                s.StartPixelSample({x, y}, i, 0);
                for (int d = 0; d < 4; ++d) {
                    float v = s.Get1D();
                    ASSERT_GE(v, 0);
                    ASSERT_LT(v, 1);
                    sum += v;
                    sum2 += v * v;
                    ++n;
                }
            }
    EXPECT_NEAR(sum / n, 0.5, 0.01);
    EXPECT_NEAR(sum2 / n, 1.0 / 3, 0.01);
}

}  // namespace
}  // namespace bendrt

namespace bendrt {
namespace {

// Filter importance sampling: the weighted samples reproduce the filter (normalised), for
// positive filters and for those with negative lobes (mitchell, sinc).
TEST(Filters, WeightedSamplesReproduceTheFilter) {
    for (const char *name : {"box", "triangle", "gaussian", "mitchell", "sinc"}) {
        ParameterDictionary none;
        auto f = CreateFilter(name, none, FileLoc{});
        Vector2f r = f->Radius();
        // Histogram of weights over an 8 x 8 grid against the filter integrated per cell.
        const int n = 8, count = 400000;
        std::vector<double> h(n * n, 0), e(n * n, 0);
        RNG rng(3);
        double wsum = 0;
        for (int i = 0; i < count; ++i) {
            FilterSample s = f->Sample({rng.Uniform(), rng.Uniform()});
            ASSERT_LE(std::abs(s.p.x), r.x);
            ASSERT_LE(std::abs(s.p.y), r.y);
            int x = std::clamp(int((s.p.x + r.x) / (2 * r.x) * n), 0, n - 1);
            int y = std::clamp(int((s.p.y + r.y) / (2 * r.y) * n), 0, n - 1);
            h[y * n + x] += s.weight;
            wsum += s.weight;
        }
        double esum = 0;
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                double sum = 0;
                for (int j = 0; j < 16; ++j)
                    for (int i = 0; i < 16; ++i)
                        sum += f->Evaluate(Point2f(-r.x + 2 * r.x * (x + (i + 0.5f) / 16) / n,
                                                   -r.y + 2 * r.y * (y + (j + 0.5f) / 16) / n));
                e[y * n + x] = sum;
                esum += sum;
            }
        for (int i = 0; i < n * n; ++i)
            EXPECT_NEAR(h[i] / wsum, e[i] / esum, 0.01) << name << " cell " << i;
    }
}

}  // namespace
}  // namespace bendrt
