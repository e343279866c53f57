// Scale-out on a real single-node Slurm cluster (tests/slurm/): a 4-frame turntable submitted as
// a job array plus an afterok assemble job, and a 2x2-tiled frame; the outputs equal local renders
// bit for bit. If the daemons cannot start, the test fails with their logs; it is never skipped.
#include <gtest/gtest.h>


#include <filesystem>

#include "renderer/render/frame_sequence.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

std::vector<float> Pixels(const std::string &path) { return test::ReadImagePixels(path); }

TEST(Slurm, TurntableAndTilesOnARealClusterMatchLocalRenders) {
    std::string dir = test::TempDir("slurm");
    test::WriteFile(dir + "/scene.pbrt", test::TwoSpheresScene(40, 30));
    const std::string cmd = "bash '" + test::SourceDir() + "/tests/slurm/submit_and_wait.sh' '" + BENDRT_BINARY + "' '" + dir +
                            "' >'" + dir + "/log.txt' 2>&1";
    int status = std::system(cmd.c_str());
    std::string text = test::ReadFile(dir + "/log.txt");
    ASSERT_EQ(status, 0) << text;
    std::cout << text;  // the timings, for the record
    for (int i = 0; i < 4; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "/frame_%04d.exr", i);
        auto cluster = Pixels(dir + "/tt" + name), local = Pixels(dir + "/local" + name);
        ASSERT_FALSE(cluster.empty()) << name;
        EXPECT_EQ(cluster, local) << name;
    }
    EXPECT_EQ(CountVideoFrames(dir + "/tt/tt.mp4"), 4);
    auto tiled = Pixels(dir + "/tiled/full.exr"), single = Pixels(dir + "/single/full.exr");
    ASSERT_FALSE(tiled.empty());
    EXPECT_EQ(tiled, single);
    // The scripts were written where the README says, with the task command in them.
    std::string script = test::ReadFile(dir + "/tt/turntable.sbatch");
    EXPECT_NE(script.find("#SBATCH --array=0-3"), std::string::npos) << script;
    EXPECT_NE(script.find("--frame \"$SLURM_ARRAY_TASK_ID\" --skip-existing"), std::string::npos) << script;
}

// Without a cluster: --tiles renders the tiles one after another and assembles them (the same
// code path); re-running skips complete tiles; assemble names every missing one.
TEST(Tiles, LocalTilesAssembleToTheSingleRenderAndMissingOnesAreNamed) {
    std::string dir = test::TempDir("tiles");
    test::WriteFile(dir + "/s.pbrt", "LookAt 0 0 -4 0 0 0 0 1 0\nCamera \"perspective\"\nSampler \"zsobol\" \"integer pixelsamples\" 4\n"
                                     "Film \"gbuffer\" \"integer xresolution\" 37 \"integer yresolution\" 23\nWorldBegin\n"
                                     "LightSource \"infinite\"\nMaterial \"diffuse\"\nShape \"sphere\"\n");
    auto a = test::RunBendrt("render '" + dir + "/s.pbrt' -o '" + dir + "/one.exr' --quiet");
    ASSERT_EQ(a.exitCode, 0) << a.err;
    auto b = test::RunBendrt("render '" + dir + "/s.pbrt' -o '" + dir + "/t/full.exr' --tiles 3x2 --quiet");
    ASSERT_EQ(b.exitCode, 0) << b.err;
    EXPECT_EQ(Pixels(dir + "/t/full.exr"), Pixels(dir + "/one.exr"));  // RGB and every AOV
    const auto when = std::filesystem::last_write_time(dir + "/t/full.tile_2.exr");
    std::filesystem::remove(dir + "/t/full.tile_4.exr");
    auto c = test::RunBendrt("render '" + dir + "/s.pbrt' -o '" + dir + "/t/full.exr' --tiles 3x2 --tile 4 --skip-existing --quiet");
    ASSERT_EQ(c.exitCode, 0) << c.err;
    auto d = test::RunBendrt("render '" + dir + "/s.pbrt' -o '" + dir + "/t/full.exr' --tiles 3x2 --tile 2 --skip-existing --quiet");
    ASSERT_EQ(d.exitCode, 0) << d.err;
    EXPECT_EQ(std::filesystem::last_write_time(dir + "/t/full.tile_2.exr"), when);  // complete: skipped
    std::filesystem::remove(dir + "/t/full.tile_1.exr");
    std::filesystem::remove(dir + "/t/full.tile_5.exr");
    auto e = test::RunBendrt("assemble '" + dir + "/t' -o '" + dir + "/t/again.exr'");
    EXPECT_EQ(e.exitCode, 1);
    EXPECT_NE(e.err.find("no tiles again.tile_K.exr"), std::string::npos) << e.err;
    e = test::RunBendrt("assemble '" + dir + "/t' -o '" + dir + "/t/full.exr'");
    EXPECT_EQ(e.exitCode, 1);
    EXPECT_NE(e.err.find("tiles missing: full.tile_1.exr, full.tile_5.exr"), std::string::npos) << e.err;
    // The sbatch scripts without submitting.
    auto f = test::RunBendrt("render '" + dir + "/s.pbrt' -o '" + dir + "/j/full.exr' --tiles 2x2 --slurm --partition gpu "
                             "--time 00:10:00 --cpus-per-task 3");
    ASSERT_EQ(f.exitCode, 0) << f.err;
    std::string script = test::ReadFile(dir + "/j/full.tiles.sbatch");
    for (const char *line : {"#SBATCH --array=0-3", "#SBATCH --partition=gpu", "#SBATCH --time=00:10:00",
                             "#SBATCH --cpus-per-task=3", "--tile \"$SLURM_ARRAY_TASK_ID\""})
        EXPECT_NE(script.find(line), std::string::npos) << line << "\n" << script;
    EXPECT_TRUE(std::filesystem::exists(dir + "/j/full.assemble.sbatch"));
}

}  // namespace
}  // namespace bendrt
