// UBO2014 BTF files: writer -> reader round trips for every supported variant, the byte layout
// of the specification, every corrupted-file case, the FMF reader and the Dome 1 sampling.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "materials/btf/dome1_sampling.h"
#include "materials/btf/ubo2014_file.h"
#include "core/rng.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

// A small DFMF whose values are exactly representable at the given scalar size.
BtfFile SmallDfmf(int scalarSize, int colorModel, uint32_t version) {
    BtfFile b;
    b.meta.version = version;
    b.meta.measurementSetup = "bendrt test";
    b.meta.ppmm = 6.92f;
    b.meta.cosineFlag = 1;
    b.meta.xml = version > 2 ? "<measurement sample=\"synthetic\"/>" : "";
    b.views = {{0, 0}, {0.5f, 1}, {1, -2}};
    b.lights = {{0, 0}, {0.4f, 0.3f}};
    b.width = 4;
    b.height = 3;
    b.colorModel = colorModel;
    RNG rng(scalarSize * 10 + colorModel + version);
    const uint32_t ks[3] = {3, 2, 2};
    for (int c = 0; c < 3; ++c) {
        BtfFactors f;
        f.scalarSize = scalarSize;
        f.k = ks[c];
        f.rows = 6;
        f.cols = 12;
        auto fill = [&](std::vector<float> &v, size_t n) {
            v.resize(n);
            for (float &x : v) x = scalarSize == 2 ? HalfToFloat(FloatToHalf(rng.Uniform() - 0.5f)) : rng.Uniform() - 0.5f;
        };
        fill(f.S, f.k);
        fill(f.U, size_t(f.rows) * f.k);
        fill(f.SxV, size_t(f.cols) * f.k);
        b.channels.push_back(f);
    }
    return b;
}

std::string Write(const std::string &dir, const std::string &name, const std::vector<uint8_t> &bytes) {
    std::string path = dir + "/" + name;
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char *>(bytes.data()), std::streamsize(bytes.size()));
    return path;
}

TEST(Ubo2014, RoundTripOfEverySupportedVariant) {
    std::string dir = test::TempDir("btf-rt");
    for (uint32_t version : {1u, 2u, 3u, 4u})
        for (int size : {2, 4, 8})
            for (int model : {0, 11}) {
                SCOPED_TRACE("version " + std::to_string(version) + " scalar " + std::to_string(size) + " model " +
                             std::to_string(model));
                BtfFile b = SmallDfmf(size, model, version);
                WriteDfmfFile(dir + "/x.btf", b);
                BtfFile r = ReadBtfFile(dir + "/x.btf");
                EXPECT_EQ(r.signature, "!DFMF08FCR");
                EXPECT_EQ(r.meta.version, version);
                EXPECT_EQ(r.meta.measurementSetup, "bendrt test");
                EXPECT_EQ(r.meta.cosineFlag, version > 1 ? 1u : 0u);
                EXPECT_EQ(r.meta.xml, b.meta.xml);
                EXPECT_FLOAT_EQ(r.meta.ppmm, 6.92f);
                EXPECT_EQ(r.colorModel, model);
                ASSERT_EQ(r.views.size(), 3u);
                ASSERT_EQ(r.lights.size(), 2u);
                EXPECT_EQ(r.views[2].phi, -2.f);
                EXPECT_EQ(r.width, 4u);
                ASSERT_EQ(r.channels.size(), 3u);
                for (int c = 0; c < 3; ++c) {
                    EXPECT_EQ(r.channels[c].k, b.channels[c].k);
                    EXPECT_EQ(r.channels[c].U, b.channels[c].U);
                    EXPECT_EQ(r.channels[c].SxV, b.channels[c].SxV);
                    EXPECT_EQ(r.channels[c].S, b.channels[c].S);
                }
            }
}

template <typename T> T At(const std::vector<uint8_t> &b, size_t off) {
    T v;
    std::memcpy(&v, b.data() + off, sizeof(T));
    return v;
}

TEST(Ubo2014, ByteLayoutFollowsTheSpecification) {
    BtfFile b = SmallDfmf(2, 11, 4);
    auto bytes = EncodeDfmf(b);
    EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 10), "!DFMF08FCR");
    const uint32_t X = uint32_t(b.meta.xml.size());
    EXPECT_EQ(At<uint32_t>(bytes, 10), 291 + X);  // meta_size with version 4, XML X, names R G B
    EXPECT_EQ(At<uint32_t>(bytes, 14), 4u);
    EXPECT_EQ(std::string(reinterpret_cast<const char *>(&bytes[18])), "bendrt test");  // NUL-padded
    EXPECT_EQ(bytes[18 + 79], 0);
    EXPECT_FLOAT_EQ(At<float>(bytes, 258), 6.92f);
    EXPECT_EQ(At<uint32_t>(bytes, 274), 1u);  // cosine_flag
    EXPECT_EQ(At<uint32_t>(bytes, 278), X);   // xml_len
    size_t sampling = 10 + 291 + X;
    EXPECT_EQ(At<uint32_t>(bytes, sampling), 3u);  // nV
    EXPECT_EQ(At<uint32_t>(bytes, sampling + 12), 2u);  // nL after the first view's angles
    size_t afterSampling = sampling + 4 + 3 * (8 + 4 + 2 * 8);
    EXPECT_EQ(At<uint32_t>(bytes, afterSampling), 4u);      // width
    EXPECT_EQ(At<uint32_t>(bytes, afterSampling + 8), 0u);  // num_rotations
    size_t dfmf = afterSampling + 12;
    EXPECT_EQ(At<uint32_t>(bytes, dfmf), 3u);        // max k
    EXPECT_EQ(At<int32_t>(bytes, dfmf + 4), 11);     // color_model
    size_t ch0 = dfmf + 8 + 12 + 36;
    EXPECT_EQ(bytes[ch0], 2);                        // scalar size: half
    EXPECT_EQ(At<uint32_t>(bytes, ch0 + 1), 3u);     // k_0
    EXPECT_EQ(At<uint32_t>(bytes, ch0 + 5), 6u);     // rows = nL * nV
    EXPECT_EQ(At<uint32_t>(bytes, ch0 + 9), 12u);    // cols = W * H
    // U row-major: element (row 1, k 0) follows row 0's three components (after S[3]).
    EXPECT_EQ(HalfToFloat(At<uint16_t>(bytes, ch0 + 13 + 2 * 3 + 2 * 3)), b.channels[0].U[3]);
    // Size: everything above plus the three channels' 13-byte headers and halfs; nothing after.
    size_t expected = ch0;
    for (const auto &c : b.channels) expected += 13 + 2 * (c.k + c.rows * c.k + c.cols * c.k);
    EXPECT_EQ(bytes.size(), expected);
}

TEST(Ubo2014, CorruptedFilesAreOneClearLine) {
    std::string dir = test::TempDir("btf-bad");
    auto good = EncodeDfmf(SmallDfmf(2, 11, 4));
    auto error = [&](const std::vector<uint8_t> &bytes) {
        std::string path = Write(dir, "c.btf", bytes);
        auto e = test::ErrorsOf([&] { ReadBtfFile(path); });
        return e.size() == 1 ? e[0] : std::string("(") + std::to_string(e.size()) + " errors)";
    };
    const std::string file = dir + "/c.btf: ";
    // Truncated at several offsets: always a located error, never a crash.
    for (size_t cut : {size_t(3), size_t(12), size_t(100), size_t(290), size_t(330), size_t(400), good.size() - 1}) {
        std::vector<uint8_t> t(good.begin(), good.begin() + cut);
        std::string e = error(t);
        EXPECT_EQ(e.rfind(file, 0), 0u) << "cut at " << cut << ": " << e;
        EXPECT_NE(e.find("byte offset"), std::string::npos) << e;
    }
    auto sig = good;
    sig[1] = 'X';
    EXPECT_EQ(error(sig), file + "byte offset 0: signature: \"!XFMF08FCR\" is not a supported BTF signature "
                                 "(!DFMF08FCR, !FMF12FCER, !FMF06FCR, !FMF06FC)");
    auto meta = good;
    uint32_t bad = At<uint32_t>(good, 10) + 4;
    std::memcpy(&meta[10], &bad, 4);
    EXPECT_NE(error(meta).find("byte offset 10: meta_size:"), std::string::npos) << error(meta);
    // A count that disagrees with the length must fail before allocating anything.
    const size_t sampling = 10 + At<uint32_t>(good, 10);
    const size_t ch0 = sampling + 4 + 3 * (8 + 4 + 16) + 12 + 8 + 48;
    auto count = good;
    uint32_t huge = 1000000000u;
    std::memcpy(&count[ch0 + 5], &huge, 4);  // rows
    EXPECT_NE(error(count).find("need more bytes than the file has left"), std::string::npos) << error(count);
    auto k = good;
    std::memcpy(&k[ch0 + 1], &huge, 4);
    EXPECT_NE(error(k).find("channel 0 k:"), std::string::npos) << error(k);
    auto nan = good;
    uint16_t h = 0x7E00;
    std::memcpy(&nan[ch0 + 13 + 2 * 3 + 2 * 5], &h, 2);  // U element 5 of channel 0
    EXPECT_EQ(error(nan), file + "byte offset " + std::to_string(ch0 + 13 + 6 + 10) +
                              ": channel 0 U: non-finite value at element 5");
    auto model = good;
    int32_t m3 = 3;
    std::memcpy(&model[ch0 - 52], &m3, 4);
    EXPECT_NE(error(model).find("colour model 3 is not supported (0 = RGB and 11 = Ylog_UdivY_VdivY are)"),
              std::string::npos)
        << error(model);
    auto trailing = good;
    trailing.push_back(0);
    EXPECT_EQ(error(trailing), file + "byte offset " + std::to_string(good.size()) +
                                   ": end of data: 1 trailing bytes after the last matrix");
}

TEST(Ubo2014, ReadsFmfWithHeightMapAndLogFlag) {
    // !FMF12FCER: meta (version 4), sampling, extended header, one shared factorisation.
    BtfFile d = SmallDfmf(2, 0, 4);
    auto dfmf = EncodeDfmf(d);
    const size_t sampling = 10 + At<uint32_t>(dfmf, 10);
    const size_t afterRot = sampling + 4 + 3 * (8 + 4 + 16) + 12;
    std::vector<uint8_t> b(dfmf.begin(), dfmf.begin() + afterRot);
    std::memcpy(b.data(), "!FMF12FCER", 10);
    auto put = [&](auto v) {
        const uint8_t *p = reinterpret_cast<const uint8_t *>(&v);
        b.insert(b.end(), p, p + sizeof(v));
    };
    put(uint8_t(2));       // header_version
    put(uint32_t(1));      // dynamic range reduction: log
    put(uint32_t(2));
    put(uint32_t(1));      // height map 2 x 1
    put(FloatToHalf(0.25f));
    put(FloatToHalf(0.5f));
    const uint32_t k = 2, rows = 3 * 2 * 3, cols = 12;
    put(k);
    put(uint8_t(4));
    put(k);
    put(rows);
    put(cols);
    for (uint32_t i = 0; i < k + rows * k + cols * k; ++i) put(float(i) * 0.01f);
    std::string dir = test::TempDir("btf-fmf");
    BtfFile f = ReadBtfFile(Write(dir, "f.btf", b));
    EXPECT_EQ(f.format, BtfFormat::FMF);
    EXPECT_EQ(f.dynamicRangeReduction, 1u);
    ASSERT_EQ(f.heightMap.size(), 2u);
    EXPECT_EQ(f.heightMap[1], 0.5f);
    EXPECT_EQ(f.fmf.k, 2u);
    EXPECT_EQ(f.fmf.rows, rows);
    EXPECT_FLOAT_EQ(f.fmf.SxV.back(), float(k + rows * k + cols * k - 1) * 0.01f);
    auto info = test::RunBendrt("btf info '" + dir + "/f.btf'");
    ASSERT_EQ(info.exitCode, 0) << info.err;
    EXPECT_NE(info.out.find("format: FMF (!FMF12FCER)"), std::string::npos);
    EXPECT_NE(info.out.find("height_map: 2x1"), std::string::npos);
}

TEST(Ubo2014, InfoPrintsKeyValueLines) {
    std::string dir = test::TempDir("btf-info");
    WriteDfmfFile(dir + "/d.btf", SmallDfmf(2, 11, 4));
    auto r = test::RunBendrt("btf info '" + dir + "/d.btf'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char *line : {"format: DFMF (!DFMF08FCR)\n", "width: 4\n", "height: 3\n", "lights: 2\n", "views: 3\n",
                             "color_model: 11\n", "components: 3 2 2\n", "scalar_bytes: 2\n", "ppmm: 6.92\n",
                             "cosine_flag: 1\n"})
        EXPECT_NE(r.out.find(line), std::string::npos) << line << " in\n" << r.out;
    auto bad = test::RunBendrt("btf info '" + dir + "/none.btf'");
    EXPECT_EQ(bad.exitCode, 1);
}

TEST(Ubo2014, Dome1SamplingHas151DirectionsInFileOrder) {
    auto d = Dome1Directions();
    ASSERT_EQ(d.size(), 151u);
    EXPECT_EQ(d[0].theta, 0.f);
    EXPECT_NEAR(d[1].phi * 180 / M_PI, 15, 1e-4);
    EXPECT_NEAR(d[4].phi * 180 / M_PI, -165, 1e-4);  // 195 mapped to [-180, 180)
    EXPECT_NEAR(d[13].phi * 180 / M_PI, -180, 1e-4);
    EXPECT_NEAR(d[61].phi * 180 / M_PI, 7.5, 1e-4);
    EXPECT_NEAR(d[150].theta * 180 / M_PI, 75, 1e-4);
    EXPECT_NEAR(std::cos(d[103].theta), 0.382683, 1e-5);  // NeuMIP's z for the 67.5 degree ring
}

}  // namespace
}  // namespace bendrt

namespace bendrt {
namespace {

// Headers only: the same header as a full read, sizes still checked, payload not touched.
TEST(Ubo2014, HeadersOnlyReadsTheHeaderAndChecksSizes) {
    std::string dir = test::TempDir("btf-headers");
    BtfFile src = SmallDfmf(2, 11, 4);
    auto good = EncodeDfmf(src);
    const std::string path = Write(dir, "h.btf", good);
    BtfFile full = ReadBtfFile(path), head = ReadBtfFile(path, BtfRead::HeadersOnly);
    EXPECT_EQ(head.width, full.width);
    EXPECT_EQ(head.height, full.height);
    EXPECT_EQ(head.lights.size(), full.lights.size());
    EXPECT_EQ(head.meta.xml, full.meta.xml);
    ASSERT_EQ(head.channels.size(), 3u);
    for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(head.channels[c].k, full.channels[c].k);
        EXPECT_EQ(head.channels[c].rows, full.channels[c].rows);
        EXPECT_TRUE(head.channels[c].U.empty());
    }
    std::vector<uint8_t> cut(good.begin(), good.end() - 1);
    EXPECT_FALSE(test::ErrorsOf([&] { ReadBtfFile(Write(dir, "cut.btf", cut), BtfRead::HeadersOnly); }).empty());
    auto trailing = good;
    trailing.push_back(0);
    EXPECT_FALSE(test::ErrorsOf([&] { ReadBtfFile(Write(dir, "t.btf", trailing), BtfRead::HeadersOnly); }).empty());
}

// Half payloads of more than one conversion chunk (F16C where the CPU has it): exact values and
// the exact index of a non-finite one.
TEST(Ubo2014, LargeHalfMatricesConvertExactlyAndLocateNonFiniteValues) {
    std::string dir = test::TempDir("btf-large");
    BtfFile b = SmallDfmf(2, 11, 4);
    b.width = 600;
    b.height = 600;
    RNG rng(4);
    for (auto &f : b.channels) {
        f.cols = 600 * 600;
        f.SxV.resize(size_t(f.cols) * f.k);
        for (float &x : f.SxV) x = HalfToFloat(FloatToHalf(rng.Uniform() * 8 - 4));
    }
    auto bytes = EncodeDfmf(b);
    BtfFile back = ReadBtfFile(Write(dir, "l.btf", bytes));
    for (int c = 0; c < 3; ++c) ASSERT_EQ(back.channels[c].SxV, b.channels[c].SxV) << c;
    // Channel 0's SxV starts after its S and U.
    const size_t sampling = 10 + At<uint32_t>(bytes, 10);
    const size_t ch0 = sampling + 4 + 3 * (8 + 4 + 16) + 12 + 8 + 48;
    const size_t sxv = ch0 + 13 + 2 * 3 + 2 * 6 * 3, element = 1048576 + 21;  // in the second chunk
    uint16_t inf = 0x7C00;
    std::memcpy(&bytes[sxv + 2 * element], &inf, 2);
    std::string path = Write(dir, "inf.btf", bytes);
    auto e = test::ErrorsOf([&] { ReadBtfFile(path); });
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0], path + ": byte offset " + std::to_string(sxv + 2 * element) + ": channel 0 SxV: non-finite value at element " +
                        std::to_string(element));
}

TEST(Ubo2014, HalfChannelsBeyondTheHalfRangeAreStoredAsFloats) {
    // The leading singular value of a large BTF's ln Y exceeds 65504: that channel is written
    // with 4-byte scalars (btflib's per-channel scalar size) and reads back exactly; the others
    // stay half.
    std::string dir = test::TempDir("btf-wide");
    BtfFile b = SmallDfmf(2, 11, 4);
    b.channels[0].S[0] = 123456.f;
    WriteDfmfFile(dir + "/x.btf", b);
    BtfFile r = ReadBtfFile(dir + "/x.btf");
    EXPECT_EQ(r.channels[0].scalarSize, 4);
    EXPECT_EQ(r.channels[1].scalarSize, 2);
    EXPECT_EQ(r.channels[0].S, b.channels[0].S);
    EXPECT_EQ(r.channels[0].U, b.channels[0].U);
    EXPECT_EQ(r.channels[1].SxV, b.channels[1].SxV);
}

}  // namespace
}  // namespace bendrt
