// The evaluation of the stroke-driven masks against ground truth (thesis 3.4; the cases are in
// mask_evaluation.cpp): matgen materials with their exact masks — the thesis-like set at 512²
// and, at 256², sets our pipeline's assumptions do not describe (per-texel noise, a shaded
// non-linear boundary, strong deformation, all three, contrast only in roughness, R_s or
// relief) — and the skimage brick photograph with a mask constructed by morphology. Strokes are
// drawn from each truth and never touch the other class. Each case checks the thesis' claim
// where it makes one (pushpins beats svm and appprop in IoU and MAE) and that the README's row
// for it is what the code measures now: scripts/readme-tables.sh writes those rows from these
// same cases (BENDRT_README_TABLE_DIR).
#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <sstream>

#include "core/image_file.h"
#include "editops/masks/stroke_mask.h"
#include "materials/svbrdf_exr.h"
#include "materials/svbrdf_maps.h"
#include "tests/mask_evaluation.h"

namespace bendrt {
namespace test {
// Found by argument-dependent lookup: GoogleTest names each case by its label.
void PrintTo(const MaskEvalCase &c, std::ostream *os) { *os << CaseLabel(c); }
}  // namespace test

namespace {

using test::MaskClaim;
using test::MaskEvalCase;

// The cells of the README's evaluation row for the case (empty when it has none).
std::vector<std::string> ReadmeRow(const MaskEvalCase &c) {
    for (auto &cells : test::ReadmeTable("mask-evaluation"))
        if (cells.size() == 7 && cells[0] == c.set && cells[1] == c.pattern && cells[2] == c.variant) return cells;
    return {};
}

class StrokeMaskEvaluation : public ::testing::TestWithParam<MaskEvalCase> {};

TEST_P(StrokeMaskEvaluation, MatchesTheReadmeAndTheThesisClaim) {
    const MaskEvalCase c = GetParam();
    test::MaskEvalMaterial m = test::MakeEvalMaterial(c);
    const int w = m.material.features.Width();
    // The strokes never touch the other class: every stroke texel's 3 x 3 neighbourhood is pure.
    for (const auto *cls : {&m.strokes.foreground, &m.strokes.background})
        for (int t : *cls)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    float a = m.truth[size_t(t + dy * w + dx)];
                    ASSERT_TRUE(cls == &m.strokes.foreground ? a == 1.f : a == 0.f) << "stroke texel " << t << " touches the other class";
                }
    test::MaskEvalRow r = test::EvaluateMasks(m, c.areaShare);
    const std::string row = test::MarkdownRow(c, r);
    std::printf("%s\n", row.c_str());
    if (const char *dir = std::getenv("BENDRT_README_TABLE_DIR")) {
        const auto cases = test::MaskEvaluationCases();
        size_t index = 0;
        while (index < cases.size() && test::CaseLabel(cases[index]) != test::CaseLabel(c)) ++index;
        char name[32];
        std::snprintf(name, sizeof name, "/mask-%03zu.md", index);
        std::ofstream(std::string(dir) + name) << row << "\n";
        if (c.photo) {  // the truth over the photograph, to check by eye: bricks tinted red
            ImageFile img = ReadImageFileAs(test::BrickPhotoPath(), "photo");
            ImageFile out;
            out.width = img.width, out.height = img.height, out.channels = 3;
            out.pixels.resize(size_t(img.width) * img.height * 3);
            for (size_t i = 0; i < m.truth.size(); ++i) {
                float v = img.pixels[i * img.channels];
                out.pixels[3 * i] = m.truth[i] > 0.5f ? 0.5f + 0.5f * v : v;
                out.pixels[3 * i + 1] = out.pixels[3 * i + 2] = m.truth[i] > 0.5f ? 0.6f * v : v;
            }
            WriteImageFile(std::string(dir) + "/brick-truth.png", out);
            // The material, its strokes and truth, for `bendrt mask ... --truth` by hand.
            WriteSvbrdfExr(std::string(dir) + "/brick.exr", test::BrickPhotoSvbrdf());
            ImageFile t;
            t.width = img.width, t.height = img.height, t.channels = 1, t.pixels = m.truth;
            WriteImageFile(std::string(dir) + "/brick.truth.png", t);
            ImageFile st;
            st.width = img.width, st.height = img.height, st.channels = 3, st.pixels.assign(size_t(img.width) * img.height * 3, 0.f);
            for (int i : m.strokes.foreground) st.pixels[3 * size_t(i)] = 1;
            for (int i : m.strokes.background) st.pixels[3 * size_t(i) + 2] = 1;
            WriteImageFile(std::string(dir) + "/brick.strokes.png", st);
        }
    }

    const int P = int(StrokeMaskMethod::Pushpins), S = int(StrokeMaskMethod::Svm), A = int(StrokeMaskMethod::AppProp);
    switch (c.claim) {
    case MaskClaim::FallsBack:
        EXPECT_TRUE(r.fellBack);
        EXPECT_EQ(r.iou[P], r.iou[S]);  // the fallback is the SVM mask
        break;
    case MaskClaim::Beats:
        EXPECT_FALSE(r.fellBack);
        EXPECT_GE(r.iou[P], r.iou[S]);  // >=: on the flat mesh both reach 1
        EXPECT_GE(r.iou[P], r.iou[A]);
        EXPECT_LT(r.mae[P], r.mae[S]);
        EXPECT_LT(r.mae[P], r.mae[A]);
        if (c.set == "linear") EXPECT_GE(r.iou[P], 0.95);
        break;
    case MaskClaim::Reported: break;  // the README says where pushpins loses
    }

    // The README reports what the code measures (a tolerance for another CPU's vector paths).
    auto cells = ReadmeRow(c);
    ASSERT_EQ(cells.size(), 7u) << "README.md has no evaluation row for " << test::CaseLabel(c)
                                << ": run scripts/readme-tables.sh\n  measured: " << row;
    for (auto [cell, method] : {std::pair{3, P}, std::pair{5, S}, std::pair{6, A}}) {
        auto [iou, mae] = test::IouMaePair(cells[size_t(cell)]);
        EXPECT_NEAR(iou, r.iou[method], 3e-3) << "README: " << cells[size_t(cell)] << "\n  measured: " << row;
        EXPECT_NEAR(mae, r.mae[method], 3e-3) << "README: " << cells[size_t(cell)] << "\n  measured: " << row;
    }
    EXPECT_EQ(cells[4], r.fellBack ? "(SVM fallback)" : r.patternPlane) << "measured: " << row;
}

std::string CaseName(const ::testing::TestParamInfo<MaskEvalCase> &info) {
    std::string n;
    for (char ch : test::CaseLabel(info.param))
        if (std::isalnum(static_cast<unsigned char>(ch))) n += ch;
        else if (!n.empty() && n.back() != '_') n += '_';
    return std::to_string(info.index) + "_" + n;
}

INSTANTIATE_TEST_SUITE_P(Cases, StrokeMaskEvaluation, ::testing::ValuesIn(test::MaskEvaluationCases()), CaseName);

// Which plane finds the lattice on the most materials: pushpins with each pattern source on
// every 256² matgen case (the sets the pipeline was not designed on). "auto" must find at
// least as many as any single source, and the README's table is what this measures.
class PatternSourceEvaluation : public ::testing::TestWithParam<std::string> {};

TEST_P(PatternSourceEvaluation, LatticesFoundAndMeanIoUMatchTheReadme) {
    const std::string source = GetParam();
    int found = 0, n = 0;
    double sum = 0;
    for (const MaskEvalCase &c : test::MaskEvaluationCases()) {
        if (c.photo || c.options.size != 256 || !c.areaShare) continue;
        test::MaskEvalMaterial m = test::MakeEvalMaterial(c);
        StrokeMaskOptions o;
        o.pattern = source;
        const auto t0 = std::chrono::steady_clock::now();
        StrokeMaskResult r = ComputeStrokeMask(StrokeMaskMethod::Pushpins, m.material, m.strokes, o);
        std::printf("  %s: %s, %.1f s\n", test::CaseLabel(c).c_str(), r.fallback ? "no lattice" : r.stages.patternPlane.c_str(),
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        found += !r.fallback;
        ++n;
        sum += MaskIoU(r.alpha, m.truth);
    }
    char row[256];
    std::snprintf(row, sizeof row, "| %s | %d of %d | %.4f |", source.c_str(), found, n, sum / n);
    std::printf("%s\n", row);
    const std::vector<std::string> order = {"lightness", "pca", "svm", "auto"};
    if (const char *dir = std::getenv("BENDRT_README_TABLE_DIR")) {
        const size_t k = size_t(std::find(order.begin(), order.end(), source) - order.begin());
        std::ofstream(std::string(dir) + "/pattern-" + std::to_string(k) + ".md") << row << "\n";
    }
    std::vector<std::string> cells;
    for (auto &r : test::ReadmeTable("pattern-sources")) {
        if (r.size() == 3 && r[0] == source) cells = r;
        // The other sources' rows (each checked against its measurement by its own test).
        int otherFound = -1;
        if (source == "auto" && r.size() == 3 && std::sscanf(r[1].c_str(), "%d of", &otherFound) == 1)
            EXPECT_GE(found, otherFound) << "auto finds fewer lattices than " << r[0];
    }
    ASSERT_EQ(cells.size(), 3u) << "README.md has no pattern-source row for " << source << ": run scripts/readme-tables.sh\n  measured: " << row;
    int readmeFound = -1, readmeN = -1;
    std::sscanf(cells[1].c_str(), "%d of %d", &readmeFound, &readmeN);
    EXPECT_EQ(readmeFound, found) << "measured: " << row;
    EXPECT_EQ(readmeN, n);
    EXPECT_NEAR(std::atof(cells[2].c_str()), sum / n, 3e-3) << "measured: " << row;
}

INSTANTIATE_TEST_SUITE_P(Sources, PatternSourceEvaluation, ::testing::Values("lightness", "pca", "svm", "auto"));

}  // namespace
}  // namespace bendrt
