// gzip-compressed inputs as pbrt-v4 reads them: an Include of a .pbrt.gz, an Import of one, a
// .ply.gz mesh (several gzip members), each equal to the uncompressed file; corrupt or truncated
// data is an error naming the file.
#include <gtest/gtest.h>

#include <zlib.h>


#include "core/file_bytes.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

void WriteGzip(const std::string &path, const std::string &text, int members = 1) {
    std::string all;
    for (int m = 0; m < members; ++m) {
        const std::string part = text.substr(m * text.size() / members, (m + 1) * text.size() / members - m * text.size() / members);
        z_stream z{};
        ASSERT_EQ(deflateInit2(&z, 6, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY), Z_OK);
        std::string out(deflateBound(&z, uLong(part.size())) + 32, '\0');
        z.next_in = reinterpret_cast<Bytef *>(const_cast<char *>(part.data()));
        z.avail_in = uInt(part.size());
        z.next_out = reinterpret_cast<Bytef *>(out.data());
        z.avail_out = uInt(out.size());
        ASSERT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
        out.resize(out.size() - z.avail_out);
        deflateEnd(&z);
        all += out;
    }
    test::WriteFile(path, all);
}

const char kPly[] = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                    "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 5\n1 0 5\n0 1 5\n3 0 1 2\n";

TEST(GzipInput, CompressedIncludesImportsAndPlyMeshesReadAsTheirContents) {
    std::string dir = test::TempDir("gzip");
    WriteGzip(dir + "/mat.pbrt.gz", "Material \"diffuse\" \"rgb reflectance\" [0.25 0.5 0.75]\n");
    WriteGzip(dir + "/tri.ply.gz", kPly, 3);  // three concatenated gzip members
    WriteGzip(dir + "/shape.pbrt.gz", "Shape \"plymesh\" \"string filename\" \"tri.ply.gz\"\n");
    EXPECT_EQ(ReadFileBytes(dir + "/tri.ply.gz"), kPly);
    auto desc = ParseSceneString("WorldBegin\nInclude \"mat.pbrt.gz\"\nImport \"shape.pbrt.gz\"\n", "g.pbrt", dir);
    RenderScene scene(desc, RenderOptions{});
    auto hit = scene.Intersect(Ray({0.2f, 0.2f, 0}, {0, 0, 1}));
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->p.z, 5, 1e-5);
    EXPECT_NE(hit->material->ToString().find("0.25"), std::string::npos) << hit->material->ToString();
}

TEST(GzipInput, CorruptOrTruncatedDataIsAnErrorNamingTheFile) {
    std::string dir = test::TempDir("gzip-bad");
    WriteGzip(dir + "/ok.pbrt.gz", std::string(4000, '#') + "\nWorldBegin\n");
    std::string bytes = test::ReadFile(dir + "/ok.pbrt.gz");
    test::WriteFile(dir + "/truncated.pbrt.gz", bytes.substr(0, bytes.size() / 2));
    std::string flipped = bytes;
    flipped[bytes.size() / 2] ^= 0x5a;
    test::WriteFile(dir + "/corrupt.pbrt.gz", flipped);
    for (const char *f : {"truncated.pbrt.gz", "corrupt.pbrt.gz"}) {
        auto r = test::RunBendrt(std::string("render '") + dir + "/" + f + "' -o '" + dir + "/o.exr'");
        EXPECT_EQ(r.exitCode, 1) << f;
        EXPECT_NE(r.err.find(dir + "/" + f + ": corrupt or truncated gzip data"), std::string::npos) << r.err;
    }
    EXPECT_NO_THROW(ReadFileBytes(dir + "/ok.pbrt.gz"));
}

}  // namespace
}  // namespace bendrt
