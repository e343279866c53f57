// Writing files: temporaries unique across threads and processes (mkstemps beside the target),
// never left behind, with the permissions a plain create gives; and reading them: scene-relative
// names fall back to the asset search path, where the build (not the checkout) keeps its assets.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "core/file_path.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

namespace fs = std::filesystem;

TEST(WriteAtomically, ConcurrentWritersOfOnePathEachWriteACompleteFile) {
    const std::string dir = test::TempDir("atomic_threads"), path = dir + "/out.txt";
    constexpr int kThreads = 8;
    std::vector<std::string> errors(kThreads);
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t)
        threads.emplace_back([&, t] {
            try {
                WriteAtomically(path, [&](const std::string &tmp) {
                    std::ofstream out(tmp);
                    for (int i = 0; i < 2000; ++i) out << char('a' + t);  // slow enough to overlap
                    out.flush();
                    std::this_thread::sleep_for(std::chrono::milliseconds(20));
                });
            } catch (const std::exception &e) {
                errors[t] = e.what();
            }
        });
    for (auto &th : threads) th.join();
    for (int t = 0; t < kThreads; ++t) EXPECT_EQ(errors[t], "") << "writer " << t;
    const std::string got = test::ReadFile(path);
    ASSERT_EQ(got.size(), 2000u);
    EXPECT_EQ(got, std::string(2000, got[0])) << "two writers' bytes in one file";
    for (const auto &e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "out.txt") << "left behind";
}

TEST(WriteAtomically, TheTemporaryIsBesideTheTargetEndsInItsNameAndTheResultHasUmaskPermissions) {
    const std::string dir = test::TempDir("atomic_name"), path = dir + "/image.exr";
    std::string seen;
    WriteAtomically(path, [&](const std::string &tmp) {
        seen = tmp;
        std::ofstream(tmp) << "x";
    });
    EXPECT_EQ(fs::path(seen).parent_path(), fs::path(dir));
    EXPECT_TRUE(seen.ends_with("-image.exr")) << seen;  // writers that choose a format by extension
    struct stat st;
    ASSERT_EQ(stat(path.c_str(), &st), 0);
    const mode_t mask = umask(0);
    umask(mask);
    EXPECT_EQ(st.st_mode & 0777, 0666 & ~mask);
    // A failing writer leaves nothing: neither the target nor the temporary.
    EXPECT_THROW(WriteAtomically(dir + "/failed.exr", [](const std::string &) { throw std::runtime_error("no"); }),
                 std::runtime_error);
    EXPECT_FALSE(fs::exists(dir + "/failed.exr"));
    int files = 0;
    for (const auto &e : fs::directory_iterator(dir)) files += e.path().filename() != "image.exr";
    EXPECT_EQ(files, 0);
}

TEST(AssetSearchPath, TheBuildsAssetsAreFoundFromTheCheckoutsScenesAndNotKeptInIt) {
    // The build writes generated assets into its own tree; the checkout holds none.
    EXPECT_FALSE(fs::exists(test::SourceDir() + "/scenes/assets")) << "the build wrote into the source tree";
    const std::string found = ResolveFilePath(test::SourceDir() + "/scenes", "assets/sky.exr");
    EXPECT_EQ(fs::path(found), fs::path(test::Asset("sky.exr")));
    // The scene's own directory comes first.
    const std::string dir = test::TempDir("asset_path");
    fs::create_directories(dir + "/assets");
    test::WriteFile(dir + "/assets/sky.exr", "mine");
    EXPECT_EQ(ResolveFilePath(dir, "assets/sky.exr"), dir + "/assets/sky.exr");
    EXPECT_EQ(ResolveFilePath(dir, "assets/none.exr"), "assets/none.exr");  // as written, for the error
}

TEST(AssetSearchPath, BendrtAssetPathDirectoriesAreSearchedBeforeTheBuilds) {
    const std::string dir = test::TempDir("asset_env");
    fs::create_directories(dir + "/extra/assets");
    test::WriteImagePixels(dir + "/extra/assets/grey.png", 2, 2, 3, std::vector<float>(12, 0.5f));
    test::WriteFile(dir + "/s.pbrt", R"(Film "rgb" "integer xresolution" 4 "integer yresolution" 4
Sampler "independent" "integer pixelsamples" 1
WorldBegin
Texture "t" "spectrum" "imagemap" "string filename" "assets/grey.png"
Material "diffuse" "texture reflectance" "t"
Shape "sphere" "float radius" 0.1
)");
    auto without = test::RunBendrt("render '" + dir + "/s.pbrt' -o '" + dir + "/a.exr' --quiet");
    EXPECT_EQ(without.exitCode, 1);
    EXPECT_NE(without.err.find("assets/grey.png"), std::string::npos) << without.err;
    std::string cmd = "BENDRT_ASSET_PATH='/nonexistent:" + dir + "/extra' '" + std::string(BENDRT_BINARY) + "' render '" +
                      dir + "/s.pbrt' -o '" + dir + "/b.exr' --quiet 2>/dev/null";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    EXPECT_TRUE(fs::exists(dir + "/b.exr"));
}

}  // namespace
}  // namespace bendrt
