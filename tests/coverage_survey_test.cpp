// `bendrt render --coverage DIR`: scene files (those with WorldBegin) are found recursively,
// including .pbrt.gz; included fragments are not scenes; each blocked scene names its feature;
// the tables count scenes per feature and per kind of warning.
#include <gtest/gtest.h>

#include <filesystem>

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
    test::WriteFile(dir + "/b.pbrt", std::string(kHead) + "Integrator \"bdpt\"\nWorldBegin\nMaterial \"subsurface\"\nShape \"sphere\"\n");
    test::WriteFile(dir + "/c.pbrt", std::string(kHead) + "Integrator \"bdpt\"\nWorldBegin\nShape \"plymesh\" \"string filename\" \"gone.ply\"\n");
    test::WriteFile(dir + "/d.pbrt", std::string(kHead) + "WorldBegin\nMaterial \"subsurface\"\nShape \"sphere\" \"float radiuss\" 2\n");
    test::CaptureDiagnostics quiet;
    CoverageReport r = SurveyScenes(dir, 2);
    ASSERT_EQ(r.scenes.size(), 4u);
    EXPECT_EQ(r.scenes[0].path, "a/good.pbrt");
    EXPECT_TRUE(r.scenes[0].rendered);
    EXPECT_FALSE(r.scenes[1].rendered);
    EXPECT_EQ(r.blockerScenes.at("material \"subsurface\""), 2);
    EXPECT_EQ(r.blockerScenes.at("missing file"), 1);
    EXPECT_EQ(r.blockerScenes.at("parameter \"radiuss\" (not read)"), 1);
    EXPECT_EQ(r.warningScenes.begin()->second, 2);  // bdpt (rendered as path) in b and c
    EXPECT_EQ(r.Rendered(), 1);
    const std::string text = r.ToString();
    EXPECT_NE(text.find("| material \"subsurface\" | 2 |"), std::string::npos) << text;
    EXPECT_NE(text.find("rendered 1 of 4 scenes"), std::string::npos) << text;
    // Through the CLI.
    auto cli = test::RunBendrt("render --coverage '" + dir + "' --threads 2");
    EXPECT_EQ(cli.exitCode, 0) << cli.err;
    EXPECT_NE(cli.out.find("rendered 1 of 4 scenes"), std::string::npos) << cli.out;
    EXPECT_NE(test::RunBendrt("render --coverage '" + dir + "/nope'").exitCode, 0);
}

}  // namespace
}  // namespace bendrt
