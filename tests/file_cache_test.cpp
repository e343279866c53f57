// The one file cache (core/file_cache.h) and its four users: a value is reused while its file is
// unchanged and read again once the file's size or modification time changes (a long-lived
// process sees an edited file); errors are never cached.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/file_cache.h"
#include "materials/measured/measured_brdf.h"
#include "materials/svbrdf_exr.h"
#include "materials/textures/btf_texture.h"
#include "materials/textures/image.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

namespace fs = std::filesystem;

// Moves the file's modification time by `seconds` (a rewrite within one clock tick can keep it).
void Touch(const std::string &path, int seconds) {
    fs::last_write_time(path, fs::last_write_time(path) + std::chrono::seconds(seconds));
}

TEST(FileCache, ReusesUntilTheFileChangesAndNeverCachesErrors) {
    const std::string dir = test::TempDir("file_cache");
    const std::string path = dir + "/value.txt";
    FileCache<std::string> cache;
    int loads = 0;
    auto load = [&] {
        ++loads;
        return std::make_shared<const std::string>(test::ReadFile(path));
    };
    test::WriteFile(path, "first");
    EXPECT_EQ(*cache.Get(path, "", load), "first");
    EXPECT_EQ(*cache.Get(path, "", load), "first");
    EXPECT_EQ(loads, 1);
    EXPECT_EQ(*cache.Get(path, "other variant", load), "first");
    EXPECT_EQ(loads, 2);

    test::WriteFile(path, "secon");  // same size: only the time tells
    Touch(path, 5);
    EXPECT_EQ(*cache.Get(path, "", load), "secon");
    EXPECT_EQ(loads, 3);
    test::WriteFile(path, "a longer third");
    EXPECT_EQ(*cache.Get(path, "", load), "a longer third");
    EXPECT_EQ(loads, 4);

    int failures = 0;
    auto failing = [&]() -> std::shared_ptr<const std::string> {
        ++failures;
        throw std::runtime_error("unreadable");
    };
    EXPECT_THROW(cache.Get(dir + "/missing.txt", "", failing), std::runtime_error);
    EXPECT_THROW(cache.Get(dir + "/missing.txt", "", failing), std::runtime_error);
    EXPECT_EQ(failures, 2);
}

TEST(FileCache, ImagesAreReadAgainWhenTheirFileChanges) {
    const std::string path = test::TempDir("file_cache_image") + "/grey.exr";
    test::WriteImagePixels(path, 2, 2, 1, std::vector<float>(4, 0.25f));
    auto a = ReadImageCached(path, ColorEncoding::Linear);
    EXPECT_EQ(ReadImageCached(path, ColorEncoding::Linear), a);
    EXPECT_FLOAT_EQ(a->GetChannel(0, 0, 0), 0.25f);
    test::WriteImagePixels(path, 2, 2, 1, std::vector<float>(4, 0.75f));
    Touch(path, 5);
    auto b = ReadImageCached(path, ColorEncoding::Linear);
    EXPECT_FLOAT_EQ(b->GetChannel(0, 0, 0), 0.75f);
}

TEST(FileCache, SvbrdfMapsAreReadAgainWhenTheirFileChanges) {
    const std::string path = test::TempDir("file_cache_svbrdf") + "/maps.exr";
    auto write = [&](float rd) {
        TextureStack s(2, 2, 0.1f);
        for (const char *n : {"Rd.R", "Rd.G", "Rd.B"}) s.AddPlane(n, std::vector<float>(4, rd));
        for (const char *n : {"Rs.R", "Rs.G", "Rs.B"}) s.AddPlane(n, std::vector<float>(4, 0.1f));
        for (const char *n : {"nu", "nv"}) s.AddPlane(n, std::vector<float>(4, 10.f));
        WriteSvbrdfExr(path, SvbrdfMaps(std::move(s)));
        Touch(path, int(rd * 100));
    };
    write(0.2f);
    auto a = ReadSvbrdfExrCached(path);
    EXPECT_EQ(ReadSvbrdfExrCached(path), a);
    EXPECT_FLOAT_EQ(a->Stack().Plane(a->Stack().FindPlane("Rd.R"))[0], 0.2f);
    write(0.4f);
    auto b = ReadSvbrdfExrCached(path);
    EXPECT_FLOAT_EQ(b->Stack().Plane(b->Stack().FindPlane("Rd.R"))[0], 0.4f);
}

TEST(FileCache, BtfsAndMeasuredBrdfsAreLoadedAgainWhenTheirFileChanges) {
    const std::string dir = test::TempDir("file_cache_measured");
    const std::string btf = dir + "/knit.btf", bsdf = dir + "/ggx.bsdf";
    fs::copy_file(test::Asset("knit.btf"), btf);
    fs::copy_file(test::SourceDir() + "/tests/golden/measured_ggx.bsdf", bsdf);
    auto b1 = LoadDfmfBtfCached(btf);
    auto m1 = ReadMeasuredBrdfCached(bsdf);
    EXPECT_EQ(LoadDfmfBtfCached(btf), b1);
    EXPECT_NE(LoadDfmfBtfCached(btf, true), b1);  // the nearest-direction variant is its own entry
    EXPECT_EQ(ReadMeasuredBrdfCached(bsdf), m1);
    Touch(btf, 5);
    Touch(bsdf, 5);
    EXPECT_NE(LoadDfmfBtfCached(btf), b1);
    EXPECT_NE(ReadMeasuredBrdfCached(bsdf), m1);
}

}  // namespace
}  // namespace bendrt
