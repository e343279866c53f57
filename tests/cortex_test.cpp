// The cortex model (thesis Ch. 5): the bank against its definition and an independent FFT of the
// sampled filters, learning against operators known to lie in the bank's span, the Edit against
// a hand-computed x + r(G − G_I)x, exactness on a BTF's eigen-textures, and bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <set>

#include "editops/cortex/cortex_learning.h"
#include "editops/cortex/cortex_operator_file.h"
#include "editops/fourier_basis.h"
#include "materials/btf/dfmf_btf.h"
#include "materials/btf/dome1_sampling.h"
#include "renderer/edits/edit_registry.h"
#include "renderer/edits/image_edit_data.h"
#include "renderer/scene/parser.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

using namespace test;
constexpr double kPi = std::numbers::pi;

std::vector<float> RandomTexture(int n, uint32_t seed) {
    // Smooth noise plus edges: a few random rectangles over low-pass noise, in [0, 1].
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0, 1);
    std::vector<float> t(size_t(n) * n);
    for (float &x : t) x = u(rng);
    ApplyRadialGain(t, n, n, [](double f) { return std::exp(-f * f / (2 * 0.08 * 0.08)); });
    for (int r = 0; r < 6; ++r) {
        int x0 = int(u(rng) * n), y0 = int(u(rng) * n), w = 4 + int(u(rng) * n / 3), h = 4 + int(u(rng) * n / 3);
        float v = 0.4f * (u(rng) - 0.5f);
        for (int y = y0; y < std::min(n, y0 + h); ++y)
            for (int x = x0; x < std::min(n, x0 + w); ++x) t[size_t(y) * n + x] += v;
    }
    return t;
}

TEST(GaborBank, SameSeedSameBankAndTheDocumentedParameters) {
    auto a = GaborBank::Create(), b = GaborBank::Create();
    ASSERT_EQ(a->Size(), 517);
    int total = 0;
    for (const auto &bin : a->Bins()) {
        EXPECT_GE(bin.count, 16);
        total += bin.count;
    }
    EXPECT_EQ(total, 517);
    std::set<int> orientations;
    for (int i = 0; i < a->Size(); ++i) {
        const GaborFilter &f = a->Filters()[i], &g = b->Filters()[i];
        EXPECT_EQ(f.frequency, g.frequency);
        EXPECT_EQ(f.phase, g.phase);
        const FrequencyBin &bin = a->Bins()[f.bin];
        EXPECT_GE(f.frequency, bin.lo);
        EXPECT_LE(f.frequency, bin.hi);
        EXPECT_GE(f.bandwidth, 0.8);
        EXPECT_LE(f.bandwidth, 3.0);
        // Eq. 5.5 and Ringach's relation.
        const double p = std::exp2(f.bandwidth);
        EXPECT_NEAR(f.sigmaU * 2 * kPi * f.frequency, std::sqrt(2 * std::log(2.0)) * (p + 1) / (p - 1), 1e-9);
        EXPECT_NEAR(f.sigmaV * f.frequency, RingachNy(f.sigmaU * f.frequency), 1e-12);
        const double i8 = f.orientation / (kPi / 8);
        EXPECT_NEAR(i8, std::round(i8), 1e-9);
        orientations.insert(int(std::round(i8)));
    }
    EXPECT_EQ(orientations.size(), 16u);
    // Orthogonal pairs: consecutive filters of a pair differ by π/2 only.
    const GaborFilter &f0 = a->Filters()[0], &f1 = a->Filters()[1];
    EXPECT_EQ(f0.frequency, f1.frequency);
    EXPECT_NEAR(std::abs(std::remainder(f1.orientation - f0.orientation, kPi)), kPi / 2, 1e-12);
    // Another seed draws another bank with the same bin counts.
    auto c = GaborBank::Create(7);
    EXPECT_NE(c->Filters()[3].frequency, a->Filters()[3].frequency);
    EXPECT_EQ(c->Bins()[5].count, a->Bins()[5].count);
    // Ringach's relation is monotone and passes through the conditional means.
    EXPECT_NEAR(RingachNy(0.40), 0.51, 1e-12);
    for (double x = 0.05; x < 1.0; x += 0.01) EXPECT_LE(RingachNy(x), RingachNy(x + 0.01));
}

// The analytic spectrum against FFTW's transform of Eq. 5.3 evaluated on the texel grid and
// summed over the periodic copies of the grid.
TEST(GaborBank, AnalyticSpectrumIsTheDftOfTheSampledPeriodicFilter) {
    auto bank = GaborBank::Create();
    const int n = 48;
    const double tpd = 44;  // the highest bins lie near Nyquist, the lowest filters wrap around the grid
    for (int i : {0, 150, 400, 480, 505}) {
        if (!bank->Resolvable(i, tpd)) continue;
        const GaborFilter &f = bank->Filters()[i];
        std::vector<float> g(size_t(n) * n, 0.f);
        const double su = f.sigmaU * tpd, sv = f.sigmaV * tpd, nu = f.frequency / tpd;
        const double c = std::cos(f.orientation), s = std::sin(f.orientation);
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                double sum = 0;
                for (int my = -6; my <= 6; ++my)
                    for (int mx = -6; mx <= 6; ++mx) {
                        double px = x + mx * n, py = y + my * n, u = px * c + py * s, v = -px * s + py * c;
                        sum += std::exp(-0.5 * (u * u / (su * su) + v * v / (sv * sv))) * std::cos(2 * kPi * nu * u + f.phase) /
                               (2 * kPi * su * sv);
                    }
                g[size_t(y) * n + x] = float(sum);
            }
        auto fft = HalfSpectrum(g, n, n);
        std::vector<std::complex<double>> analytic(fft.size());
        bank->Spectrum(i, n, n, tpd, analytic.data());
        double worst = 0;
        for (size_t k = 0; k < fft.size(); ++k) worst = std::max(worst, std::abs(std::complex<double>(fft[k]) - analytic[k]));
        EXPECT_LT(worst, 2e-5) << "filter " << i << " (" << f.frequency / tpd << " cycles/texel)";
    }
}

// An operator inside the bank's span is found again: E = Σ c Γ with known c.
TEST(CortexLearning, RecoversAnOperatorInTheBanksSpan) {
    auto bank = GaborBank::Create();
    const int n = 64;
    const double tpd = GaborBank::kRetinaTexelsPerDegree;
    std::mt19937 rng(11);
    std::normal_distribution<double> nd;
    std::vector<double> c(bank->Size(), 0.0);
    for (int i = 0; i < bank->Size(); i += 9) c[i] = nd(rng) * 0.05;
    auto e = CortexTransfer(*bank, c, n, n, tpd);
    for (CortexFit fit : {CortexFit::Svd, CortexFit::Pooled}) {
        CortexTrainingSet set;
        set.rows = set.cols = n;
        for (uint32_t s = 0; s < 4; ++s) {
            CortexPair p;
            p.source = RandomTexture(n, s);
            p.target = ApplyCortexTransfer(p.source, n, n, e);
            p.label = "random " + std::to_string(s);
            set.pairs.push_back(p);
        }
        CortexLearnOptions opt;
        opt.fit = fit;
        opt.ridge = 1e-12;
        CortexLearned learned = LearnCortexOperator(*bank, set, opt);
        EXPECT_LT(learned.residual, 2e-3);
        // On a held-out texture G T matches E T.
        auto held = RandomTexture(n, 99);
        auto want = ApplyCortexTransfer(held, n, n, e);
        auto got = ApplyCortexTransfer(held, n, n, CortexTransfer(*bank, learned.coefficients, n, n, tpd));
        double err = 0, norm = 0;
        for (size_t i = 0; i < want.size(); ++i) err += (want[i] - got[i]) * (want[i] - got[i]), norm += want[i] * want[i];
        EXPECT_LT(std::sqrt(err / norm), 5e-3) << (fit == CortexFit::Svd ? "svd" : "pooled");
    }
}

TEST(CortexLearning, BadTrainingSetsAreErrors) {
    auto bank = GaborBank::Create();
    CortexTrainingSet empty;
    empty.rows = empty.cols = 32;
    EXPECT_THROW(LearnCortexOperator(*bank, empty), std::invalid_argument);
    CortexTrainingSet mixed = empty;
    mixed.pairs.push_back({std::vector<float>(32 * 32, 0.5f), std::vector<float>(32 * 32, 0.5f), "a"});
    mixed.pairs.push_back({std::vector<float>(16 * 16, 0.5f), std::vector<float>(16 * 16, 0.5f), "b"});
    try {
        LearnCortexOperator(*bank, mixed);
        ADD_FAILURE();
    } catch (const std::invalid_argument &e) {
        EXPECT_NE(std::string(e.what()).find("\"b\""), std::string::npos) << e.what();
    }
    CortexTrainingSet nan = empty;
    nan.pairs.push_back({std::vector<float>(32 * 32, NAN), std::vector<float>(32 * 32, 0.5f), "n"});
    EXPECT_THROW(LearnCortexOperator(*bank, nan), std::invalid_argument);
}

const std::vector<double> &Identity() {
    static const auto c = ReadCortexOperatorFile(SourceDir() + "/scenes/cortex/identity.json").coefficients;
    return c;
}

std::string WriteOperator(const std::string &dir, const std::vector<double> &coefficients, const std::string &name = "op.json") {
    CortexOperatorFile f;
    f.operatorName = "test";
    f.coefficients = coefficients;
    f.identityCoefficients = Identity();
    std::string path = dir + "/" + name;
    WriteFile(path, CortexOperatorJson(f));
    return path;
}

std::vector<double> RandomOperator(uint32_t seed) {
    const auto &id = Identity();
    std::mt19937 rng(seed);
    std::normal_distribution<double> nd;
    std::vector<double> c = id;
    for (size_t i = 0; i < c.size(); i += 5) c[i] += 0.02 * nd(rng);
    return c;
}

// The Edit is x + r (G − G_I) x, computed here in double through the transfer functions.
TEST(CortexEdit, IsTheIdentityPlusTheScaledDifferenceOfTheOperators) {
    const std::string dir = TempDir("cortex_edit");
    auto bank = GaborBank::Create();
    const auto c = RandomOperator(3);
    const std::string op = WriteOperator(dir, c);
    const int n = 48;
    const float mm = 0.3f;  // not the operator's: it still acts at its own sampling
    const double tpd = GaborBank::kRetinaTexelsPerDegree;
    TextureStack img(n, n, mm);
    auto t = RandomTexture(n, 5);
    img.AddPlane("c0", t);
    for (double r : {0.0, 1.0, 2.5}) {
        auto params = ParseParameterList("\"string operator\" \"" + op + "\" \"float strength\" " + std::to_string(r) +
                                             " \"string range\" \"linear\"",
                                         "<test>");
        auto edited = EditMaterialData(ImageEditData(img), "cortex", params, FileLoc{}, {});
        const auto &out = static_cast<const ImageEditData &>(*edited.data).Stack().Plane(0);
        auto g = ApplyCortexTransfer(t, n, n, CortexTransfer(*bank, c, n, n, tpd));
        auto gi = ApplyCortexTransfer(t, n, n, CortexTransfer(*bank, Identity(), n, n, tpd));
        double worst = 0;
        for (size_t i = 0; i < t.size(); ++i) {
            double want = t[i] + r * (double(g[i]) - gi[i]);
            worst = std::max(worst, std::abs(out[i] - want));
            if (r == 0) {
                ASSERT_EQ(out[i], t[i]);
            }
        }
        EXPECT_LT(worst, 2e-5) << "strength " << r;
    }
}

// On a BTF's Y eigen-textures the edit equals the edit of every decoded ln(Y + eps) texture.
TEST(CortexEdit, OnEigenTexturesItIsTheEditOfEveryDecodedTexture) {
    const int n = 16;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1, 1);
    BtfFile b;
    b.views = b.lights = Dome1Directions();
    b.width = b.height = n;
    b.colorModel = 11;
    b.meta.ppmm = 5;
    for (int ch = 0; ch < 3; ++ch) {
        BtfFactors f;
        f.scalarSize = 4;
        f.k = ch == 0 ? 3 : 1;
        f.rows = 151 * 151;
        f.cols = n * n;
        f.S.assign(f.k, 1.f);
        for (uint32_t r = 0; r < f.rows * f.k; ++r) f.U.push_back((r % f.k == 0 ? (ch == 0 ? -1.f : 0.02f) : 0.f) + 0.3f * u(rng));
        for (uint32_t t = 0; t < f.cols * f.k; ++t) f.SxV.push_back(t % f.k == 0 ? 1.f : u(rng));
        b.channels.push_back(f);
    }
    DfmfBtf btf(std::move(b));
    const std::string dir = TempDir("cortex_btf");
    const std::string op = WriteOperator(dir, RandomOperator(9));
    auto params = ParseParameterList("\"string operator\" \"" + op + "\" \"float strength\" 1.5 \"string group\" \"Y\"", "<t>");
    auto edited = std::dynamic_pointer_cast<const DfmfBtf>(EditMaterialData(btf, "cortex", params, FileLoc{}, {}).data);
    ASSERT_TRUE(edited);
    for (auto [l, v] : {std::pair{0, 0}, {33, 90}, {150, 7}}) {
        TextureStack plane(n, n, btf.MmPerTexel());
        std::vector<float> d0(n * n);
        for (int t = 0; t < n * n; ++t) {
            float d[3];
            btf.Stored(l, v, t % n, t / n, d);
            d0[t] = d[0];
        }
        plane.AddPlane("Y", d0, PlaneEncoding::Log);
        auto p2 = ParseParameterList("\"string operator\" \"" + op + "\" \"float strength\" 1.5 \"string range\" \"log\"", "<t>");
        auto one = EditMaterialData(ImageEditData(plane), "cortex", p2, FileLoc{}, {});
        const auto &want = static_cast<const ImageEditData &>(*one.data).Stack().Plane(0);
        for (int t = 0; t < n * n; ++t) {
            float d[3];
            edited->Stored(l, v, t % n, t / n, d);
            ASSERT_NEAR(d[0], want[t], 1e-4 * (1 + std::abs(want[t]))) << "l " << l << " v " << v << " texel " << t;
        }
    }
}

TEST(CortexEdit, BadOperatorFilesAndParametersAreOneLineErrors) {
    const std::string dir = TempDir("cortex_bad");
    TextureStack img(16, 16, 0.f);
    img.AddPlane("c0", std::vector<float>(256, 0.5f));
    auto err = [&](const std::string &text) {
        auto e = ErrorsOf([&] {
            EditMaterialData(ImageEditData(img), "cortex", ParseParameterList(text, "s.pbrt"), FileLoc{}, {}, dir);
        });
        return e.empty() ? std::string() : e.front();
    };
    WriteFile(dir + "/notjson.json", "{ this is not json");
    WriteFile(dir + "/other.json", "{\"format\": \"something-else\"}");
    CortexOperatorFile f;
    f.coefficients.assign(517, 0.0);
    f.identityCoefficients.assign(517, 0.0);
    f.bankVersion = 0;
    WriteFile(dir + "/oldbank.json", CortexOperatorJson(f));
    f.bankVersion = GaborBank::kVersion;
    f.coefficients.resize(100);
    WriteFile(dir + "/short.json", CortexOperatorJson(f));
    f.coefficients.resize(517);
    f.identityCoefficients.clear();
    WriteFile(dir + "/noidentity.json", CortexOperatorJson(f));
    EXPECT_NE(err("\"float strength\" 1").find("\"operator\": required"), std::string::npos);
    EXPECT_NE(err("\"string operator\" \"missing.json\"").find("cannot open"), std::string::npos);
    EXPECT_NE(err("\"string operator\" \"notjson.json\"").find("not a cortex operator file"), std::string::npos);
    EXPECT_NE(err("\"string operator\" \"other.json\"").find("not a cortex operator file"), std::string::npos);
    EXPECT_NE(err("\"string operator\" \"oldbank.json\"").find("bank version 0"), std::string::npos);
    EXPECT_NE(err("\"string operator\" \"short.json\"").find("expected 517 numbers, found 100"), std::string::npos);
    EXPECT_NE(err("\"string operator\" \"noidentity.json\"").find("\"identity_coefficients\""), std::string::npos);
    const std::string good = WriteOperator(dir, RandomOperator(1), "good.json");
    EXPECT_NE(err("\"string operator\" \"good.json\" \"float strength\" 1e999").find("\"strength\""), std::string::npos);
    EXPECT_NE(err("\"string operator\" \"good.json\" \"float distance\" 57").find("\"distance\": unused"), std::string::npos);
    EXPECT_EQ(err("\"string operator\" \"good.json\""), "");
}

}  // namespace
}  // namespace bendrt
