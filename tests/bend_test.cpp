// Appearance bending: identity at gain 1 (both bases, both ranges, grey and RGB), a band's waves
// scaled exactly by the gain (against the analytic output), wavelet octave gains, chroma-preserving RGB edits, masks, band resolution.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>

#include "editops/appearance_bending.h"
#include "editops/fourier_basis.h"
#include "core/rng.h"

namespace bendrt {
namespace {

TextureStack RandomStack(int rows, int cols, int planes, uint64_t seed, float mm = 0.1f) {
    TextureStack s(cols, rows, mm);
    RNG rng(seed);
    const char *names[3] = {"Rd.R", "Rd.G", "Rd.B"};
    for (int p = 0; p < planes; ++p) {
        std::vector<float> v(size_t(rows) * cols);
        for (float &x : v) x = 0.05f + 0.9f * rng.Uniform();
        s.AddPlane(planes == 1 ? "Y" : names[p], v);
    }
    return s;
}

std::vector<int> All(const TextureStack &s) {
    std::vector<int> r;
    for (int i = 0; i < s.NumPlanes(); ++i) r.push_back(i);
    return r;
}

TEST(Bend, GainOneIsTheIdentityForBothBasesRangesAndColour) {
    for (int planes : {1, 3})
        for (auto basis : {BendBasis::Fourier, BendBasis::Wavelet})
            for (auto range : {EditRange::Log, EditRange::Linear}) {
                TextureStack s = RandomStack(40, 56, planes, 9), before = s;
                BendSettings b;
                b.basis = basis;
                b.preset = "thicken";
                b.gain = 1;
                ApplyBend(s, All(s), b, {}, range);
                for (int p = 0; p < s.NumPlanes(); ++p)
                    for (size_t i = 0; i < s.PlaneSize(); ++i)
                        ASSERT_NEAR(s.Plane(p)[i], before.Plane(p)[i], 1e-6f * before.Plane(p)[i])
                            << planes << " planes, basis " << int(basis) << ", range " << int(range);
            }
}

// Three waves, at |nu| = 4/64, 12/64 and 24/64 cycles/texel; the band (0.15, 0.25) holds the
// middle one, well inside its transitions. Gain g must give exactly the same waves with the
// middle one's amplitude times g: the analytic output, independent of the production code.
TEST(Bend, FourierGainScalesExactlyTheWavesInTheBand) {
    const int rows = 64, cols = 64;
    auto waves = [&](double middle) {
        std::vector<float> v(size_t(rows) * cols);
        for (int y = 0; y < rows; ++y)
            for (int x = 0; x < cols; ++x)
                v[size_t(y) * cols + x] = float(std::cos(2 * M_PI * 4 * x / cols) + middle * std::cos(2 * M_PI * 12 * y / rows) +
                                                0.25 * std::cos(2 * M_PI * 24 * x / cols));
        return v;
    };
    for (double gain : {0.0, 0.5, 2.0, 3.0}) {
        TextureStack s(cols, rows, 0.f);
        s.AddPlane("Y", waves(0.5));
        BendSettings b;
        b.cyclesPerTexel = std::make_pair(0.15, 0.25);
        b.gain = gain;
        ApplyBend(s, {0}, b, {}, EditRange::Linear);
        const auto want = waves(0.5 * gain);
        double worst = 0;
        for (size_t i = 0; i < want.size(); ++i) worst = std::max(worst, double(std::abs(s.Plane(0)[i] - want[i])));
        EXPECT_LT(worst, 2e-6) << "gain " << gain;
    }
}

TEST(Bend, WaveletGainScalesExactlyTheSelectedOctaves) {
    TextureStack s = RandomStack(64, 64, 1, 4, 0.f), before = s;
    BendSettings b;
    b.basis = BendBasis::Wavelet;
    b.waveletOrder = 3;
    b.octaves = {2};
    b.gain = 0.5;
    ApplyBend(s, {0}, b, {}, EditRange::Linear);
    auto f = DaubechiesFilters::Db(3);
    auto d0 = Wavedec2(before.Plane(0), 64, 64, f, WaveletBoundary::Periodization, 3);
    auto d1 = Wavedec2(s.Plane(0), 64, 64, f, WaveletBoundary::Periodization, 3);
    // Horizontal, vertical and diagonal detail sub-bands of octave 2 scaled by k; the others kept.
    for (int j = 1; j <= 3; ++j) {
        const float k = j == 2 ? 0.5f : 1.f;
        const auto &a = d0.details[j - 1], &e = d1.details[j - 1];
        for (auto [before0, after] : {std::pair{&a.H, &e.H}, {&a.V, &e.V}, {&a.D, &e.D}}) {
            ASSERT_EQ(before0->size(), after->size());
            double energy = 0;
            for (size_t i = 0; i < before0->size(); ++i) {
                ASSERT_NEAR((*after)[i], k * (*before0)[i], 1e-5f) << "octave " << j;
                energy += (*before0)[i] * (*before0)[i];
            }
            EXPECT_GT(energy, 1e-3) << "octave " << j << ": a sub-band without content checks nothing";
        }
    }
    for (size_t i = 0; i < d0.approx.size(); ++i) ASSERT_NEAR(d1.approx[i], d0.approx[i], 1e-5f);
}

TEST(Bend, RgbEditsKeepTheChromaRatios) {
    TextureStack s = RandomStack(32, 32, 3, 2), before = s;
    BendSettings b;
    b.cyclesPerTexel = std::make_pair(0.05, 0.3);
    b.gain = 2;
    ApplyBend(s, {0, 1, 2}, b);
    double changed = 0;
    for (size_t i = 0; i < s.PlaneSize(); ++i) {
        auto Y = [&](const TextureStack &t) {
            return 0.299 * t.Plane(0)[i] + 0.587 * t.Plane(1)[i] + 0.114 * t.Plane(2)[i];
        };
        double y0 = Y(before), y1 = Y(s);
        changed += std::abs(y1 - y0);
        for (int c = 0; c < 3; ++c)
            ASSERT_NEAR((s.Plane(c)[i] + 1e-5) / (y1 + 1e-5), (before.Plane(c)[i] + 1e-5) / (y0 + 1e-5), 1e-4);
    }
    EXPECT_GT(changed / s.PlaneSize(), 0.01);  // the edit did something
}

TEST(Bend, MaskBlendsPerTexel) {
    TextureStack full = RandomStack(32, 32, 1, 6), masked = full, before = full;
    BendSettings b;
    b.cyclesPerTexel = std::make_pair(0.1, 0.5);
    b.gain = 0.3;
    std::vector<float> mask(full.PlaneSize());
    for (size_t i = 0; i < mask.size(); ++i) mask[i] = (i % 32) < 16 ? 1.f : 0.f;
    ApplyBend(full, {0}, b);
    ApplyBend(masked, {0}, b, mask);
    // (fractional alpha and the blend domain: masked_edit_test.cpp)
    for (size_t i = 0; i < mask.size(); ++i)
        ASSERT_FLOAT_EQ(masked.Plane(0)[i], mask[i] == 1 ? full.Plane(0)[i] : before.Plane(0)[i]);
}

TEST(Bend, BandResolutionAndItsErrors) {
    // Thesis Table 4.3 at 0.1445 mm/texel (256 texels = 37 mm): disjoint octave sets.
    std::vector<std::vector<int>> sets;
    for (const char *p : {"undulate", "thicken", "roughen"}) {
        BendSettings b;
        b.basis = BendBasis::Wavelet;
        b.preset = p;
        sets.push_back(ResolveBend(b, 256, 256, 0.1445f).octaves);
    }
    for (size_t a = 0; a < sets.size(); ++a)
        for (size_t c = a + 1; c < sets.size(); ++c)
            for (int j : sets[a]) EXPECT_EQ(std::count(sets[c].begin(), sets[c].end(), j), 0) << "shared octave " << j;
    EXPECT_EQ(OctavesForBand(0.1, 0.3, 8, OctaveRule::Cover), std::vector<int>({2}));
    EXPECT_EQ(OctavesForBand(0.0625, 0.5, 8, OctaveRule::Cover), std::vector<int>({1, 2, 3}));
    // Hold: 0.1 lies in octave 3 (1/16, 1/8], 0.3 in octave 1; 0.0625 = 2^-4 in octave 4.
    EXPECT_EQ(OctavesForBand(0.1, 0.3, 8, OctaveRule::Hold), std::vector<int>({1, 2, 3}));
    EXPECT_EQ(OctavesForBand(0.0625, 0.5, 8, OctaveRule::Hold), std::vector<int>({1, 2, 3, 4}));
    EXPECT_EQ(OctavesForBand(0.001, 0.002, 6, OctaveRule::Hold), std::vector<int>({6}));  // clamped to the plane
    auto err = [](BendSettings b, float mm = 0.1f) {
        try {
            ResolveBend(b, 64, 64, mm);
        } catch (const std::invalid_argument &e) {
            return std::string(e.what());
        }
        return std::string("(no error)");
    };
    BendSettings none;
    EXPECT_EQ(err(none).rfind("\"band\": no band given", 0), 0u);
    BendSettings two;
    two.preset = "roughen";
    two.cyclesPerTexel = std::make_pair(0.1, 0.2);
    EXPECT_EQ(err(two).rfind("\"band\": give exactly one", 0), 0u);
    BendSettings wide;
    wide.cyclesPerTexel = std::make_pair(0.1, 0.7);
    EXPECT_EQ(err(wide).rfind("\"cycles_per_texel\"", 0), 0u);
    BendSettings noMm;
    noMm.preset = "undulate";
    EXPECT_NE(err(noMm, 0).find("no mmPerTexel"), std::string::npos);
    BendSettings unknown;
    unknown.preset = "wobble";
    EXPECT_NE(err(unknown).find("unknown preset \"wobble\""), std::string::npos);
    BendSettings deep;
    deep.basis = BendBasis::Wavelet;
    deep.octaves = {9};
    EXPECT_NE(err(deep).find("\"octaves\": octave 9 outside 1..6"), std::string::npos);
    BendSettings fg;
    fg.basis = BendBasis::Wavelet;
    fg.preset = "sparkle";
    fg.fourierGain = 2;
    EXPECT_EQ(err(fg, 0.3f).rfind("\"fourier_gain\"", 0), 0u);
    BendSettings conv;
    conv.basis = BendBasis::Wavelet;
    conv.preset = "roughen";
    conv.fourierGain = 2;
    EXPECT_NEAR(ResolveBend(conv, 64, 64, 0.1f).gain, 1.31, 1e-12);  // W - 1 = 0.31 (F - 1)
}

// Thesis Table 4.2 (Sec. 4.2.1): 256^2 texels over 3.7 cm (0.1445 mm/texel), octaves numbered
// coarse-first from the (1, 2] cycles-per-image octave, i.e. bendrt's octave 8 - k. The thesis'
// rule (hold) gives its printed undulate row exactly; thicken and roughen by the same rule are 4
// and 5-6, where the table prints 4-5 and 5, sharing octave 5 against its own text. The earlier
// rule (cover) misses undulate's coarsest octave.
TEST(Bend, OctaveRulesAgainstTheThesisTable) {
    auto coarseFirst = [](const char *preset, OctaveRule rule) {
        BendSettings b;
        b.basis = BendBasis::Wavelet;
        b.preset = preset;
        b.octaveRule = rule;
        std::vector<int> k;
        for (int j : ResolveBend(b, 256, 256, 0.1445f).octaves) k.push_back(8 - j);
        std::sort(k.begin(), k.end());
        return k;
    };
    EXPECT_EQ(coarseFirst("undulate", OctaveRule::Hold), std::vector<int>({1, 2, 3}));  // Table 4.2: 1-3
    EXPECT_EQ(coarseFirst("thicken", OctaveRule::Hold), std::vector<int>({4}));         // printed: 4-5
    EXPECT_EQ(coarseFirst("roughen", OctaveRule::Hold), std::vector<int>({5, 6}));      // printed: 5
    EXPECT_EQ(coarseFirst("undulate", OctaveRule::Cover), std::vector<int>({2, 3}));
    EXPECT_EQ(coarseFirst("thicken", OctaveRule::Cover), std::vector<int>({4}));
    EXPECT_EQ(coarseFirst("roughen", OctaveRule::Cover), std::vector<int>({5, 6}));
    // Without the preset below it, thicken would start in undulate's octave 3 (6.93 cycles per
    // image lies in (4, 8]): the hold rule's shift to the next octave is what keeps them apart.
    EXPECT_EQ(OctavesForBand(0.1874 * 0.1445, 0.3503 * 0.1445, 8, OctaveRule::Hold), std::vector<int>({4, 5}));
    // Sparkle lies inside roughen's finest octave: it takes the next finer one alone.
    BendSettings sparkle;
    sparkle.basis = BendBasis::Wavelet;
    sparkle.preset = "sparkle";
    EXPECT_EQ(ResolveBend(sparkle, 256, 256, 0.1445f).octaves, std::vector<int>({1}));
    EXPECT_EQ(BendSettings().octaveRule, OctaveRule::Hold);  // the thesis' rule is the default
}

}  // namespace
}  // namespace bendrt
