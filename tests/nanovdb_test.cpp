// NanoVDB files and the nanovdb medium. A NanoVDB file written by bendrt is read back exactly
// (every voxel of an asymmetric grid that spans several leaves and two lower nodes, the
// background beyond, the map, the bounds); trilinear sampling is checked against the formula.
// The medium converted from a uniformgrid has the closed-form transmittance through its block,
// as the uniformgrid (SampledGrid, an independent implementation) has its own. Damaged files (truncations, flipped bytes in the
// headers and node offsets) are errors naming the file, never reads outside the buffer (the
// sanitizer run checks that). That pbrt-v4's NanoVDB reads these files is checked by
// bench/pbrt_agreement on scenes/pbrt-nanovdb.pbrt (README).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/file_bytes.h"
#include "core/rng.h"
#include "renderer/media/nanovdb_grid.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

// 140 x 9 x 10 voxels from world (-1, 0.5, 2), voxel 0.05: crosses the 128-voxel lower nodes in
// x and 8-voxel leaves on every axis; values differ along each axis, so a transposed or mirrored
// read fails; a hole of zeros inside.
NanoVdbDenseGrid TestGrid(const std::string &name = "density") {
    NanoVdbDenseGrid g{name, 140, 9, 10, {}, Point3f(-1, 0.5f, 2), 0.05f};
    g.values.resize(size_t(g.nx) * g.ny * g.nz);
    for (int k = 0; k < g.nz; ++k)
        for (int j = 0; j < g.ny; ++j)
            for (int i = 0; i < g.nx; ++i) {
                const bool hole = i >= 20 && i < 40 && j < 4;
                g.values[(size_t(k) * g.ny + j) * g.nx + i] = hole ? 0.f : 1 + 0.01f * i + 0.3f * j + 7 * k;
            }
    return g;
}

std::string WriteTestFile(const std::string &dir, const std::vector<NanoVdbDenseGrid> &grids) {
    const std::string path = dir + "/t.nvdb";
    WriteNanoVdbFile(path, grids);
    return path;
}

TEST(NanoVdb, AWrittenGridReadsBackVoxelForVoxel) {
    const std::string dir = test::TempDir("nanovdb_roundtrip");
    const NanoVdbDenseGrid g = TestGrid(), t = TestGrid("temperature");
    const std::string path = WriteTestFile(dir, {g, t});
    for (const char *name : {"density", "temperature"}) {
        const std::optional<NanoVdbGrid> r = NanoVdbGrid::Read(path, name);
        ASSERT_TRUE(r) << name;
        EXPECT_TRUE(r->IsFogVolume());
        for (int k = -2; k < g.nz + 2; ++k)
            for (int j = -2; j < g.ny + 2; ++j)
                for (int i = -2; i < g.nx + 2; ++i) {
                    const bool inside = i >= 0 && j >= 0 && k >= 0 && i < g.nx && j < g.ny && k < g.nz;
                    const float want = inside ? g.values[(size_t(k) * g.ny + j) * g.nx + i] : 0.f;
                    ASSERT_EQ(r->Value(i, j, k), want) << i << " " << j << " " << k;
                }
        // Far outside the tree: the background.
        EXPECT_EQ(r->Value(100000, -5000, 7), 0.f);
        // Bounds: the active voxels' index box and its cells [i, i + 1] in world space.
        const auto &ib = r->IndexBounds();
        EXPECT_EQ(ib[0], 0);
        EXPECT_EQ(ib[3], g.nx - 1);
        EXPECT_EQ(ib[5], g.nz - 1);
        EXPECT_NEAR(r->WorldBounds().pMin.x, -1, 1e-6);
        EXPECT_NEAR(r->WorldBounds().pMax.x, -1 + 0.05 * g.nx, 1e-5);
        EXPECT_FLOAT_EQ(r->Minimum(), 1.f);
        EXPECT_FLOAT_EQ(r->Maximum(), 1 + 0.01f * 139 + 0.3f * 8 + 63);
        // The map: voxel (i, j, k) at origin + voxel size x (i, j, k).
        const Point3f p = r->WorldToIndex(Point3f(-1 + 0.05f * 12.25f, 0.5f + 0.05f * 3.5f, 2 + 0.05f * 7.75f));
        EXPECT_NEAR(p.x, 12.25f, 1e-4f);
        EXPECT_NEAR(p.y, 3.5f, 1e-4f);
        EXPECT_NEAR(p.z, 7.75f, 1e-4f);
        // Trilinear: linear in each axis away from the hole, so exact there.
        EXPECT_NEAR(r->Sample(Point3f(60.25f, 5.5f, 3.75f)), 1 + 0.01f * 60.25f + 0.3f * 5.5f + 7 * 3.75f, 1e-4f);
        // Across the boundary the value falls linearly to the background.
        EXPECT_NEAR(r->Sample(Point3f(139.5f, 2, 2)), 0.5f * g.values[(size_t(2) * g.ny + 2) * g.nx + 139], 1e-4f);
    }
    EXPECT_FALSE(NanoVdbGrid::Read(path, "velocity"));
}

// A small scene: the medium (in a sphere around the unit cube) seen head-on against a white
// emitter behind it, facing the camera.
std::string SlabScene(const std::string &medium) {
    return "LookAt 0.5 0.5 -3  0.5 0.5 0.5  0 1 0\nCamera \"orthographic\" \"float screenwindow\" [-0.3 0.3 -0.3 0.3]\n"
           "Sampler \"halton\" \"integer pixelsamples\" 64\nIntegrator \"volpath\" \"integer maxdepth\" 1\n"
           "Film \"rgb\" \"integer xresolution\" 6 \"integer yresolution\" 6\nWorldBegin\n"
           "AttributeBegin\nAreaLightSource \"diffuse\" \"rgb L\" [1 1 1]\n"
           "Shape \"trianglemesh\" \"integer indices\" [0 2 1 0 3 2] \"point3 P\" [-5 -5 3 5 -5 3 5 5 3 -5 5 3]\n"
           "AttributeEnd\n" + medium +
           "AttributeBegin\nMaterial \"interface\"\nMediumInterface \"m\" \"\"\n"
           "Translate 0.5 0.5 0.5\nShape \"sphere\" \"float radius\" 1\n"
           "AttributeEnd\n";
}

TEST(NanoVdb, TheMediumConvertedFromAUniformGridHasItsTransmittance) {
    test::CaptureDiagnostics quiet;
    const std::string dir = test::TempDir("nanovdb_medium");
    // A 16^3 uniformgrid over the unit cube, zero on its faces and 2 inside, absorbing only. Along
    // the axis the density ramps from 0 at the face sample to 2 over one cell, stays 2 for 13
    // cells and ramps back: optical depth sigma_a * 2 * 14/16 for the uniformgrid. The NanoVDB
    // medium spans its active voxels' cells (NanoVDB's world box, which pbrt-v4 uses as the
    // medium's bounds), so the ramp below the first active voxel lies outside it: 2 * 13.5/16.
    const int n = 16;
    std::string density;
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const bool face = i == 0 || j == 0 || k == 0 || i == n - 1 || j == n - 1 || k == n - 1;
                density += face ? "0 " : "2 ";
            }
    const std::string grid = "MakeNamedMedium \"m\" \"string type\" \"uniformgrid\" \"integer nx\" 16 \"integer ny\" 16 "
                             "\"integer nz\" 16 \"rgb sigma_a\" [0.5 0.5 0.5] \"rgb sigma_s\" [0 0 0] \"float density\" [" +
                             density + "]\n";
    test::WriteFile(dir + "/grid.pbrt", grid);
    const auto conv = test::RunBendrt("nanovdb convert " + dir + "/grid.pbrt --medium m -o " + dir + "/m.nvdb");
    ASSERT_EQ(conv.exitCode, 0) << conv.err;
    const auto info = test::RunBendrt("nanovdb info " + dir + "/m.nvdb");
    ASSERT_EQ(info.exitCode, 0) << info.err;
    EXPECT_NE(info.out.find("grid \"density\": fog volume, index [1 1 1]-[14 14 14]"), std::string::npos) << info.out;
    const RGB a = test::RenderSceneText(SlabScene(grid), 2, 256).Mean(0, 0, 6, 6);
    const RGB b = test::RenderSceneText(SlabScene("MakeNamedMedium \"m\" \"string type\" \"nanovdb\" \"string filename\" \"m.nvdb\" "
                                                  "\"rgb sigma_a\" [0.5 0.5 0.5] \"rgb sigma_s\" [0 0 0]\n"),
                                        2, 256, dir)
                      .Mean(0, 0, 6, 6);
    // 9216 binary (absorbed or not) samples each: sigma of the mean ~0.005.
    for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(a[c], std::exp(-0.5f * 2 * 14 / 16.f), 0.015f) << c;
        EXPECT_NEAR(b[c], std::exp(-0.5f * 2 * 13.5f / 16.f), 0.015f) << c;
    }
}

// pbrt-v4's own NanoVDB reading a file bendrt wrote (tests/golden/make_nanovdb_golden.sh, which
// keeps that file): bendrt must see the same grid in it, pixel block for pixel block.
TEST(NanoVdb, PbrtV4ReadsTheSameGrid) {
    const std::string golden = std::string(BENDRT_SOURCE_DIR) + "/tests/golden/";
    std::vector<double> want(24 * 24, -1);
    std::istringstream lines(test::ReadFile(golden + "nanovdb_plume_pbrt.txt"));
    for (std::string line; std::getline(lines, line);)
        if (!line.empty() && line[0] != '#') {
            int x, y;
            double v;
            std::istringstream(line) >> x >> y >> v;
            want.at(size_t(y * 24 + x)) = v;
        }
    for (double v : want) ASSERT_GE(v, 0) << "tests/golden/nanovdb_plume_pbrt.txt is incomplete";
    auto block = [](const std::vector<double> &img, int bx, int by) {
        return (img[size_t(2 * by * 24 + 2 * bx)] + img[size_t(2 * by * 24 + 2 * bx + 1)] +
                img[size_t((2 * by + 1) * 24 + 2 * bx)] + img[size_t((2 * by + 1) * 24 + 2 * bx + 1)]) / 4;
    };
    double mirrored = 0;  // the golden tells left from right
    for (int by = 0; by < 12; ++by)
        for (int bx = 0; bx < 12; ++bx) mirrored = std::max(mirrored, std::abs(block(want, bx, by) - block(want, 11 - bx, by)));
    ASSERT_GT(mirrored, 0.3);
    // The file pbrt-v4 read, as it was; and today's writer still writes exactly it (a change to
    // the writer must be checked against pbrt-v4 again: rerun the golden script).
    const std::string dir = test::TempDir("nanovdb_golden");
    const std::string file = ReadFileBytes(golden + "nanovdb_plume.nvdb.gz");
    test::WriteFile(dir + "/plume.nvdb", file);
    const auto conv = test::RunBendrt("nanovdb convert " + std::string(BENDRT_SOURCE_DIR) +
                                      "/scenes/nanovdb/plume-grid.pbrt --medium plume -o " + dir + "/now.nvdb");
    ASSERT_EQ(conv.exitCode, 0) << conv.err;
    EXPECT_TRUE(test::ReadFile(dir + "/now.nvdb") == file) << "the writer's output changed";
    test::CaptureDiagnostics quiet;
    const auto img = test::RenderSceneText(test::ReadFile(golden + "nanovdb_plume.pbrt"), 2, 1024, dir);
    ASSERT_EQ(img.width, 24);
    std::vector<double> got(24 * 24);
    for (size_t i = 0; i < got.size(); ++i) got[i] = img.pixels[i].Luminance();
    // 2x2 blocks of 4096 binary samples: noise ~0.008.
    for (int by = 0; by < 12; ++by)
        for (int bx = 0; bx < 12; ++bx) EXPECT_NEAR(block(got, bx, by), block(want, bx, by), 0.03) << bx << " " << by;
}

TEST(NanoVdb, DamagedFilesAreErrorsNamingTheFile) {
    const std::string dir = test::TempDir("nanovdb_damaged");
    NanoVdbDenseGrid g = TestGrid();
    g.nx = 20;  // a smaller grid: one upper, one lower node, a few leaves
    g.values.resize(size_t(g.nx) * g.ny * g.nz, 1.f);
    const std::string path = WriteTestFile(dir, {g});
    const std::string bytes = test::ReadFile(path);
    ASSERT_GT(bytes.size(), 300000u);
    auto expectError = [&](const std::string &data, const std::string &what) {
        const std::string bad = dir + "/bad.nvdb";
        std::ofstream(bad, std::ios::binary).write(data.data(), std::streamsize(data.size()));
        try {
            auto r = NanoVdbGrid::Read(bad, "density");
            if (r) (void)r->Sample(Point3f(3.5f, 2.5f, 1.5f));  // a read that passed its checks works
        } catch (const UserError &e) {
            EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << what << ": " << e.what();
            return true;
        }
        return false;
    };
    test::WriteFile(dir + "/empty.nvdb", "");
    EXPECT_FALSE(NanoVdbGrid::Read(dir + "/empty.nvdb", "density"));  // no segment, so no such grid
    EXPECT_TRUE(expectError("NanoVDB", "short header"));
    EXPECT_TRUE(expectError(std::string("NotVDB00") + bytes.substr(8), "magic"));
    for (size_t cut : {size_t(16), size_t(100), size_t(200), size_t(1000), bytes.size() / 2, bytes.size() - 1})
        EXPECT_TRUE(expectError(bytes.substr(0, cut), "truncated at " + std::to_string(cut)));
    // The grid buffer starts after the segment header, the record and the name.
    const size_t grid = 16 + 176 + std::string("density").size() + 1;
    std::string wrongType = bytes;
    wrongType[grid + 636] = 7;  // a Vec3d grid
    EXPECT_TRUE(expectError(wrongType, "grid type"));
    // Node offsets pointing anywhere: the tree's root offset, the root tile's child offset, and
    // random bytes of the headers and the upper node's table. Each read either fails with an
    // error naming the file or reads inside the buffer.
    RNG rng(7);
    const size_t tree = grid + 672, root = tree + 64, tile = root + 64;
    for (size_t at : {tree + 24, tile + 8}) {
        for (int trial = 0; trial < 20; ++trial) {
            std::string bad = bytes;
            for (int b = 0; b < 8; ++b) bad[at + size_t(b)] = char(uint8_t(rng.Uniform() * 256));
            EXPECT_TRUE(expectError(bad, "offset at " + std::to_string(at)));  // random offsets lead outside
        }
    }
    for (int trial = 0; trial < 200; ++trial) {
        std::string bad = bytes;
        const size_t at = trial < 100 ? size_t(rng.Uniform() * float(tile + 32)) : tile + 32 + 8256 + size_t(rng.Uniform() * 4096);
        bad[at] = char(uint8_t(rng.Uniform() * 256));
        expectError(bad, "byte " + std::to_string(at));
    }
    // As a scene's medium: the error is at the filename parameter.
    test::WriteFile(dir + "/bad.nvdb", bytes.substr(0, 1000));
    test::WriteFile(dir + "/s.pbrt", "WorldBegin\nMakeNamedMedium \"m\" \"string type\" \"nanovdb\"\n  \"string filename\" \"bad.nvdb\"\n"
                                     "MediumInterface \"m\" \"\"\nMaterial \"interface\"\nShape \"sphere\"\n");
    const auto r = test::RunBendrt("render " + dir + "/s.pbrt --quiet -o " + dir + "/o.exr");
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("s.pbrt:3"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("bad.nvdb"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace bendrt
