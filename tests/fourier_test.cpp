// The Fourier basis: round trip, exact band removal on sums of sinusoids (Parseval), and
// real output for radial (symmetric) gains.
#include <gtest/gtest.h>

#include <cmath>

#include "editops/fourier_basis.h"
#include "core/rng.h"

namespace bendrt {
namespace {

// A sum of three sinusoids at known frequencies (cycles per texel) on an H x W grid.
std::vector<float> Sinusoids(int rows, int cols, double *energyLow, double *energyMid, double *energyHigh) {
    // (fx, fy, amplitude): bins (kx, ky) = (2, 1), (10, 6), (30, 20) on 64 x 48
    struct Wave { int kx, ky; double a; } waves[3] = {{2, 1, 1.0}, {10, 6, 0.5}, {30, 20, 0.25}};
    std::vector<float> x(size_t(rows) * cols, 0.f);
    for (int y = 0; y < rows; ++y)
        for (int xx = 0; xx < cols; ++xx)
            for (const auto &w : waves)
                x[size_t(y) * cols + xx] +=
                    float(w.a * std::cos(2 * M_PI * (double(w.kx) * xx / cols + double(w.ky) * y / rows) + 0.3));
    // A cosine of amplitude a has energy a^2/2 per sample.
    *energyLow = 0.5 * rows * cols * waves[0].a * waves[0].a;
    *energyMid = 0.5 * rows * cols * waves[1].a * waves[1].a;
    *energyHigh = 0.5 * rows * cols * waves[2].a * waves[2].a;
    return x;
}

// Gain 1 is a shortcut (an empty table: nothing is transformed, the plane is bit-identical) ...
TEST(Fourier, GainOneIsTheIdentityShortcut) {
    RNG rng(1);
    std::vector<float> x(64 * 48), y;
    for (float &v : x) v = rng.Uniform() + 0.5f;
    y = x;
    EXPECT_TRUE(RadialGainTable(64, 48, [](double) { return 1.0; }).empty());
    ApplyRadialGain(y, 64, 48, [](double) { return 1.0; });
    EXPECT_EQ(y, x);
}

// ... so perfect reconstruction is tested through the transform itself: a constant gain k on
// every bin gives k x (FFTW forward, scale, inverse, normalisation), for k = 0 (x + IFFT(-F) = 0),
// 2 and 0.3, on even and odd sizes.
TEST(Fourier, ConstantGainsReconstructThroughTheTransform) {
    RNG rng(1);
    for (auto [r, c] : {std::pair{64, 48}, {37, 51}})
        for (double k : {0.0, 2.0, 0.3}) {
            std::vector<float> x(size_t(r) * c), y;
            for (float &v : x) v = rng.Uniform() + 0.5f;
            y = x;
            ASSERT_FALSE(RadialGainTable(r, c, [&](double) { return k; }).empty());
            ApplyRadialGain(y, r, c, [&](double) { return k; });
            for (size_t i = 0; i < x.size(); ++i) ASSERT_NEAR(y[i], k * x[i], 2e-6f * std::abs(x[i])) << r << "x" << c << " k " << k;
        }
}

TEST(Fourier, ZeroGainOnABandRemovesExactlyTheEnergyInside) {
    const int rows = 48, cols = 64;
    double eLow, eMid, eHigh;
    auto x = Sinusoids(rows, cols, &eLow, &eMid, &eHigh);
    double total = 0;
    for (float v : x) total += double(v) * v;
    EXPECT_NEAR(BandEnergy(x, rows, cols, -1, 1), total, 1e-3 * total);  // Parseval
    // The middle wave: |nu| = sqrt((10/64)^2 + (6/48)^2) = 0.2001.
    const double lo = 0.15, hi = 0.25;
    EXPECT_NEAR(BandEnergy(x, rows, cols, lo, hi), eMid, 1e-3 * eMid);
    ApplyRadialGain(x, rows, cols, [&](double nu) { return nu > lo && nu < hi ? 0.0 : 1.0; });
    double after = 0;
    for (float v : x) after += double(v) * v;
    EXPECT_NEAR(after, eLow + eHigh, 1e-3 * (eLow + eHigh));
    EXPECT_NEAR(BandEnergy(x, rows, cols, lo, hi), 0, 1e-6 * eMid);
    EXPECT_NEAR(BandEnergy(x, rows, cols, 0, lo), eLow, 1e-3 * eLow);
    EXPECT_NEAR(BandEnergy(x, rows, cols, hi, 1), eHigh, 1e-3 * eHigh);
}

TEST(Fourier, RadialGainScalesAWaveByExactlyK) {
    const int rows = 32, cols = 32;
    std::vector<float> x(size_t(rows) * cols), expect(x.size());
    for (int y = 0; y < rows; ++y)
        for (int c = 0; c < cols; ++c) {
            double v = std::sin(2 * M_PI * (3.0 * c / cols - 5.0 * y / rows));
            x[size_t(y) * cols + c] = float(1 + v);
            expect[size_t(y) * cols + c] = float(1 + 2.5 * v);  // the wave gains 2.5, the mean stays
        }
    ApplyRadialGain(x, rows, cols, [](double nu) { return nu > 0 ? 2.5 : 1.0; });
    for (size_t i = 0; i < x.size(); ++i) ASSERT_NEAR(x[i], expect[i], 1e-5f);
    EXPECT_NEAR(BinFrequency(0, 40, 48, 64), 24.0 / 64, 1e-12);  // kx' = kx - W above W/2
    EXPECT_NEAR(BinFrequency(30, 0, 48, 64), 18.0 / 48, 1e-12);
}

}  // namespace
}  // namespace bendrt
