// The mask registry: a Mask is created once per scene load and shared by every Edit naming it
// (a broken one is reported once, at its directive), unused masks are reported, and the disk
// cache for generators returns exactly what was stored, misses on changed inputs and on
// corrupt entries.
#include <gtest/gtest.h>


#include <filesystem>
#include <fstream>

#include "materials/svbrdf_exr.h"
#include "core/file_bytes.h"
#include "renderer/edits/mask_registry.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

std::string WriteMaps(const std::string &dir) {
    TextureStack s(8, 8, 0.1f);
    for (const char *c : {"Rd.R", "Rd.G", "Rd.B"}) s.AddPlane(c, std::vector<float>(64, 0.3f));
    for (const char *c : {"Rs.R", "Rs.G", "Rs.B"}) s.AddPlane(c, std::vector<float>(64, 0.1f));
    for (const char *c : {"nu", "nv"}) s.AddPlane(c, std::vector<float>(64, 10.f));
    WriteSvbrdfExr(dir + "/s.exr", SvbrdfMaps(std::move(s)));
    return dir + "/s.exr";
}

TEST(MaskRegistry, AMaskIsCreatedOnceAndSharedByItsEdits) {
    std::string dir = test::TempDir("mask-shared");
    WriteMaps(dir);
    const std::string head = "WorldBegin\nTexture \"t\" \"spectrum\" \"svbrdf\" \"string filename\" \"s.exr\"\n";
    auto e = test::ErrorsOf([&] {
        RenderScene s(ParseSceneString(head + "Mask \"m\" \"image\" \"string filename\" \"missing.png\"\n"
                                              "Edit \"t\" \"bend\" \"float cycles_per_texel\" [0.2 0.4] \"string mask\" \"m\"\n"
                                              "Edit \"t\" \"bend\" \"float cycles_per_texel\" [0.2 0.4] \"string mask\" \"m\"\n",
                                       "m.pbrt", dir),
                      RenderOptions{});
    });
    ASSERT_EQ(e.size(), 1u) << ::testing::PrintToString(e);
    EXPECT_EQ(e[0].rfind("m.pbrt:3:18: ", 0), 0u) << e[0];  // at the Mask's filename
    EXPECT_NE(e[0].find("missing.png"), std::string::npos) << e[0];
    // Unknown types list the registry; an undefined mask name is an error at the Edit.
    e = test::ErrorsOf([&] {
        RenderScene s(ParseSceneString(head + "Mask \"m\" \"strokes\"\nEdit \"t\" \"bend\" \"float cycles_per_texel\" [0.2 0.4] "
                                              "\"string mask\" \"m\"\n",
                                       "m.pbrt", dir),
                      RenderOptions{});
    });
    EXPECT_EQ(e, (std::vector<std::string>{"m.pbrt:3:1: \"strokes\": mask type unknown (image, pushpins, svm, appprop)"}));
    e = test::ErrorsOf([&] {
        RenderScene s(ParseSceneString(head + "Edit \"t\" \"bend\" \"float cycles_per_texel\" [0.2 0.4] \"string mask\" \"x\"\n",
                                       "m.pbrt", dir),
                      RenderOptions{});
    });
    EXPECT_EQ(e, (std::vector<std::string>{"m.pbrt:3:52: \"x\": no mask of that name defined"}));
    test::CaptureDiagnostics d;
    RenderScene s(ParseSceneString(head + "Mask \"lonely\" \"image\" \"string filename\" \"s.exr\"\n", "m.pbrt", dir),
                  RenderOptions{});
    ASSERT_EQ(d.lines.size(), 1u);
    EXPECT_NE(d.lines[0].find("m.pbrt:3:1: mask \"lonely\" is not used by any Edit"), std::string::npos) << d.lines[0];
}

TEST(MaskDiskCache, ReturnsWhatWasStoredAndMissesOnChangedInputsOrCorruption) {
    std::string dir = test::TempDir("mask-cache");
    setenv("BENDRT_CACHE_DIR", dir.c_str(), 1);
    EXPECT_EQ(MaskDiskCache::Directory(), dir + "/masks");
    test::WriteFile(dir + "/strokes.png", "stroke bytes v1");
    const std::string k1 = MaskDiskCache::Key({"pushpins v1", ReadFileBytes(dir + "/strokes.png"), "seed 1"});
    EXPECT_FALSE(MaskDiskCache::Load(k1));
    MaskImage m{3, 2, {0, 0.25f, 0.5f, 0.75f, 1, 0.125f}};
    MaskDiskCache::Store(k1, m);
    auto back = MaskDiskCache::Load(k1);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->width, 3);
    EXPECT_EQ(back->height, 2);
    EXPECT_EQ(back->alpha, m.alpha);
    // Any change of an input is another key.
    test::WriteFile(dir + "/strokes.png", "stroke bytes v2");
    EXPECT_NE(MaskDiskCache::Key({"pushpins v1", ReadFileBytes(dir + "/strokes.png"), "seed 1"}), k1);
    EXPECT_NE(MaskDiskCache::Key({"pushpins v1", "a", "bc"}), MaskDiskCache::Key({"pushpins v1", "ab", "c"}));
    // A truncated or out-of-range entry is a miss, not garbage.
    const std::string file = dir + "/masks/" + k1 + ".mask";
    std::filesystem::resize_file(file, std::filesystem::file_size(file) - 4);
    EXPECT_FALSE(MaskDiskCache::Load(k1));
    MaskDiskCache::Store(k1, MaskImage{1, 1, {0.5f}});
    {
        std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(16);
        float bad = 7;
        f.write(reinterpret_cast<const char *>(&bad), 4);
    }
    EXPECT_FALSE(MaskDiskCache::Load(k1));
    setenv("BENDRT_CACHE_DIR", (test::TempRoot() + "/cache").c_str(), 1);
}

}  // namespace
}  // namespace bendrt
