// Exact masked edits, the same on every material: alpha blends in the edit's range domain.
// On a BTF, a masked edit of the Y eigen-textures equals the masked edit of every decoded
// ln(Y + eps) texture (decompression is linear and the blend is per texel); on an SVBRDF group,
// the masked result is R^-1(alpha R(edited) + (1 - alpha) R(original)) of the unmasked edit.
// Edits that would not be exact on factorised data are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "editops/appearance_bending.h"
#include "materials/btf/dfmf_btf.h"
#include "materials/btf/dome1_sampling.h"
#include "materials/svbrdf_maps.h"
#include "renderer/edits/edit_registry.h"
#include "renderer/scene/parser.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

constexpr int kSize = 16;

// Colour model 11 with 4 random Y components and 2 U, V components.
DfmfBtf RandomBtf() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1, 1);
    BtfFile b;
    b.views = b.lights = Dome1Directions();
    b.width = b.height = kSize;
    b.colorModel = 11;
    b.meta.ppmm = 10;
    const uint32_t rows = 151 * 151, cols = kSize * kSize;
    for (int c = 0; c < 3; ++c) {
        BtfFactors f;
        f.scalarSize = 4;
        f.k = c == 0 ? 4 : 2;
        f.rows = rows;
        f.cols = cols;
        f.S.assign(f.k, 1.f);
        for (uint32_t r = 0; r < rows * f.k; ++r) f.U.push_back((r % f.k == 0 ? (c == 0 ? -1.f : 0.02f) : 0.f) + 0.3f * u(rng));
        for (uint32_t t = 0; t < cols * f.k; ++t) f.SxV.push_back(t % f.k == 0 ? 1.f : u(rng));
        b.channels.push_back(f);
    }
    return DfmfBtf(std::move(b));
}

// A fractional alpha: a ramp across x times a bump in y, with exact 0 and 1 regions.
std::vector<float> FractionalMask() {
    std::vector<float> m(kSize * kSize);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x)
            m[y * kSize + x] = std::clamp((x - 3) / 9.f, 0.f, 1.f) * float(0.5 + 0.5 * std::cos(2 * M_PI * y / kSize));
    return m;
}

ParameterDictionary Params(const std::string &text) { return ParseParameterList(text, "<test>"); }

TEST(MaskedEdit, BtfEigenTexturesEqualTheMaskedEditOfEveryDecodedLogTexture) {
    DfmfBtf btf = RandomBtf();
    const auto mask = FractionalMask();
    for (const char *basis : {"fourier", "wavelet"}) {
        std::string text = std::string("\"string basis\" \"") + basis +
                           "\" \"float cycles_per_texel\" [0.1 0.3] \"float gain\" 1.8 \"string group\" \"Y\"";
        auto edited = std::dynamic_pointer_cast<const DfmfBtf>(EditMaterialData(btf, "bend", Params(text), FileLoc{}, mask).data);
        ASSERT_TRUE(edited);
        for (auto [l, v] : {std::pair{0, 0}, {17, 40}, {120, 3}, {150, 150}}) {
            // The decoded ln(Y + eps) texture, bent unmasked as a plane of its own ...
            std::vector<float> d0(kSize * kSize);
            for (int t = 0; t < kSize * kSize; ++t) {
                float d[3];
                btf.Stored(l, v, t % kSize, t / kSize, d);
                d0[t] = d[0];
            }
            TextureStack plane(kSize, kSize, btf.MmPerTexel());
            plane.AddPlane("Y", d0, PlaneEncoding::Log);
            BendSettings s;
            s.basis = std::string(basis) == "wavelet" ? BendBasis::Wavelet : BendBasis::Fourier;
            s.cyclesPerTexel = std::make_pair(0.1, 0.3);
            s.gain = 1.8;
            ApplyBend(plane, {0}, s);
            // ... and blended here by hand in the log domain.
            for (int t = 0; t < kSize * kSize; ++t) {
                const double want = mask[t] * plane.Plane(0)[t] + (1 - mask[t]) * d0[t];
                float d[3];
                edited->Stored(l, v, t % kSize, t / kSize, d);
                ASSERT_NEAR(d[0], want, 1e-5 * (1 + std::abs(want))) << basis << " l " << l << " v " << v << " texel " << t;
            }
        }
        // Chroma untouched.
        float a[3], b[3];
        btf.Stored(5, 9, 3, 4, a);
        edited->Stored(5, 9, 3, 4, b);
        EXPECT_EQ(a[1], b[1]);
        EXPECT_EQ(a[2], b[2]);
    }
}

TEST(MaskedEdit, SvbrdfGroupsBlendInTheRangeDomain) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(0, 1);
    TextureStack st(kSize, kSize, 0.1f);
    auto plane = [&](float lo, float hi) {
        std::vector<float> p(kSize * kSize);
        for (float &x : p) x = lo + (hi - lo) * u(rng);
        return p;
    };
    for (const char *c : {"Rd.R", "Rd.G", "Rd.B"}) st.AddPlane(c, plane(0.1f, 0.25f));
    for (const char *c : {"Rs.R", "Rs.G", "Rs.B"}) st.AddPlane(c, plane(0.02f, 0.1f));
    st.AddPlane("nu", plane(5, 50));
    st.AddPlane("nv", plane(5, 50));
    SvbrdfMaps maps(st);
    const auto mask = FractionalMask();
    const double eps = 1e-5;
    for (const char *group : {"Rd", "nu"}) {
        for (const char *range : {"log", "linear"}) {
            std::string text = std::string("\"float cycles_per_texel\" [0.15 0.5] \"float gain\" 1.1 \"string group\" \"") +
                               group + "\" \"string range\" \"" + range + "\"";
            auto full = EditMaterialData(maps, "bend", Params(text), FileLoc{}, {});
            auto masked = EditMaterialData(maps, "bend", Params(text), FileLoc{}, mask);
            ASSERT_TRUE(full.warning.empty()) << full.warning;  // no clamping: the blend is all there is
            const auto &E = static_cast<const SvbrdfMaps &>(*full.data).Stack();
            const auto &M = static_cast<const SvbrdfMaps &>(*masked.data).Stack();
            const bool log = std::string(range) == "log";
            auto R = [&](double x) { return log ? std::log(x + eps) : x; };
            auto Rinv = [&](double x) { return log ? std::exp(x) - eps : x; };
            for (int t = 0; t < kSize * kSize; ++t) {
                if (std::string(group) == "nu") {
                    const int p = st.FindPlane("nu");
                    double want = Rinv(mask[t] * R(E.Plane(p)[t]) + (1 - mask[t]) * R(st.Plane(p)[t]));
                    ASSERT_NEAR(M.Plane(p)[t], want, 1e-4 * want) << range << " texel " << t;
                    continue;
                }
                auto Y = [&](const TextureStack &s) {
                    return 0.299 * s.Plane(0)[t] + 0.587 * s.Plane(1)[t] + 0.114 * s.Plane(2)[t];
                };
                double y = Rinv(mask[t] * R(Y(E)) + (1 - mask[t]) * R(Y(st)));
                double scale = (y + eps) / (Y(st) + eps);  // chroma kept
                for (int c = 0; c < 3; ++c)
                    ASSERT_NEAR(M.Plane(c)[t], scale * (st.Plane(c)[t] + eps) - eps, 2e-6) << range << " texel " << t;
            }
            // Where alpha is 0 the maps are untouched (bit for bit); where it is 1 they are the unmasked edit.
            const int p = st.Group(group)[0];
            EXPECT_EQ(M.Plane(p)[0], st.Plane(p)[0]);
            const int one = 15;  // x = 15, y = 0: alpha 1
            ASSERT_EQ(mask[one], 1.f);
            EXPECT_NEAR(M.Plane(p)[one], E.Plane(p)[one], 1e-5 * std::abs(E.Plane(p)[one]));
        }
    }
}

TEST(MaskedEdit, EditsThatWouldNotBeExactOnFactorisedDataAreRefused) {
    DfmfBtf btf = RandomBtf();
    auto errors = [&](const std::string &text) {
        return test::ErrorsOf([&] { EditMaterialData(btf, "bend", Params(text), FileLoc{}, {}); });
    };
    // Y is stored as ln(Y + eps): a linear-range edit is not linear in it.
    auto e = errors("\"float cycles_per_texel\" [0.1 0.3] \"float gain\" 2 \"string range\" \"linear\"");
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0].rfind("<test>:1:51: \"range\": \"linear\" does not match how \"Y.0\" is stored", 0), 0u) << e[0];
    e = errors("\"float cycles_per_texel\" [0.1 0.3] \"string group\" \"U\" \"string range\" \"log\"");
    ASSERT_EQ(e.size(), 1u);
    EXPECT_NE(e[0].find("\"range\": \"log\" does not match how \"U.0\" is stored (linear)"), std::string::npos) << e[0];
    // A non-linear operator (here: squaring) is refused on components, allowed on an image.
    static const EditOperator kSquare = {
        "square", "### edit `square`\n", false, [](const EditParams &) -> std::shared_ptr<const EditOpSettings> {
            return std::make_shared<EditOpSettings>();
        },
        [](EditPlanes &p, const EditOpSettings &) {
            for (auto &pl : p.planes)
                for (float &x : pl) x = x * x;
        },
        [](const EditOpSettings &, int, int, float) { return std::string(); }};
    TextureStack eig = btf.EditStack();
    EXPECT_THROW(ApplyEdit(kSquare, EditOpSettings{}, eig, eig.Group("Y"), EditMode::Components, EditRange::Log),
                 std::invalid_argument);
    TextureStack img(2, 1);
    img.AddPlane("v", {2.f, 3.f});
    ApplyEdit(kSquare, EditOpSettings{}, img, {0}, EditMode::Image, EditRange::Linear);
    EXPECT_EQ(img.Plane(0)[0], 4.f);
    EXPECT_EQ(img.Plane(0)[1], 9.f);
}

// Chroma ratios amplified far enough decode to negative RGB, which the decode clamps: the edit
// says how many (against how many before), as the SVBRDF's clamp count does.
TEST(MaskedEdit, BtfEditsCountTheDecodedValuesTheyPushBelowZero) {
    DfmfBtf btf = RandomBtf();
    auto quiet = EditMaterialData(btf, "bend", Params("\"float cycles_per_texel\" [0.1 0.5] \"float gain\" 1 "
                                                      "\"string group\" \"U\""),
                                  FileLoc{}, {});
    EXPECT_TRUE(quiet.warning.empty()) << quiet.warning;
    auto loud = EditMaterialData(btf, "bend", Params("\"float cycles_per_texel\" [0.02 0.5] \"float gain\" 200 "
                                                     "\"string group\" \"U\""),
                                 FileLoc{}, {});
    EXPECT_NE(loud.warning.find("decoded values"), std::string::npos) << loud.warning;
    EXPECT_NE(loud.warning.find("negative after the edit"), std::string::npos) << loud.warning;
}

// The count (one Eigen product per channel over a texel subset) against a brute-force count
// through Stored() and the decode, on all triples and on the subsample.
TEST(MaskedEdit, NegativeDecodedCountMatchesABruteForceCount) {
    auto edited = std::dynamic_pointer_cast<const DfmfBtf>(
        EditMaterialData(RandomBtf(), "bend", Params("\"float cycles_per_texel\" [0.02 0.5] \"float gain\" 50 \"string group\" \"U\""),
                         FileLoc{}, {})
            .data);
    ASSERT_TRUE(edited);
    const size_t pairs = size_t(edited->NumLights()) * edited->NumViews(), texels = kSize * kSize;
    for (size_t samples : {pairs * texels, size_t(1) << 16}) {
        size_t stride = std::max<size_t>(1, texels * pairs / samples);
        if (stride > 1 && stride % 2 == 0) ++stride;
        size_t brute = 0, seen = 0;
        for (size_t p = 0; p < pairs; ++p)
            for (size_t t = 0; t < texels; t += stride) {
                float d[3];
                edited->Stored(int(p % edited->NumLights()), int(p / edited->NumLights()), int(t % kSize), int(t / kSize), d);
                // Colour model 11 decode, unclamped, as DfmfBtf does.
                const float Y = std::exp(d[0]) - 1e-5f, U = d[1] * (Y + 1e-5f), V = d[2] * (Y + 1e-5f);
                const float rgb[3] = {Y + 1.13983f * V, Y - 0.39465f * U - 0.58060f * V, Y + 2.03211f * U};
                for (float c : rgb) brute += c < 0;
                seen += 3;
            }
        size_t examined = 0;
        const size_t count = edited->CountNegativeDecoded(samples, &examined);
        EXPECT_EQ(examined, seen) << samples;
        EXPECT_GT(count, 0u);
        EXPECT_NEAR(double(count), double(brute), 1e-3 * double(seen)) << samples;
    }
}

// The edit's warning reuses the decoded samples of the channels the edit left alone (here Y
// and V) for its after-count: the figures it prints equal fresh counts of both BTFs.
TEST(MaskedEdit, TheEditWarningsCountsEqualFreshCounts) {
    const DfmfBtf original = RandomBtf();
    auto result = EditMaterialData(original, "bend",
                                   Params("\"float cycles_per_texel\" [0.02 0.5] \"float gain\" 50 \"string group\" \"U\""),
                                   FileLoc{}, {});
    auto edited = std::dynamic_pointer_cast<const DfmfBtf>(result.data);
    ASSERT_TRUE(edited);
    size_t after = 0, seen = 0, before = 0;
    ASSERT_EQ(std::sscanf(result.warning.c_str(), "%zu of %zu", &after, &seen), 2) << result.warning;
    const size_t beforeAt = result.warning.find(" before)");
    ASSERT_NE(beforeAt, std::string::npos) << result.warning;
    const size_t semicolon = result.warning.rfind("; ", beforeAt);
    before = std::stoul(result.warning.substr(semicolon + 2));
    size_t examined = 0;
    EXPECT_EQ(edited->CountNegativeDecoded(size_t(1) << 21, &examined), after);
    EXPECT_EQ(examined, seen);
    EXPECT_EQ(original.CountNegativeDecoded(size_t(1) << 21, &examined), before);
    EXPECT_GT(after, before);
}

}  // namespace
}  // namespace bendrt
