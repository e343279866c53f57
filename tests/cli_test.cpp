// End to end through the bendrt executable: bad input gives one clear line per error, a
// non-zero exit, no crash and no output file; good input writes EXR + PNG with metadata.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cstring>
#include <filesystem>

#include "tests/test_util.h"

namespace bendrt {
namespace {

namespace fs = std::filesystem;
using test::RunBendrt;
using test::WriteFile;

const char *kHeader = "Film \"rgb\" \"integer xresolution\" 8 \"integer yresolution\" 8\nSampler \"independent\" \"integer pixelsamples\" 1\nWorldBegin\n";

std::vector<std::string> ErrorLines(const std::string &err) {
    std::vector<std::string> r;
    std::istringstream s(err);
    std::string l;
    while (std::getline(s, l))
        if (l.rfind("Error: ", 0) == 0) r.push_back(l);
    return r;
}

// Runs `bendrt render` on a scene and checks the failure contract.
void ExpectCleanFailure(const std::string &scene, const std::string &expectedSubstring, const std::string &dir) {
    std::string out = dir + "/out.exr";
    auto r = RunBendrt("render --quiet '" + scene + "' -o '" + out + "'");
    EXPECT_EQ(r.exitCode, 1) << r.err;
    auto errs = ErrorLines(r.err);
    ASSERT_EQ(errs.size(), 1u) << r.err;
    EXPECT_NE(errs[0].find(expectedSubstring), std::string::npos) << errs[0];
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(dir + "/out.png"));
    for (const auto &e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos);
}

TEST(Cli, VersionAndHelp) {
    auto v = RunBendrt("--version");
    EXPECT_EQ(v.exitCode, 0);
    EXPECT_NE(v.out.find("bendrt "), std::string::npos);
    auto h = RunBendrt("help render");
    EXPECT_EQ(h.exitCode, 0);
    EXPECT_NE(h.out.find("--spp"), std::string::npos);
    EXPECT_NE(RunBendrt("nosuchcommand").exitCode, 0);
}

// The README's exit-code table: 0 ok, 1 user error, 2 usage, 130 interrupted (below).
TEST(Cli, ExitCodesAreTheDocumentedOnes) {
    EXPECT_EQ(RunBendrt("nosuchcommand").exitCode, 2);
    EXPECT_EQ(RunBendrt("render --no-such-option").exitCode, 2);
    EXPECT_EQ(RunBendrt("render --spp -3").exitCode, 2);
    EXPECT_EQ(RunBendrt("help nosuchtopic").exitCode, 2);
    EXPECT_EQ(RunBendrt("btf info").exitCode, 2);  // a required argument missing
    auto missing = RunBendrt("btf info /nonexistent/x.btf");
    EXPECT_EQ(missing.exitCode, 1) << missing.err;
    EXPECT_NE(missing.err.find("Error: "), std::string::npos) << missing.err;
}

// Numbers in option text are parsed whole and range-checked (no bare std::stoi escapes).
TEST(Cli, NumbersInOptionTextAreValidated) {
    const std::string dir = test::TempDir("cli-numbers");
    const std::string scene = test::SourceDir() + "/scenes/cornell.pbrt";
    for (const char *tiles : {"99999999999x2", "2x99999999999", "0x2", "65x65"}) {
        auto r = RunBendrt("render '" + scene + "' --tiles " + tiles + " -o '" + dir + "/t.exr' --quiet");
        EXPECT_EQ(r.exitCode, 1) << tiles << ": " << r.err;
        EXPECT_NE(r.err.find("Error: --tiles: \"" + std::string(tiles) + "\""), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find("stoi"), std::string::npos) << r.err;
    }
    for (const char *k : {"5x,4,4", "4,4", "4,4,4,4", "0,4,4", "4,,4", "99999999999,4,4"}) {
        auto r = RunBendrt("btf bake '" + test::Asset("knit.exr") + "' -o '" + dir + "/k.btf' --components '" + k +
                           "' --size 8 --quiet");
        EXPECT_EQ(r.exitCode, 1) << k << ": " << r.err;
        EXPECT_NE(r.err.find("--components"), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(dir + "/k.btf"));
    }
}

TEST(Cli, MalformedSceneReportsFileLineColumn) {
    std::string dir = test::TempDir("cli-malformed");
    WriteFile(dir + "/s.pbrt", std::string(kHeader) + "Shpae \"sphere\"\n");
    ExpectCleanFailure(dir + "/s.pbrt", dir + "/s.pbrt:4:1: Unknown directive: Shpae", dir);
    WriteFile(dir + "/u.pbrt", std::string(kHeader) + "Shape \"sphere\" \"float radiuss\" 2\n");
    ExpectCleanFailure(dir + "/u.pbrt", dir + "/u.pbrt:4:16: \"radiuss\": unused parameter.", dir);
}

TEST(Cli, EveryErrorOfAFileInOneRun) {
    std::string dir = test::TempDir("cli-many");
    WriteFile(dir + "/s.pbrt", std::string(kHeader) + "Shpae\nShape \"sphere\" \"float r\" 1\nInclude \"gone.pbrt\"\n");
    auto r = RunBendrt("render --quiet '" + dir + "/s.pbrt' -o '" + dir + "/o.exr'");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(ErrorLines(r.err).size(), 2u) << r.err;  // parse errors; "r" is checked after parsing succeeds
    EXPECT_FALSE(fs::exists(dir + "/o.exr"));
}

TEST(Cli, MissingMeshAndMalformedPly) {
    std::string dir = test::TempDir("cli-ply");
    WriteFile(dir + "/missing.pbrt", std::string(kHeader) + "Shape \"plymesh\" \"string filename\" \"nope.ply\"\n");
    ExpectCleanFailure(dir + "/missing.pbrt", "nope.ply: cannot open file", dir);
    WriteFile(dir + "/bad.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                                "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                "end_header\n\x01\x02");
    WriteFile(dir + "/bad.pbrt", std::string(kHeader) + "Shape \"plymesh\" \"string filename\" \"bad.ply\"\n");
    ExpectCleanFailure(dir + "/bad.pbrt", "bad.ply: element \"vertex\" claims 3 entries, more than the file can hold", dir);
    WriteFile(dir + "/hdr.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty flot x\nend_header\n");
    WriteFile(dir + "/hdr.pbrt", std::string(kHeader) + "Shape \"plymesh\" \"string filename\" \"hdr.ply\"\n");
    ExpectCleanFailure(dir + "/hdr.pbrt", "hdr.ply:4: unknown property type \"flot\"", dir);
}

std::string AssimpGltfDir() { return std::string(BENDRT_TESTDATA_DIR) + "/assimp-testmodels/usr/share/assimp/models/glTF2"; }

TEST(Cli, MalformedGltfFromAssimpTestModels) {
    ASSERT_TRUE(fs::exists(AssimpGltfDir())) << "run scripts/setup.sh: it extracts Debian's assimp-testmodels to "
                                             << AssimpGltfDir();
    const std::vector<std::string> files = {
        "IndexOutOfRange/IndexOutOfRange.gltf", "IndexOutOfRange/AllIndicesOutOfRange.gltf",
        "wrongTypes/badArray.gltf", "wrongTypes/badExtension.gltf", "wrongTypes/badNumber.gltf",
        "wrongTypes/badObject.gltf", "wrongTypes/badString.gltf", "wrongTypes/badUint.gltf",
        "MissingBin/BoxTextured.gltf", "BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb",
        "SchemaFailures/sceneWrongType.gltf", "RecursiveNodes/RecursiveNodes.gltf", "IncorrectVertexArrays/Cube.gltf"};
    std::string dir = test::TempDir("cli-gltf");
    for (const auto &f : files) {
        SCOPED_TRACE(f);
        std::string path = AssimpGltfDir() + "/" + f;
        ASSERT_TRUE(fs::exists(path));
        WriteFile(dir + "/g.pbrt", std::string(kHeader) + "Shape \"gltf\" \"string filename\" \"" + path + "\"\n");
        ExpectCleanFailure(dir + "/g.pbrt", path + ": ", dir);
    }
}

TEST(Cli, RendersEXRAndPNGWithMetadata) {
    std::string dir = test::TempDir("cli-ok");
    WriteFile(dir + "/s.pbrt", std::string(kHeader) + "LightSource \"infinite\" \"rgb L\" [0.5 0.5 0.5]\n");
    auto r = RunBendrt("render --quiet --spp 2 --seed 7 '" + dir + "/s.pbrt' -o '" + dir + "/img/out.exr'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    ASSERT_TRUE(fs::exists(dir + "/img/out.exr"));
    ASSERT_TRUE(fs::exists(dir + "/img/out.png"));
    auto in = OIIO::ImageInput::open(dir + "/img/out.exr");
    ASSERT_TRUE(in);
    const auto &spec = in->spec();
    EXPECT_EQ(spec.width, 8);
    EXPECT_EQ(spec.get_string_attribute("bendrt:spp"), "2");
    EXPECT_EQ(spec.get_string_attribute("bendrt:seed"), "7");
    EXPECT_NE(spec.get_string_attribute("bendrt:scene").find("s.pbrt"), std::string::npos);
    EXPECT_FALSE(spec.get_string_attribute("bendrt:renderTimeSeconds").empty());
    std::vector<float> px(8 * 8 * 3);
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, px.data()));
    // The light seen directly; spectral colour noise at 2 spp averages out over the image.
    double mean = 0;
    for (float v : px) mean += v / px.size();
    EXPECT_NEAR(mean, 0.5, 0.02);
}

TEST(Cli, PngOutputNameGetsTheSrgbImageOnly) {
    std::string dir = test::TempDir("cli-png");
    WriteFile(dir + "/s.pbrt", std::string(kHeader) + "LightSource \"infinite\" \"rgb L\" [0.5 0.5 0.5]\n");
    auto r = RunBendrt("render --quiet '" + dir + "/s.pbrt' -o '" + dir + "/x.png'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_FALSE(fs::exists(dir + "/x.exr"));
    auto in = OIIO::ImageInput::open(dir + "/x.png");
    ASSERT_TRUE(in);
    uint8_t px[8 * 8 * 3];
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px));
    // sRGB encoding of 0.5 is 0.7354 -> 188; pixels carry spectral colour noise, so the decoded
    // mean is checked.
    double mean = 0;
    for (uint8_t v : px) mean += SRGBToLinear(v / 255.f) / sizeof px;
    EXPECT_NEAR(mean, 0.5, 0.02);
}

TEST(Cli, SameSeedGivesBitIdenticalExrPixelsWithOneAndTwoThreads) {
    std::string dir = test::TempDir("cli-det");
    std::string scene = test::SourceDir() + "/scenes/cornell.pbrt";
    std::vector<std::vector<float>> images;
    for (int threads : {1, 2}) {
        std::string out = dir + "/t" + std::to_string(threads) + ".exr";
        auto r = RunBendrt("render --quiet --spp 2 --seed 5 --threads " + std::to_string(threads) +
                           " --crop 0.2 0.5 0.2 0.5 '" + scene + "' -o '" + out + "'");
        ASSERT_EQ(r.exitCode, 0) << r.err;
        auto in = OIIO::ImageInput::open(out);
        ASSERT_TRUE(in);
        std::vector<float> px(size_t(in->spec().width) * in->spec().height * 3);
        ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, px.data()));
        images.push_back(px);
    }
    ASSERT_EQ(images[0].size(), images[1].size());
    EXPECT_EQ(std::memcmp(images[0].data(), images[1].data(), images[0].size() * sizeof(float)), 0);
}

TEST(Cli, CropWritesTheDataWindow) {
    std::string dir = test::TempDir("cli-crop");
    WriteFile(dir + "/s.pbrt", std::string(kHeader) + "LightSource \"infinite\" \"rgb L\" [1 1 1]\n");
    auto r = RunBendrt("render --quiet --crop 0.5 1 0 0.25 '" + dir + "/s.pbrt' -o '" + dir + "/c.exr'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto in = OIIO::ImageInput::open(dir + "/c.exr");
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().x, 4);
    EXPECT_EQ(in->spec().width, 4);
    EXPECT_EQ(in->spec().height, 2);
    EXPECT_EQ(in->spec().full_width, 8);
    EXPECT_NE(RunBendrt("render --quiet --crop 0.5 0.2 0 1 '" + dir + "/s.pbrt'").exitCode, 0);
}

TEST(Cli, InterruptWritesPartialAndNeverTheFinalName) {
    std::string dir = test::TempDir("cli-int");
    std::string scene = test::SourceDir() + "/scenes/cornell.pbrt";
    auto r = RunBendrt("render --quiet --spp 4096 --threads 1 '" + scene + "' -o '" + dir + "/c.exr' & pid=$!; sleep 2.5; "
                       "kill -INT $pid; wait $pid; exit $?");
    EXPECT_EQ(r.exitCode, 130) << r.err;
    EXPECT_TRUE(fs::exists(dir + "/c.partial.exr"));
    EXPECT_FALSE(fs::exists(dir + "/c.exr"));
    EXPECT_FALSE(fs::exists(dir + "/c.png"));
}

TEST(Cli, BsdfPrintsValuePdfAndAlbedo) {
    std::string dir = test::TempDir("cli-bsdf");
    WriteFile(dir + "/m.pbrt", "WorldBegin\nMakeNamedMaterial \"white\" \"string type\" \"diffuse\" "
                               "\"rgb reflectance\" [0.5 0.25 1]\n");
    std::string base = "bsdf '" + dir + "/m.pbrt' --material white --wo 0 1 1 ";
    auto f = RunBendrt(base + "--wi 1 0 1");
    ASSERT_EQ(f.exitCode, 0) << f.err;
    float r, g, b;
    ASSERT_EQ(std::sscanf(f.out.c_str(), "%f %f %f", &r, &g, &b), 3) << f.out;
    EXPECT_NEAR(r, 0.5f / Pi, 1e-6);
    EXPECT_NEAR(g, 0.25f / Pi, 1e-6);
    EXPECT_NEAR(b, 1 / Pi, 1e-6);
    auto pdf = RunBendrt(base + "--wi 0 0 2 --pdf");
    EXPECT_NEAR(std::stof(pdf.out), 1 / Pi, 1e-6);  // cosine-weighted: cos(0)/pi
    auto albedo = RunBendrt(base + "--albedo --samples 20000");
    ASSERT_EQ(std::sscanf(albedo.out.c_str(), "%f %f %f", &r, &g, &b), 3) << albedo.out;
    EXPECT_NEAR(r, 0.5f, 1e-5);  // cosine sampling of a Lambertian lobe has zero variance
    auto missing = RunBendrt("bsdf '" + dir + "/m.pbrt' --material nope --wi 0 0 1");
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_NE(missing.err.find("no named material \"nope\" (defined: white)"), std::string::npos) << missing.err;
}

TEST(Cli, EnvmapSkyIsAnEquirectWithTheSunWhereAsked) {
    std::string dir = test::TempDir("cli-sky");
    auto r = RunBendrt("envmap sky -o '" + dir + "/sky.exr' --width 128 --sun-elevation 30 --sun-azimuth 90 --sun-size 5");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto in = OIIO::ImageInput::open(dir + "/sky.exr");
    ASSERT_TRUE(in);
    ASSERT_EQ(in->spec().width, 128);
    ASSERT_EQ(in->spec().height, 64);
    std::vector<float> px(128 * 64 * 3);
    in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, px.data());
    int best = 0;
    for (int i = 0; i < 128 * 64; ++i)
        if (px[i * 3] > px[best * 3]) best = i;
    // Row 0 is the zenith: elevation 30 degrees is theta 60 degrees -> row 64 * 60/180; azimuth
    // 90 degrees -> column 128 / 4.
    EXPECT_NEAR(best / 128, 64 * 60 / 180.0, 2);
    EXPECT_NEAR(best % 128, 32, 2);
    EXPECT_GT(px[(0 * 128 + 10) * 3 + 2], px[(0 * 128 + 10) * 3]);  // zenith: blue over red
    EXPECT_NE(RunBendrt("envmap clouds -o '" + dir + "/x.exr'").exitCode, 0);
}

TEST(Cli, EmbeddedDemoSceneRendersWithoutAFile) {
    std::string dir = test::TempDir("cli-demo");
    auto r = RunBendrt("render --quiet --spp 1 --crop 0.45 0.55 0.45 0.55 -o '" + dir + "/demo.exr'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir + "/demo.exr"));
}

}  // namespace
}  // namespace bendrt
