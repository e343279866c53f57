// BTFs from image sets: btf export writes decoded slices with Bonn names, btf compress makes a
// DFMF of them with a streaming randomized SVD; the round trip reproduces the slices within the
// truncation error the SVD reports, and bad image sets are one-line errors naming the file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "materials/btf/btf_image_set.h"
#include "materials/btf/color_model11.h"
#include "materials/btf/dfmf_compress.h"
#include "core/rng.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

using namespace test;
namespace fs = std::filesystem;

const std::string &Exported() {
    static const std::string dir = [] {
        std::string d = TempDir("btf-export");
        auto r = RunBendrt("btf export " + Asset("leather.btf") + " " + d +
                           "/set --lights 0 7 19 33 60 101 --views 0 4 15 42 90");
        EXPECT_EQ(r.exitCode, 0) << r.err;
        return d + "/set";
    }();
    return dir;
}

TEST(BtfImageSet, StreamingSvdMatchesTheTruncationErrorOfAKnownSpectrum) {
    // A = Σ_j σ_j u_j v_jᵀ with known σ: the error of rank k is sqrt(Σ_{j>k} σ²/Σ σ²).
    const uint32_t rows = 60, cols = 700, r = 12;
    RNG rng(3);
    std::vector<float> U(rows * r), V(cols * r), sigma(r);
    for (float &x : U) x = rng.Uniform() - 0.5f;
    for (float &x : V) x = rng.Uniform() - 0.5f;
    for (uint32_t j = 0; j < r; ++j) sigma[j] = std::pow(0.5f, float(j));
    MatrixRows source = [&](uint32_t i, std::vector<std::vector<float>> &v) {
        for (uint32_t t = 0; t < cols; ++t) {
            double s = 0;
            for (uint32_t j = 0; j < r; ++j) s += U[i * r + j] * sigma[j] * V[t * r + j];
            v[0][t] = float(s);
        }
    };
    auto f = FactoriseStreamingSvd(source, rows, cols, {4}, 4, 1);
    // Independent: reconstruct and measure.
    double err = 0, norm = 0;
    std::vector<std::vector<float>> row(1, std::vector<float>(cols));
    for (uint32_t i = 0; i < rows; ++i) {
        source(i, row);
        for (uint32_t t = 0; t < cols; ++t) {
            double s = 0;
            for (uint32_t j = 0; j < 4; ++j) s += f[0].factors.U[i * 4 + j] * f[0].factors.SxV[t * 4 + j];
            err += (row[0][t] - s) * (row[0][t] - s);
            norm += double(row[0][t]) * row[0][t];
        }
    }
    EXPECT_NEAR(f[0].relativeError, std::sqrt(err / norm), 2e-3);
    EXPECT_GT(f[0].relativeError, 0.01);
}

TEST(BtfImageSet, ExportThenCompressReproducesTheSlicesWithinTheReportedError) {
    const std::string set = Exported(), dir = TempDir("btf-compress");
    ASSERT_EQ(std::distance(fs::directory_iterator(set), fs::directory_iterator()), 30);
    for (const char *components : {"30,30,30", "6,3,3"}) {
        const std::string out = dir + "/c.btf";
        auto r = RunBendrt(std::string("btf compress ") + set + " -o " + out + " --quiet --components " + components);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        DfmfBtf btf(ReadBtfFile(out));
        ASSERT_EQ(btf.NumLights(), 6);
        ASSERT_EQ(btf.NumViews(), 5);
        // Stored channels against the colour-model-11 encoding of every image.
        double err[3] = {0, 0, 0}, norm[3] = {0, 0, 0};
        for (const auto &e : ScanBonnDirectory(set)) {
            int l = -1, v = -1;
            for (int i = 0; i < btf.NumLights(); ++i)
                if (std::abs(btf.File().lights[i].theta - e.light.theta) < 1e-4 && std::abs(std::remainder(btf.File().lights[i].phi - e.light.phi, 6.2831853)) < 1e-4) l = i;
            for (int i = 0; i < btf.NumViews(); ++i)
                if (std::abs(btf.File().views[i].theta - e.view.theta) < 1e-4 && std::abs(std::remainder(btf.File().views[i].phi - e.view.phi, 6.2831853)) < 1e-4) v = i;
            ASSERT_GE(l, 0) << e.path;
            ASSERT_GE(v, 0) << e.path;
            auto px = ReadImagePixels(e.path);
            for (int t = 0; t < btf.Width() * btf.Height(); ++t) {
                float want[3], got[3];
                EncodeColorModel11(RGB(px[t * 3], px[t * 3 + 1], px[t * 3 + 2]), want);
                btf.Stored(l, v, t % btf.Width(), t / btf.Width(), got);
                for (int c = 0; c < 3; ++c) err[c] += (want[c] - got[c]) * (want[c] - got[c]), norm[c] += want[c] * want[c];
            }
        }
        for (int c = 0; c < 3; ++c) {
            const double measured = std::sqrt(err[c] / norm[c]);
            const std::string line = "relative reconstruction error ";
            size_t at = r.out.find(line, c == 0 ? 0 : r.out.find(c == 1 ? "channel U" : "channel V"));
            ASSERT_NE(at, std::string::npos) << r.out;
            const double reported = std::stod(r.out.substr(at + line.size()));
            // Half storage adds about 1e-3 relative.
            EXPECT_NEAR(measured, reported, 2e-3) << components << " channel " << c;
        }
    }
}

TEST(BtfImageSet, IndexFilesAndBadImageSetsAreOneLineErrors) {
    const std::string set = Exported(), dir = TempDir("btf-bad-set");
    auto run = [&](const std::string &args) { return RunBendrt("btf compress " + args + " -o " + dir + "/x.btf --quiet"); };
    // An index listing the same images under other names.
    fs::create_directories(dir + "/idx");
    std::string json = "{\"images\": [";
    int i = 0;
    for (const auto &e : ScanBonnDirectory(set)) {
        std::string name = "img" + std::to_string(i) + ".exr";
        fs::copy_file(e.path, dir + "/idx/" + name);
        char buf[200];
        std::snprintf(buf, sizeof buf, "%s{\"file\": \"%s\", \"light\": [%.6f, %.6f], \"view\": [%.6f, %.6f]}", i ? ", " : "",
                      name.c_str(), e.light.theta * 180 / M_PI, e.light.phi * 180 / M_PI, e.view.theta * 180 / M_PI, e.view.phi * 180 / M_PI);
        json += buf;
        ++i;
    }
    WriteFile(dir + "/idx/index.json", json + "]}");
    auto r = run("--index " + dir + "/idx/index.json --components 4,2,2");
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("6 lights x 5 views"), std::string::npos) << r.out;
    fs::remove(dir + "/x.btf");
    // A missing direction, a wrong size, an unreadable image, an empty directory.
    auto broken = [&](const std::string &name) {
        std::string d = dir + "/" + name;
        fs::create_directories(d);
        for (const auto &e : fs::directory_iterator(set)) fs::copy_file(e.path(), d + "/" + e.path().filename().string());
        return d;
    };
    std::string missing = broken("missing");
    fs::remove(missing + "/tl0_pl0_tv0_pv0.exr");
    r = run(missing);
    EXPECT_NE(r.err.find("no image for light (0, 0) and view (0, 0) degrees"), std::string::npos) << r.err;
    std::string sized = broken("sized");
    WriteImagePixels(sized + "/tl0_pl0_tv0_pv0.exr", 8, 8, 3, std::vector<float>(8 * 8 * 3, 0.5f));
    r = run(sized);
    EXPECT_NE(r.err.find("the first image"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("8x8"), std::string::npos) << r.err;
    std::string garbage = broken("garbage");
    WriteFile(garbage + "/tl0_pl0_tv0_pv0.exr", "not an image");
    r = run(garbage);
    EXPECT_NE(r.err.find("tl0_pl0_tv0_pv0.exr: cannot read image"), std::string::npos) << r.err;
    fs::create_directories(dir + "/empty");
    r = run(dir + "/empty");
    EXPECT_NE(r.err.find("no images named"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir + "/x.btf"));
}

}  // namespace
}  // namespace bendrt
