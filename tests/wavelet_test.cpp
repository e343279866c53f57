// Daubechies DWT: filter orthonormality and moments, perfect reconstruction, and agreement with
// PyWavelets' wavedec2 (goldens from tests/golden/make_wavelet_golden.py, python3-pywt).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>

#include "editops/daubechies_wavelet.h"
#include "core/rng.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

TEST(Daubechies, FiltersAreOrthonormalWithVanishingMoments) {
    for (int n = 1; n <= 6; ++n) {
        auto f = DaubechiesFilters::Db(n);
        const int L = f.Length();
        ASSERT_EQ(L, 2 * n);
        double sum = 0;
        for (double h : f.recLo) sum += h;
        EXPECT_NEAR(sum, std::sqrt(2.0), 1e-14) << "db" << n;
        for (int m = 0; 2 * m < L; ++m) {
            double lo = 0, cross = 0;
            for (int k = 0; k + 2 * m < L; ++k) {
                lo += f.decLo[k] * f.decLo[k + 2 * m];
                cross += f.decLo[k] * f.decHi[k + 2 * m];
            }
            EXPECT_NEAR(lo, m == 0 ? 1.0 : 0.0, 1e-14) << "db" << n << " shift " << m;
            EXPECT_NEAR(cross, 0.0, 1e-14);
        }
        for (int p = 0; p < n; ++p) {  // the high-pass filter kills polynomials of degree < n
            double moment = 0;
            for (int k = 0; k < L; ++k) moment += f.recHi[k] * std::pow(double(k), p);
            EXPECT_NEAR(moment, 0.0, 1e-9 * std::pow(L, p)) << "db" << n << " moment " << p;
        }
    }
    EXPECT_THROW(DaubechiesFilters::FromName("db7"), std::invalid_argument);
    EXPECT_THROW(ParseWaveletBoundary("zero"), std::invalid_argument);
}

// The filter banks run as AVX2 + FMA or portable kernels (picked at run time): every test that
// checks their results runs with both.
class DaubechiesKernels : public ::testing::TestWithParam<bool> {
  protected:
    void SetUp() override { ForcePortableWaveletKernels(GetParam()); }
    void TearDown() override { ForcePortableWaveletKernels(false); }
};
INSTANTIATE_TEST_SUITE_P(Kernels, DaubechiesKernels, ::testing::Values(false, true),
                         [](const auto &info) { return info.param ? "portable" : "native"; });

TEST_P(DaubechiesKernels, PerfectReconstructionForEveryWaveletModeAndSize) {
    RNG rng(3);
    for (auto [rows, cols] : {std::pair{37, 23}, {64, 64}, {17, 40}})
        for (int n = 1; n <= 6; ++n)
            for (auto mode : {WaveletBoundary::Periodization, WaveletBoundary::Symmetric}) {
                std::vector<float> x(size_t(rows) * cols);
                for (float &v : x) v = rng.Uniform() * 2 - 1;
                auto f = DaubechiesFilters::Db(n);
                auto d = Wavedec2(x, rows, cols, f, mode, 3);
                auto y = Waverec2(d, f, mode);
                ASSERT_EQ(y.size(), x.size());
                for (size_t i = 0; i < x.size(); ++i)
                    ASSERT_NEAR(y[i], x[i], 2e-6f) << "db" << n << " " << rows << "x" << cols << " texel " << i;
            }
}

TEST_P(DaubechiesKernels, PeriodizationIsOrthonormalParseval) {
    RNG rng(5);
    std::vector<float> x(32 * 16);
    double e = 0;
    for (float &v : x) {
        v = rng.Uniform() - 0.5f;
        e += double(v) * v;
    }
    auto d = Wavedec2(x, 32, 16, DaubechiesFilters::Db(4), WaveletBoundary::Periodization, 3);
    double ec = 0;
    for (float v : d.approx) ec += double(v) * v;
    for (const auto &det : d.details)
        for (const auto *band : {&det.H, &det.V, &det.D})
            for (float v : *band) ec += double(v) * v;
    EXPECT_NEAR(ec, e, 1e-4 * e);
}

TEST_P(DaubechiesKernels, MatchesPyWaveletsWavedec2AndWaverec2) {
    std::ifstream in(test::SourceDir() + "/tests/golden/wavelet_golden.json");
    ASSERT_TRUE(in);
    auto j = nlohmann::json::parse(in);
    int n = 0;
    for (const auto &c : j["cases"]) {
        const auto &input = j["inputs"][c["input"].get<std::string>()];
        int rows = input["shape"][0], cols = input["shape"][1];
        std::vector<float> x = input["values"].get<std::vector<float>>();
        auto f = DaubechiesFilters::FromName(c["wavelet"]);
        auto mode = ParseWaveletBoundary(c["mode"]);
        std::ostringstream whatStream;  // (not operator+: GCC 12 warns falsely about it here)
        whatStream << c["wavelet"].get<std::string>() << " " << c["mode"].get<std::string>() << " "
                   << c["input"].get<std::string>();
        const std::string what = whatStream.str();
        auto d = Wavedec2(x, rows, cols, f, mode, c["levels"]);
        ASSERT_EQ(d.approxRows, c["approx_shape"][0].get<int>()) << what;
        ASSERT_EQ(d.approxCols, c["approx_shape"][1].get<int>()) << what;
        auto near = [&](const std::vector<float> &ours, const nlohmann::json &gold, const std::string &band) {
            auto g = gold.get<std::vector<double>>();
            ASSERT_EQ(ours.size(), g.size()) << what << " " << band;
            for (size_t i = 0; i < g.size(); ++i)
                ASSERT_NEAR(ours[i], g[i], 2e-5 * std::max(1.0, std::abs(g[i]))) << what << " " << band << " " << i;
        };
        near(d.approx, c["approx"], "approx");
        for (size_t l = 0; l < d.details.size(); ++l) {
            const auto &gl = c["details"][l];
            ASSERT_EQ(d.details[l].rows, gl["shape"][0].get<int>()) << what;
            near(d.details[l].H, gl["H"], "H" + std::to_string(l + 1));
            near(d.details[l].V, gl["V"], "V" + std::to_string(l + 1));
            near(d.details[l].D, gl["D"], "D" + std::to_string(l + 1));
        }
        // The inverse gives the input back, and edited coefficients what pywt's waverec2 gives.
        auto y = Waverec2(d, f, mode);
        for (size_t i = 0; i < x.size(); ++i) ASSERT_NEAR(y[i], x[i], 1e-5f) << what;
        for (auto *band : {&d.details[0].H, &d.details[0].V, &d.details[0].D})
            for (float &v : *band) v *= 0.5f;
        for (auto *band : {&d.details[1].H, &d.details[1].V, &d.details[1].D})
            for (float &v : *band) v *= 2.f;
        near(Waverec2(d, f, mode), c["edited"], "edited reconstruction");
        ++n;
    }
    EXPECT_EQ(n, 36);
}

}  // namespace
}  // namespace bendrt
