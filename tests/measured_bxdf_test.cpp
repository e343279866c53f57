// The `measured` material (RGL tabulated BRDFs): the tensor-file reader's errors, the
// PiecewiseLinear2D warp against analytic integrals and against an independent bisection
// inversion (numpy), and MeasuredBxDF against the analytic GGX BRDF its test file was tabulated
// from (tests/golden/make_measured_bsdf.py). Sampling, pdf and energy are also covered by the
// shared harness in bsdf_test.cpp.
#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "materials/bxdfs/measured_bxdf.h"
#include "materials/measured/measured_brdf.h"
#include "materials/measured/tensor_file.h"
#include "core/rng.h"
#include "core/spectrum.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

std::string GoldenBsdf() { return test::SourceDir() + "/tests/golden/measured_ggx.bsdf"; }

nlohmann::json Golden() {
    std::ifstream in(test::SourceDir() + "/tests/golden/measured_ggx_golden.json");
    EXPECT_TRUE(in) << "tests/golden/measured_ggx_golden.json (made by tests/golden/make_measured_bsdf.py)";
    return nlohmann::json::parse(in);
}

RGB SpectrumRGB(const nlohmann::json &lambda, const nlohmann::json &values) {
    std::vector<float> pairs;
    for (size_t i = 0; i < lambda.size(); ++i) {
        pairs.push_back(lambda[i].get<float>());
        pairs.push_back(values[i].get<float>());
    }
    return SampledSpectrumToRGB(pairs);
}

Vector3f Vec(const nlohmann::json &a) { return Vector3f(a[0].get<float>(), a[1].get<float>(), a[2].get<float>()); }

// A minimal tensor-file writer for malformed inputs: (name, type code, shape, payload).
struct RawField {
    std::string name;
    uint8_t type;
    std::vector<uint64_t> shape;
    std::string payload;
};
std::string TensorBytes(const std::vector<RawField> &fields) {
    std::string head = std::string("tensor_file", 12);
    head += char(1);
    head += char(0);
    auto put = [](std::string &s, auto v) { s.append(reinterpret_cast<const char *>(&v), sizeof(v)); };
    put(head, uint32_t(fields.size()));
    size_t headerSize = head.size();
    for (const auto &f : fields) headerSize += 2 + f.name.size() + 2 + 1 + 8 + 8 * f.shape.size();
    uint64_t offset = headerSize;
    std::string payload;
    for (const auto &f : fields) {
        put(head, uint16_t(f.name.size()));
        head += f.name;
        put(head, uint16_t(f.shape.size()));
        put(head, f.type);
        put(head, offset);
        for (uint64_t s : f.shape) put(head, s);
        payload += f.payload;
        offset += f.payload.size();
    }
    return head + payload;
}
std::string Floats(std::vector<float> v) { return std::string(reinterpret_cast<const char *>(v.data()), v.size() * 4); }

std::vector<std::string> ReadErrors(const std::string &bytes) {
    std::string path = test::TempDir("measured") + "/bad.bsdf";
    test::WriteFile(path, bytes);
    auto e = test::ErrorsOf([&] { ReadMeasuredBrdf(path); });
    for (auto &m : e) {
        auto at = m.find(path);
        if (at != std::string::npos) m.replace(at, path.size(), "bad.bsdf");
    }
    return e;
}

std::string GoldenBytes() {
    return test::ReadFile(GoldenBsdf());
}

TEST(TensorFile, ReadsTheGoldenFilesFields) {
    TensorFile tf(GoldenBsdf());
    EXPECT_TRUE(tf.Has("spectra"));
    EXPECT_EQ(tf.Get("vndf").shape, (std::vector<uint64_t>{1, 10, 32, 32}));
    EXPECT_EQ(tf.Floats("wavelengths", 1), (std::vector<float>{400, 500, 600, 700}));
    auto brdf = ReadMeasuredBrdf(GoldenBsdf());
    EXPECT_TRUE(brdf->isotropic);
    EXPECT_NE(brdf->description.find("GGX alpha 0.35"), std::string::npos);
}

TEST(TensorFile, MalformedFilesAreErrorsNamingTheFileAndField) {
    EXPECT_EQ(ReadErrors("PLY\n"), (std::vector<std::string>{
                                       "bad.bsdf: not a tensor file (the RGL .bsdf format starts with \"tensor_file\")"}));
    std::string v2 = GoldenBytes();
    v2[12] = 2;
    EXPECT_EQ(ReadErrors(v2), (std::vector<std::string>{"bad.bsdf: tensor file version 2.0 unknown (1.0 expected)"}));
    EXPECT_EQ(ReadErrors(GoldenBytes().substr(0, 40)).at(0).rfind("bad.bsdf: truncated header at byte", 0), 0u);
    auto cut = ReadErrors(GoldenBytes().substr(0, 20000));
    ASSERT_EQ(cut.size(), 1u);
    EXPECT_NE(cut[0].find("runs past the end of the file (20000 bytes)"), std::string::npos) << cut[0];

    std::vector<RawField> ok = {{"theta_i", 10, {2}, Floats({0, 1})}, {"phi_i", 10, {1}, Floats({0})}};
    // Found by fuzzing: a field of zero elements (copying it passed a null pointer to memcpy).
    EXPECT_EQ(ReadErrors(TensorBytes({{"theta_i", 10, {0}, ""}, {"phi_i", 10, {1}, Floats({0})}})),
              (std::vector<std::string>{"bad.bsdf: field \"theta_i\" is empty"}));
    EXPECT_EQ(ReadErrors(TensorBytes(ok)).at(0).rfind("bad.bsdf: field \"ndf\" missing (the file has phi_i: float32[1], theta_i: float32[2])", 0), 0u);
    // Found by fuzzing: an anisotropic file whose azimuths span almost nothing (2 pi / span
    // overflowed an int).
    EXPECT_EQ(ReadErrors(TensorBytes({{"theta_i", 10, {2}, Floats({0, 1})}, {"phi_i", 10, {3}, Floats({0, 1e-30f, 2e-30f})}})),
              (std::vector<std::string>{"bad.bsdf: field \"phi_i\" spans 0.000000 rad; only full-circle (2 pi) files are supported"}));
    EXPECT_EQ(ReadErrors(TensorBytes({{"theta_i", 10, {2}, Floats({0, 1})}, {"phi_i", 10, {3}, Floats({0, 1, 3.14159f})}})),
              (std::vector<std::string>{"bad.bsdf: field \"phi_i\" spans 3.141590 rad; only full-circle (2 pi) files are supported"}));
    auto typed = ok;
    typed[0].type = 1;
    typed[0].payload = "ab";
    EXPECT_EQ(ReadErrors(TensorBytes(typed)), (std::vector<std::string>{"bad.bsdf: field \"theta_i\" is uint8, float32 expected"}));
    auto nan = ok;
    nan[0].payload = Floats({0, std::nanf("")});
    EXPECT_EQ(ReadErrors(TensorBytes(nan)), (std::vector<std::string>{"bad.bsdf: field \"theta_i\" has a non-finite value at element 1"}));
    auto unknownType = ok;
    unknownType[1].type = 17;
    EXPECT_EQ(ReadErrors(TensorBytes(unknownType)), (std::vector<std::string>{"bad.bsdf: field \"phi_i\" unknown element type 17"}));
    // A vndf whose slices disagree with theta_i's length.
    auto withGrids = ok;
    std::vector<float> grid(4, 1.f);
    withGrids.push_back({"ndf", 10, {2, 2}, Floats(grid)});
    withGrids.push_back({"sigma", 10, {2, 2}, Floats(grid)});
    withGrids.push_back({"vndf", 10, {1, 3, 2, 2}, Floats(std::vector<float>(12, 1.f))});
    withGrids.push_back({"luminance", 10, {1, 2, 2, 2}, Floats(std::vector<float>(8, 1.f))});
    EXPECT_EQ(ReadErrors(TensorBytes(withGrids)),
              (std::vector<std::string>{"bad.bsdf: field \"vndf\" has shape [1, 3, 2, 2], [1, 2, 2, 2] expected"}));
    auto unsorted = withGrids;
    unsorted[0].payload = Floats({1, 0});
    unsorted[4].shape = {1, 2, 2, 2};
    unsorted[4].payload = Floats(std::vector<float>(8, 1.f));
    EXPECT_EQ(ReadErrors(TensorBytes(unsorted)), (std::vector<std::string>{"bad.bsdf: field \"vndf\" parameter values must increase"}));
}

TEST(PiecewiseLinear2D, OnePatchMatchesTheBilinearIntegrals) {
    // Density proportional to the bilinear interpolant of (v00 v10 / v01 v11): the mass in
    // [0, 1/2]^2 is (9 v00 + 3 v10 + 3 v01 + v11) / 64 over the total (v00 + v10 + v01 + v11) / 4.
    const float v[4] = {1, 3, 2, 8};
    PiecewiseLinear2D w(v, 2, 2);
    double expected = (9 * 1 + 3 * 3 + 3 * 2 + 8) / 64.0 / ((1 + 3 + 2 + 8) / 4.0);
    int inside = 0;
    const int n = 1000;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            auto s = w.Sample(Point2f((i + 0.5f) / n, (j + 0.5f) / n));
            inside += s.p.x < 0.5f && s.p.y < 0.5f;
        }
    EXPECT_NEAR(double(inside) / (n * n), expected, 2e-3);
    EXPECT_NEAR(w.Evaluate(Point2f(0, 0)), 1 / 3.5f, 1e-6);  // normalized: mean value 3.5
    EXPECT_NEAR(w.Evaluate(Point2f(1, 1)), 8 / 3.5f, 1e-6);
}

TEST(PiecewiseLinear2D, SampleAndInvertAreInversesWithEvaluatesDensity) {
    // Random 7 x 5 grids over two parameters, queried between the parameters' grid points.
    RNG rng(5);
    std::vector<float> data(3 * 4 * 5 * 7);
    for (float &d : data) d = 0.05f + rng.Uniform();
    PiecewiseLinear2D w(data, 7, 5, {{0.f, 1.f, 3.f}, {-1.f, 0.f, 0.5f, 2.f}});
    for (int k = 0; k < 2000; ++k) {
        const float param[2] = {3 * rng.Uniform(), -1 + 3 * rng.Uniform()};
        Point2f u(rng.Uniform(), rng.Uniform());
        auto s = w.Sample(u, param);
        auto back = w.Invert(s.p, param);
        ASSERT_NEAR(back.p.x, u.x, 2e-4);
        ASSERT_NEAR(back.p.y, u.y, 2e-4);
        ASSERT_NEAR(s.pdf, w.Evaluate(s.p, param), 1e-4 * s.pdf);
        ASSERT_NEAR(back.pdf, s.pdf, 1e-4 * s.pdf);
    }
    // Evaluate integrates to 1 at any parameter value.
    const float param[2] = {0.4f, 1.3f};
    double sum = 0;
    const int n = 600;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) sum += w.Evaluate(Point2f((i + 0.5f) / n, (j + 0.5f) / n), param);
    EXPECT_NEAR(sum / (n * n), 1, 1e-4);
}

// Fuzz finding (UBSan, float-cast-overflow): a measured file's extreme values made a NaN
// coordinate, and Evaluate converted NaN to a cell index. NaN coordinates and parameters now
// clamp to the low end: Evaluate and Invert agree with the lookups at 0, Sample stays in [0, 1].
TEST(PiecewiseLinear2D, NanCoordinatesClampToTheLowEnd) {
    std::vector<float> data(2 * 3 * 4);
    for (size_t i = 0; i < data.size(); ++i) data[i] = 0.5f + 0.1f * float(i % 7);
    PiecewiseLinear2D w(data, 3, 4, {{0.f, 1.f}});
    const float nan = std::numeric_limits<float>::quiet_NaN(), param[1] = {0.25f}, nanParam[1] = {nan};
    EXPECT_EQ(w.Evaluate(Point2f(nan, 0.5f), param), w.Evaluate(Point2f(0, 0.5f), param));
    EXPECT_EQ(w.Evaluate(Point2f(0.5f, nan), param), w.Evaluate(Point2f(0.5f, 0), param));
    EXPECT_EQ(w.Invert(Point2f(nan, nan), param).pdf, w.Invert(Point2f(0, 0), param).pdf);
    const float zeroParam[1] = {0.f};
    EXPECT_EQ(w.Evaluate(Point2f(0.3f, 0.6f), nanParam), w.Evaluate(Point2f(0.3f, 0.6f), zeroParam));
    auto s = w.Sample(Point2f(nan, nan), param);
    EXPECT_TRUE(s.p.x >= 0 && s.p.x <= 1 && s.p.y >= 0 && s.p.y <= 1) << s.p.x << " " << s.p.y;
}

TEST(PiecewiseLinear2D, MatchesAnIndependentBisectionInversion) {
    // numpy inverts the exact CDFs of the same VNDF grids by bisection (make_measured_bsdf.py).
    auto brdf = ReadMeasuredBrdf(GoldenBsdf());
    auto golden = Golden();
    ASSERT_FALSE(golden["warp"].empty());
    for (const auto &c : golden["warp"]) {
        const float param[2] = {0.f, c["theta_o"].get<float>()};
        for (size_t k = 0; k < c["s"].size(); ++k) {
            Point2f s(c["s"][k][0].get<float>(), c["s"][k][1].get<float>());
            auto r = brdf->vndf.Sample(s, param);
            EXPECT_NEAR(r.p.x, c["u"][k][0].get<float>(), 1e-4) << "slice " << c["slice"];
            EXPECT_NEAR(r.p.y, c["u"][k][1].get<float>(), 1e-4) << "slice " << c["slice"];
        }
    }
}

TEST(MeasuredBxDF, ReproducesTheAnalyticBrdfItWasTabulatedFrom) {
    // The file tabulates a GGX conductor on 10 incident elevations and 32^2 grids; f between
    // them is interpolated, so agreement is to the tabulation's resolution, not exact.
    auto brdf = ReadMeasuredBrdf(GoldenBsdf());
    MeasuredBxDF bxdf(brdf.get(), SampledWavelengths::RGB());
    auto golden = Golden();
    std::vector<float> rel;
    for (const auto &p : golden["pairs"]) {
        Vector3f wo = Vec(p["wo"]), wi = Vec(p["wi"]);
        RGB want = SpectrumRGB(golden["wavelengths"], p["f"]), got = ToRGB(bxdf.f(wo, wi));
        for (int c = 0; c < 3; ++c) rel.push_back(std::abs(got[c] - want[c]) / std::max(want[c], 0.05f));
        // Two-sided: the same values seen from below.
        RGB below = ToRGB(bxdf.f(-wo, -wi));
        for (int c = 0; c < 3; ++c) ASSERT_FLOAT_EQ(below[c], got[c]);
    }
    std::sort(rel.begin(), rel.end());
    float median = rel[rel.size() / 2], p95 = rel[rel.size() * 95 / 100];
    std::printf("f vs the analytic BRDF: median relative error %.4f, 95th percentile %.4f\n", median, p95);
    EXPECT_LT(median, 0.005f);  // measured: 0.0008 and 0.0075
    EXPECT_LT(p95, 0.03f);
    EXPECT_EQ(bxdf.f(Vector3f(0, 0, 1), Vector3f(0, 0, -1)), SampledSpectrum(0.f));  // no transmission
}

TEST(MeasuredBxDF, SampledAlbedoMatchesTheAnalyticQuadrature) {
    auto brdf = ReadMeasuredBrdf(GoldenBsdf());
    MeasuredBxDF bxdf(brdf.get(), SampledWavelengths::RGB());
    auto golden = Golden();
    RNG rng(9);
    for (const auto &a : golden["albedos"]) {
        Vector3f wo = Vec(a["wo"]);
        RGB want = SpectrumRGB(golden["wavelengths"], a["albedo"]), sum(0.f);
        const int n = 400000;
        for (int i = 0; i < n; ++i) {
            auto s = bxdf.Sample_f(wo, rng.Uniform(), {rng.Uniform(), rng.Uniform()});
            if (s) sum += ToRGB(s->f) * (s->wi.z / s->pdf);
        }
        std::printf("albedo at wo.z %.3f: sampled %.4f %.4f %.4f, analytic %.4f %.4f %.4f\n", wo.z, sum.r / n, sum.g / n,
                    sum.b / n, want.r, want.g, want.b);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(sum[c] / n, want[c], 0.005f) << "wo.z " << wo.z << " channel " << c;
    }
}

TEST(MeasuredBxDF, ReciprocalToTheTabulationsError) {
    // The data is conditioned on wo; the analytic BRDF behind it is reciprocal, so swapping the
    // directions changes f only by interpolation error.
    auto brdf = ReadMeasuredBrdf(GoldenBsdf());
    MeasuredBxDF bxdf(brdf.get(), SampledWavelengths::RGB());
    RNG rng(4);
    std::vector<float> rel;
    for (int i = 0; i < 2000; ++i) {
        auto dir = [&] {
            float t = Radians(75 * rng.Uniform()), p = 2 * Pi * rng.Uniform();
            return SphericalDirection(std::sin(t), std::cos(t), p);
        };
        Vector3f a = dir(), b = dir();
        float fab = bxdf.f(a, b)[1], fba = bxdf.f(b, a)[1];
        rel.push_back(std::abs(fab - fba) / std::max(0.05f, 0.5f * (fab + fba)));
    }
    std::sort(rel.begin(), rel.end());
    std::printf("f(a, b) vs f(b, a): median relative difference %.4f, 95th percentile %.4f\n", rel[rel.size() / 2],
                rel[rel.size() * 95 / 100]);
    EXPECT_LT(rel[rel.size() / 2], 0.005f);  // measured: 0.0005 and 0.011
    EXPECT_LT(rel[rel.size() * 95 / 100], 0.04f);
}

TEST(MeasuredMaterial, SceneErrorsNameTheDirective) {
    auto errorsOf = [](const std::string &material) {
        return test::ErrorsOf([&] { test::RenderSceneText("WorldBegin\n" + material + "\nShape \"sphere\"\n", 1, 1); });
    };
    EXPECT_EQ(errorsOf("Material \"measured\""),
              (std::vector<std::string>{"test.pbrt:2:1: \"filename\" must be specified for the measured material"}));
    auto missing = errorsOf("Material \"measured\" \"string filename\" \"/nonexistent/x.bsdf\"");
    ASSERT_EQ(missing.size(), 1u);
    EXPECT_EQ(missing[0].rfind("test.pbrt:2:1: /nonexistent/x.bsdf: cannot open", 0), 0u) << missing[0];
    auto unknown = errorsOf("Material \"velvet\"");
    ASSERT_EQ(unknown.size(), 1u);
    EXPECT_EQ(unknown[0].rfind("test.pbrt:2:1: \"velvet\": material type unknown", 0), 0u) << unknown[0];
}

}  // namespace
}  // namespace bendrt
