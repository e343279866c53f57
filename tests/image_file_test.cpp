// ReadImageFile / WriteImageFile (OpenEXR and libpng directly, the rest through the on-demand
// library) against OpenImageIO, the reader the project used before, as the independent
// reference: pixels, channel names and order, data windows, attributes, bit depths; errors; and
// that the bendrt binary links neither OpenImageIO nor OpenCV's slow-loading modules.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/image_file.h"
#include "core/rng.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

struct OiioImage {
    OIIO::ImageSpec spec;
    std::vector<float> pixels;
};

OiioImage ReadWithOiio(const std::string &path, bool unassociated = false) {
    OIIO::ImageSpec config;
    if (unassociated) config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    EXPECT_TRUE(in) << OIIO::geterror();
    OiioImage r;
    r.spec = in->spec();
    r.pixels.resize(size_t(r.spec.width) * r.spec.height * r.spec.nchannels);
    EXPECT_TRUE(in->read_image(0, 0, 0, r.spec.nchannels, OIIO::TypeDesc::FLOAT, r.pixels.data()));
    return r;
}

void WriteWithOiio(const std::string &path, const OIIO::ImageSpec &spec, const std::vector<float> &px) {
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(path, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, px.data()));
    ASSERT_TRUE(out->close());
}

std::vector<float> Random(size_t n, uint64_t seed, float scale = 1) {
    RNG rng(seed);
    std::vector<float> v(n);
    for (float &x : v) x = rng.Uniform() * scale;
    return v;
}

TEST(ImageFile, ExrWrittenHereReadsInOpenImageIOWithWindowsNamesAndAttributes) {
    const std::string dir = test::TempDir("image-file-exr");
    ImageFile img;
    img.width = 5;
    img.height = 3;
    img.channels = 5;
    img.x = 2;
    img.y = 1;
    img.fullWidth = 9;
    img.fullHeight = 6;
    img.channelNames = {"R", "G", "B", "albedo.R", "depth"};
    img.pixels = Random(5 * 3 * 5, 1, 10);
    img.strings["bendrt:scene"] = "a.pbrt";
    img.floats["mmPerTexel"] = 0.25f;
    WriteImageFile(dir + "/a.exr", img);
    OiioImage o = ReadWithOiio(dir + "/a.exr");
    EXPECT_EQ(o.spec.width, 5);
    EXPECT_EQ(o.spec.x, 2);
    EXPECT_EQ(o.spec.y, 1);
    EXPECT_EQ(o.spec.full_width, 9);
    EXPECT_EQ(o.spec.full_height, 6);
    EXPECT_EQ(o.spec.get_string_attribute("bendrt:scene"), "a.pbrt");
    EXPECT_FLOAT_EQ(o.spec.get_float_attribute("mmPerTexel"), 0.25f);
    EXPECT_EQ(o.spec.get_string_attribute("compression"), "zip");
    ImageFile back = ReadImageFile(dir + "/a.exr");
    ASSERT_EQ(back.channelNames.size(), 5u);
    for (int c = 0; c < 5; ++c) {
        ASSERT_EQ(back.channelNames[size_t(c)], o.spec.channelnames[size_t(c)]);
        const int src = int(std::find(img.channelNames.begin(), img.channelNames.end(), back.channelNames[size_t(c)]) -
                            img.channelNames.begin());
        for (int p = 0; p < 15; ++p) {
            EXPECT_EQ(o.pixels[size_t(p) * 5 + c], img.pixels[size_t(p) * 5 + src]);
            EXPECT_EQ(back.pixels[size_t(p) * 5 + c], img.pixels[size_t(p) * 5 + src]);
        }
    }
    EXPECT_EQ(back.x, 2);
    EXPECT_EQ(back.fullHeight, 6);
    EXPECT_EQ(back.strings["bendrt:scene"], "a.pbrt");
    EXPECT_FLOAT_EQ(back.floats["mmPerTexel"], 0.25f);
}

TEST(ImageFile, ExrChannelOrderIsOpenImageIOs) {
    const std::string dir = test::TempDir("image-file-order");
    const std::vector<std::vector<std::string>> sets = {
        {"B", "G", "R", "Z", "A", "depth", "albedo.R", "albedo.G", "albedo.B", "albedo.A", "diffuse.x", "N.X", "N.Y",
         "N.Z", "rho_d.r", "Rd.0", "Rd.1", "Rd.2", "aov"},
        {"Y.0", "Y.10", "Y.2", "RY", "BY", "Y"},
        {"x", "y", "z"},
        {"Z", "Y", "X", "A", "W"},
        {"Y", "X", "real", "imag", "A", "B"},
        {"N.A", "N.Z", "N.Y", "N.X", "N.W", "N.R"},
        {"U", "V", "W", "X", "Y", "Z"},
        {"depth", "Depth", "Zback", "Z", "A", "AR", "RA"},
        {"Rs.g", "Rs.r", "Rs.b", "nu", "nv", "Rd.b", "Rd.g", "Rd.r", "alpha", "Alpha", "Green", "real", "imag"}};
    for (const auto &names : sets) {
        OIIO::ImageSpec spec(2, 2, int(names.size()), OIIO::TypeDesc::HALF);
        spec.channelnames = names;
        std::vector<float> px(4 * names.size());
        for (size_t i = 0; i < px.size(); ++i) px[i] = float(i % names.size());
        WriteWithOiio(dir + "/o.exr", spec, px);
        OiioImage o = ReadWithOiio(dir + "/o.exr");
        ImageFile ours = ReadImageFile(dir + "/o.exr");
        EXPECT_EQ(ours.stored, StoredPixels::Half);
        ASSERT_EQ(ours.channelNames, o.spec.channelnames);
        EXPECT_EQ(ours.pixels, o.pixels);
    }
}

TEST(ImageFile, TiledHalfExrFromOpenImageIOReadsTheSame) {
    const std::string dir = test::TempDir("image-file-tiled");
    OIIO::ImageSpec spec(37, 21, 3, OIIO::TypeDesc::HALF);
    spec.tile_width = spec.tile_height = 16;
    spec.x = 3;
    spec.full_width = 50;
    spec.full_height = 21;
    const std::vector<float> px = Random(37 * 21 * 3, 2, 4);
    WriteWithOiio(dir + "/t.exr", spec, px);
    OiioImage o = ReadWithOiio(dir + "/t.exr");
    ImageFile ours = ReadImageFile(dir + "/t.exr");
    EXPECT_EQ(ours.width, 37);
    EXPECT_EQ(ours.x, 3);
    EXPECT_EQ(ours.fullWidth, 50);
    EXPECT_EQ(ours.pixels, o.pixels);
}

TEST(ImageFile, PngFromOpenImageIOReadsTheSameAtEveryDepthAndLayout) {
    const std::string dir = test::TempDir("image-file-png");
    for (int channels : {1, 2, 3, 4})
        for (auto type : {OIIO::TypeDesc::UINT8, OIIO::TypeDesc::UINT16}) {
            OIIO::ImageSpec spec(13, 7, channels, type);
            std::vector<float> px = Random(13 * 7 * size_t(channels), uint64_t(channels * 10 + (type == OIIO::TypeDesc::UINT8)));
            WriteWithOiio(dir + "/p.png", spec, px);
            OiioImage o = ReadWithOiio(dir + "/p.png", /*unassociated=*/true);
            ImageFile ours = ReadImageFile(dir + "/p.png");
            EXPECT_EQ(ours.channels, channels);
            EXPECT_EQ(ours.stored, type == OIIO::TypeDesc::UINT8 ? StoredPixels::UInt8 : StoredPixels::UInt16);
            ASSERT_EQ(ours.pixels.size(), o.pixels.size());
            for (size_t i = 0; i < o.pixels.size(); ++i) ASSERT_FLOAT_EQ(ours.pixels[i], o.pixels[i]) << channels << " " << i;
        }
}

TEST(ImageFile, PngWrittenHereReadsInOpenImageIOAt8And16Bits) {
    const std::string dir = test::TempDir("image-file-png-write");
    for (auto stored : {StoredPixels::UInt8, StoredPixels::UInt16}) {
        ImageFile img;
        img.width = 9;
        img.height = 4;
        img.channels = 3;
        img.stored = stored;
        img.pixels = Random(9 * 4 * 3, 5, 1.2f);  // values above 1 clamp
        img.pixels[0] = -0.5f;
        WriteImageFile(dir + "/w.png", img);
        OiioImage o = ReadWithOiio(dir + "/w.png");
        EXPECT_EQ(o.spec.format, stored == StoredPixels::UInt8 ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::UINT16);
        const float q = stored == StoredPixels::UInt8 ? 255.f : 65535.f;
        for (size_t i = 0; i < img.pixels.size(); ++i)
            ASSERT_FLOAT_EQ(o.pixels[i], std::round(std::clamp(img.pixels[i], 0.f, 1.f) * q) / q) << i;
    }
}

TEST(ImageFile, OtherFormatsGoThroughTheOnDemandLibrary) {
    const std::string dir = test::TempDir("image-file-other");
    ImageFile img;
    img.width = 6;
    img.height = 5;
    img.channels = 3;
    img.pixels = Random(6 * 5 * 3, 9, 3);
    WriteImageFile(dir + "/f.tif", img);  // float TIFF
    ImageFile back = ReadImageFile(dir + "/f.tif");
    EXPECT_EQ(back.pixels, img.pixels);
    OiioImage o = ReadWithOiio(dir + "/f.tif");
    EXPECT_EQ(o.pixels, img.pixels);
    img.stored = StoredPixels::UInt8;
    for (float &v : img.pixels) v = std::min(v, 1.f);
    WriteImageFile(dir + "/f.jpg", img);
    back = ReadImageFile(dir + "/f.jpg");
    EXPECT_EQ(back.stored, StoredPixels::UInt8);
    EXPECT_EQ(back.width, 6);
}

TEST(ImageFile, UnreadableFilesAreErrorsNamingTheFile) {
    const std::string dir = test::TempDir("image-file-errors");
    auto e = test::ErrorsOf([&] { ReadImageFile(dir + "/missing.png"); });
    ASSERT_EQ(e.size(), 1u);
    EXPECT_NE(e[0].find("missing.png: cannot read image"), std::string::npos) << e[0];
    ImageFile img;
    img.width = img.height = 8;
    img.channels = 3;
    img.pixels.assign(8 * 8 * 3, 0.5f);
    WriteImageFile(dir + "/ok.png", img);
    WriteImageFile(dir + "/ok.exr", img);
    for (const char *name : {"ok.png", "ok.exr"}) {
        std::string bytes = test::ReadFile(dir + "/" + name);
        std::ofstream(dir + "/cut-" + name, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size() / 2));
        e = test::ErrorsOf([&] { ReadImageFile(dir + "/cut-" + name); });
        ASSERT_EQ(e.size(), 1u) << name;
        EXPECT_NE(e[0].find(std::string("cut-") + name + ": cannot read image"), std::string::npos) << e[0];
    }
    img.pixels.pop_back();  // the size no longer matches
    EXPECT_EQ(test::ErrorsOf([&] { WriteImageFile(dir + "/bad.png", img); }).size(), 1u);
    EXPECT_FALSE(std::filesystem::exists(dir + "/bad.png"));
}

// The point of the split: the binary itself links neither OpenImageIO nor OpenCV's
// contrib/video/codec modules (they are what made every command take half a second).
TEST(ImageFile, TheBinaryLinksNoSlowLoadingLibrary) {
    FILE *p = popen(("ldd " + std::string(BENDRT_BINARY)).c_str(), "r");
    ASSERT_TRUE(p);
    std::string out;
    char buf[512];
    while (fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
    ASSERT_NE(out.find("libopencv_core"), std::string::npos) << out;  // the check reads real ldd output
    for (const char *lib : {"libOpenImageIO", "opencv_videoio", "opencv_imgcodecs", "opencv_optflow", "opencv_ximgproc",
                            "opencv_quality", "opencv_shape", "opencv_video."})
        EXPECT_EQ(out.find(lib), std::string::npos) << lib;
}

}  // namespace
}  // namespace bendrt
