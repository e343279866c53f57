// Tests clean up what they create, also when they fail: a child run of this binary whose only
// test creates a temp directory and fails must leave nothing behind.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "tests/test_util.h"

namespace bendrt {
namespace {

TEST(TestHygiene, FailingChild) {
    if (!std::getenv("BENDRT_HYGIENE_CHILD")) GTEST_SKIP() << "only run as the child of TempDirsGoEvenWhenATestFails";
    std::string dir = test::TempDir("hygiene");
    test::WriteFile(dir + "/payload", std::string(1 << 16, 'x'));
    std::ofstream(std::getenv("BENDRT_HYGIENE_CHILD")) << dir;
    FAIL() << "failing on purpose";
}

TEST(TestHygiene, TempDirsGoEvenWhenATestFails) {
    std::string dir = test::TempDir("hygiene-parent");
    std::string report = dir + "/child-dir.txt";
    std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
    std::string cmd = "BENDRT_HYGIENE_CHILD='" + report + "' '" + self +
                      "' --gtest_filter=TestHygiene.FailingChild >/dev/null 2>&1";
    int status = std::system(cmd.c_str());
    EXPECT_NE(status, 0) << "the child's test should have failed";
    std::ifstream in(report);
    std::string childDir;
    std::getline(in, childDir);
    ASSERT_FALSE(childDir.empty()) << "the child did not run";
    EXPECT_FALSE(std::filesystem::exists(childDir)) << childDir;
    EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(childDir).parent_path())) << childDir;
}

}  // namespace
}  // namespace bendrt
