// `bendrt render --coverage DIR`: scene files (those with WorldBegin) are found recursively,
// including .pbrt.gz; included fragments are not scenes; each blocked scene names its feature;
// the tables count scenes per feature and per kind of warning.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/file_bytes.h"
#include "renderer/render/coverage_survey.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

const char kHead[] = "Camera \"perspective\"\nFilm \"rgb\" \"integer xresolution\" 20 \"integer yresolution\" 20\n";

TEST(CoverageSurvey, FindsScenesRendersThemAndNamesWhatBlocksTheRest) {
    const std::string dir = test::TempDir("coverage");
    std::filesystem::create_directories(dir + "/a/geometry");
    test::WriteFile(dir + "/a/good.pbrt", std::string(kHead) + "WorldBegin\nInclude \"geometry/ball.pbrt\"\n");
    test::WriteFile(dir + "/a/geometry/ball.pbrt", "Shape \"sphere\"\n");  // a fragment, not a scene
    test::WriteFile(dir + "/b.pbrt", std::string(kHead) + "Integrator \"bdpt\"\nWorldBegin\nMaterial \"velvet\"\nShape \"sphere\"\n");
    test::WriteFile(dir + "/c.pbrt", std::string(kHead) + "Integrator \"bdpt\"\nWorldBegin\nShape \"plymesh\" \"string filename\" \"gone.ply\"\n");
    test::WriteFile(dir + "/d.pbrt", std::string(kHead) + "WorldBegin\nMaterial \"velvet\"\nShape \"sphere\" \"float radiuss\" 2\n");
    test::CaptureDiagnostics quiet;
    CoverageReport r = SurveyScenes(dir, 2);
    ASSERT_EQ(r.scenes.size(), 4u);
    EXPECT_EQ(r.scenes[0].path, "a/good.pbrt");
    EXPECT_TRUE(r.scenes[0].rendered);
    EXPECT_FALSE(r.scenes[1].rendered);
    EXPECT_EQ(r.blockerScenes.at("material \"velvet\""), 2);
    EXPECT_EQ(r.blockerScenes.at("missing file"), 1);
    EXPECT_EQ(r.blockerScenes.at("parameter \"radiuss\" (not read)"), 1);
    EXPECT_EQ(r.warningScenes.begin()->second, 2);  // bdpt (rendered as path) in b and c
    EXPECT_EQ(r.Rendered(), 1);
    const std::string text = r.ToString();
    EXPECT_NE(text.find("| material \"velvet\" | 2 |"), std::string::npos) << text;
    EXPECT_NE(text.find("rendered 1 of 4 scenes"), std::string::npos) << text;
    // Through the CLI.
    auto cli = test::RunBendrt("render --coverage '" + dir + "' --threads 2");
    EXPECT_EQ(cli.exitCode, 0) << cli.err;
    EXPECT_NE(cli.out.find("rendered 1 of 4 scenes"), std::string::npos) << cli.out;
    EXPECT_NE(test::RunBendrt("render --coverage '" + dir + "/nope'").exitCode, 0);
}

// Blockers come from the cause the raiser recorded, never from the text: a message that reads like
// an unknown type but was raised as a plain error stays a plain error, and a cause survives being
// relocated to the directive that named the file.
TEST(CoverageSurvey, ErrorsAreClassifiedByTheirCauseNotTheirText) {
    const std::string lookalike = "s.pbrt:3:1: \"foo\": material type unknown (diffuse)";
    EXPECT_EQ(ClassifyError(lookalike, {}), "error: \"foo\": material type unknown (diffuse)");
    EXPECT_EQ(ClassifyError("anything", {ErrorKind::UnknownType, "camera \"fisheye\""}), "camera \"fisheye\"");
    EXPECT_EQ(ClassifyError("anything", {ErrorKind::MissingFile, "/x.ply"}), "missing file");
    EXPECT_EQ(ClassifyError("anything", {ErrorKind::UnusedParameter, "radiuss"}), "parameter \"radiuss\" (not read)");

    const std::string dir = test::TempDir("coverage_causes");
    try {
        ReadFileBytes(dir + "/gone.ply");
        FAIL() << "no error for a missing file";
    } catch (const UserError &e) {
        FileLoc loc{"s.pbrt", 7, 3};
        UserError at = e.At(loc, "plymesh: ");
        ASSERT_EQ(at.Causes().size(), 1u);
        EXPECT_EQ(at.Causes()[0].kind, ErrorKind::MissingFile);
        EXPECT_EQ(at.Messages()[0].rfind("s.pbrt:7:3: plymesh: ", 0), 0u) << at.Messages()[0];
    }
    test::WriteFile(dir + "/unreadable.ply", "ply");  // exists: a failure to parse is no missing file
    ErrorCollector c;
    c.Add(FileLoc{}, "one");
    c.Add(UserError("two", {ErrorKind::UnusedParameter, "p"}));
    try {
        c.ThrowIfAny();
    } catch (const UserError &e) {
        ASSERT_EQ(e.Causes().size(), 2u);
        EXPECT_EQ(e.Causes()[0].kind, ErrorKind::Other);
        EXPECT_EQ(e.Causes()[1].kind, ErrorKind::UnusedParameter);
    }
    EXPECT_EQ(OpenFailureCause(dir + "/unreadable.ply").kind, ErrorKind::Other);
    EXPECT_EQ(OpenFailureCause(dir + "/gone.ply").kind, ErrorKind::MissingFile);
}

}  // namespace
}  // namespace bendrt
