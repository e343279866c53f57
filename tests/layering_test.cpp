// The floors of the house, enforced: platform < core < editops < materials < renderer < {cli,
// plugins, tools, python, studio}. A file may include headers of its own floor or lower ones;
// tests, benchmarks and fuzz targets may include anything. The check reads every quoted
// #include of the tree, so an include that climbs fails here, not in review.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "tests/test_util.h"

namespace bendrt {
namespace {

namespace fs = std::filesystem;

// The floor of a path relative to the source root, or -1 for folders the rule does not cover.
int FloorOf(const std::string &relative) {
    static const std::vector<std::pair<std::string, int>> kFloors = {
        {"platform/", 0}, {"core/", 1},    {"editops/", 2}, {"materials/", 3}, {"renderer/", 4},
        {"cli/", 5},      {"plugins/", 5}, {"tools/", 5},   {"python/", 5},    {"studio/", 5},
    };
    for (const auto &[prefix, floor] : kFloors)
        if (relative.rfind(prefix, 0) == 0) return floor;
    return -1;
}

// "file:line: includes X (floor a above floor b)" for every include under `root` that climbs.
std::vector<std::string> ClimbingIncludes(const fs::path &root) {
    static const std::regex kInclude(R"re(^\s*#\s*include\s*"([^"]+)")re");
    std::vector<std::string> found;
    for (const char *top : {"platform", "core", "editops", "materials", "renderer", "cli", "plugins", "tools",
                            "python", "studio"}) {
        if (!fs::exists(root / top)) continue;
        for (const auto &entry : fs::recursive_directory_iterator(root / top)) {
            std::string ext = entry.path().extension().string();
            if (!entry.is_regular_file() || (ext != ".h" && ext != ".cpp" && ext != ".in")) continue;
            std::string self = fs::relative(entry.path(), root).generic_string();
            int selfFloor = FloorOf(self);
            std::ifstream in(entry.path());
            std::string line;
            for (int lineNo = 1; std::getline(in, line); ++lineNo) {
                std::smatch m;
                if (!std::regex_search(line, m, kInclude)) continue;
                std::string target = m[1].str();
                // A sibling include ("foo.h") is resolved against the including file's folder.
                if (!fs::exists(root / target) && fs::exists(entry.path().parent_path() / target))
                    target = fs::relative(entry.path().parent_path() / target, root).generic_string();
                int targetFloor = FloorOf(target);
                if (targetFloor > selfFloor)
                    found.push_back(self + ":" + std::to_string(lineNo) + ": includes " + target + " (floor " +
                                    std::to_string(targetFloor) + " above " + std::to_string(selfFloor) + ")");
            }
        }
    }
    return found;
}

TEST(Layering, NoIncludeClimbsAFloor) {
    std::vector<std::string> climbing = ClimbingIncludes(test::SourceDir());
    std::string all;
    for (const auto &c : climbing) all += c + "\n";
    EXPECT_TRUE(climbing.empty()) << all;
}

TEST(Layering, EveryTopFolderHasAFloorOrIsExempt) {
    // A new top-level source folder must be placed on a floor (or listed as exempt here).
    static const std::vector<std::string> kExempt = {"tests", "bench", "fuzz", "scenes", "scripts", "docs", "build",
                                                     "out"};
    for (const auto &entry : fs::directory_iterator(test::SourceDir())) {
        std::string name = entry.path().filename().string();
        if (!entry.is_directory() || name[0] == '.' || name.rfind("build", 0) == 0) continue;
        if (std::find(kExempt.begin(), kExempt.end(), name) != kExempt.end()) continue;
        EXPECT_GE(FloorOf(name + "/"), 0) << name << "/ is on no floor";
    }
}

// Negative control: a tree with one climbing include and one allowed include reports exactly the
// climbing one, with its line.
TEST(Layering, ReportsADeliberateBadInclude) {
    fs::path root = test::TempDir("layering");
    fs::create_directories(root / "materials");
    fs::create_directories(root / "renderer/scene");
    fs::create_directories(root / "editops");
    test::WriteFile((root / "renderer/scene/parser.h").string(), "#pragma once\n");
    test::WriteFile((root / "editops/texture_stack.h").string(), "#pragma once\n");
    test::WriteFile((root / "materials/bad.cpp").string(),
                    "#include <vector>\n#include \"editops/texture_stack.h\"\n#include \"renderer/scene/parser.h\"\n");
    test::WriteFile((root / "editops/sibling.cpp").string(), "#include \"texture_stack.h\"\n");
    std::vector<std::string> climbing = ClimbingIncludes(root);
    ASSERT_EQ(climbing.size(), 1u);
    EXPECT_EQ(climbing[0], "materials/bad.cpp:3: includes renderer/scene/parser.h (floor 4 above 3)");
}

}  // namespace
}  // namespace bendrt
