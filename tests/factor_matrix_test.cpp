// FactorMatrix and the BTF evaluation kernels: both kernel sets (AVX2/F16C and portable) and
// both precisions against double-precision sums; a loaded (memory-mapped, half) BTF against the
// same file read and converted to floats by ReadBtfFile; the two-step evaluation against the
// one-step; load errors; edits of a mapped BTF leave the file's mapping untouched; interleaving
// releases the mapping's pages block by block.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/mapped_file.h"
#include "materials/btf/dfmf_btf.h"
#include "materials/btf/dome1_sampling.h"
#include "core/rng.h"
#include "core/sampling.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

struct KernelSet {
    bool portable;
};

class FactorKernelsTest : public ::testing::TestWithParam<KernelSet> {
  protected:
    void SetUp() override { ForcePortableFactorKernels(GetParam().portable); }
    void TearDown() override { ForcePortableFactorKernels(false); }
};

TEST_P(FactorKernelsTest, WeightedRowsMatchDoubleSums) {
    RNG rng(7);
    for (uint32_t k : {1u, 5u, 8u, 13u, 64u, 100u}) {
        const size_t rows = 40;
        std::vector<float> v(rows * k);
        for (float &x : v) x = rng.Uniform() * 2 - 1;
        for (auto scalar : {FactorMatrix::Scalar::Half, FactorMatrix::Scalar::Float})
            for (bool interleaved : {false, true}) {
            FactorMatrix m = FactorMatrix::FromFloats(v, rows, k, scalar);
            if (interleaved) {  // between two others (k 3 and 11): no kernel may read its neighbours
                std::vector<float> a(rows * 3, 1e6f), b(rows * 11, -1e6f);
                FactorMatrix before = FactorMatrix::FromFloats(a, rows, 3, scalar), after = FactorMatrix::FromFloats(b, rows, 11, scalar);
                m = InterleaveRows({&before, &m, &after})[1];
                ASSERT_EQ(m.Pitch(), (3 + k + 11) * m.ScalarBytes());
            }
            std::vector<float> s(k);
            for (float &x : s) x = rng.Uniform() * 2 - 1;
            for (int n = 1; n <= 9; ++n) {
                size_t idx[9];
                float w[9];
                for (int i = 0; i < n; ++i) idx[i] = size_t(rng.Uniform() * rows) % rows, w[i] = rng.Uniform();
                std::vector<float> sum(k);
                WeightedRowSum(m, idx, w, n, sum.data());
                double dot = 0;
                for (uint32_t j = 0; j < k; ++j) {
                    double e = 0;
                    for (int i = 0; i < n; ++i) e += double(w[i]) * m.At(idx[i], j);  // At: the stored value
                    ASSERT_NEAR(sum[j], e, 1e-5) << "k " << k << " n " << n << " j " << j;
                    dot += e * s[j];
                }
                EXPECT_NEAR(WeightedRowsDot(m, idx, w, n, s.data()), dot, 1e-4 * (1 + std::abs(dot))) << k << " " << n;
            }
            // Half storage rounds as the DFMF writer does.
            for (size_t i = 0; i < v.size(); ++i)
                ASSERT_EQ(m.At(i / k, uint32_t(i % k)),
                          scalar == FactorMatrix::Scalar::Half ? HalfToFloat(FloatToHalf(v[i])) : v[i]);
            }
    }
}

TEST_P(FactorKernelsTest, ColumnsRoundTrip) {
    std::vector<float> v(30 * 7);
    for (size_t i = 0; i < v.size(); ++i) v[i] = float(i) * 0.25f - 9;
    FactorMatrix m = FactorMatrix::FromFloats(v, 30, 7, FactorMatrix::Scalar::Half);
    auto cols = m.Columns();
    ASSERT_EQ(cols.size(), 7u);
    std::vector<const float *> p;
    for (auto &c : cols) p.push_back(c.data());
    FactorMatrix back = FactorMatrix::FromColumns(p, 30, FactorMatrix::Scalar::Half);
    EXPECT_EQ(back.ToFloats(), m.ToFloats());
    std::vector<float> c3(30);
    m.Column(3, c3.data());
    EXPECT_EQ(c3, cols[3]);
}

TEST(FactorKernels, NonFiniteValuesAreFound) {
    std::vector<uint16_t> h(1000, FloatToHalf(0.5f));
    EXPECT_EQ(FirstNonFinite(h.data(), h.size(), FactorMatrix::Scalar::Half), h.size());
    h[777] = 0x7c00;  // +inf
    h[901] = 0x7e00;  // NaN
    EXPECT_EQ(FirstNonFinite(h.data(), h.size(), FactorMatrix::Scalar::Half), 777u);
    std::vector<float> f(600000, 1.f);
    f[500001] = std::nanf("");
    EXPECT_EQ(FirstNonFinite(f.data(), f.size(), FactorMatrix::Scalar::Float), 500001u);
}

// A random half DFMF over the Dome 1 sampling (k 9/5/4: every kernel tail), colour model 11.
BtfFile RandomHalfBtf(int w, int h) {
    BtfFile b;
    b.views = b.lights = Dome1Directions();
    b.width = w;
    b.height = h;
    RNG rng(3);
    const uint32_t ks[3] = {9, 5, 4};
    for (int c = 0; c < 3; ++c) {
        BtfFactors f;
        f.scalarSize = 2;
        f.k = ks[c];
        f.rows = 151 * 151;
        f.cols = uint32_t(w * h);
        f.S.assign(f.k, 1.f);
        f.U.resize(size_t(f.rows) * f.k);
        f.SxV.resize(size_t(f.cols) * f.k);
        for (float &x : f.U) x = (rng.Uniform() - 0.5f) * 0.2f;
        for (float &x : f.SxV) x = (rng.Uniform() - 0.5f) * (c == 0 ? 2.f : 0.5f);
        b.channels.push_back(std::move(f));
    }
    return b;
}

TEST_P(FactorKernelsTest, LoadedHalfBtfEvaluatesAsTheFloatReadOfTheSameFile) {
    const std::string dir = test::TempDir("factor-load");
    WriteDfmfFile(dir + "/r.btf", RandomHalfBtf(6, 5));
    std::shared_ptr<DfmfBtf> mapped = DfmfBtf::Load(dir + "/r.btf");
    DfmfBtf floats(ReadBtfFile(dir + "/r.btf"));  // ReadBtfFile converts the halves exactly
    EXPECT_EQ(mapped->U(0).Type(), FactorMatrix::Scalar::Half);
    EXPECT_EQ(floats.U(0).Type(), FactorMatrix::Scalar::Float);
    RNG rng(11);
    BtfShadingPoint sp;
    for (int i = 0; i < 300; ++i) {
        Point2f st(rng.Uniform(), rng.Uniform());
        Vector3f wo = SampleUniformHemisphere({rng.Uniform(), rng.Uniform()});
        mapped->Prepare(st, wo, &sp);
        for (int j = 0; j < 3; ++j) {
            Vector3f wi = SampleUniformHemisphere({rng.Uniform(), rng.Uniform()});
            RGB a = mapped->Eval(sp, wi), b = floats.Eval(st, wi, wo), c = mapped->Eval(st, wi, wo);
            for (int ch = 0; ch < 3; ++ch) {
                ASSERT_NEAR(a[ch], b[ch], 1e-4f * (1 + b[ch])) << i;
                ASSERT_EQ(a[ch], c[ch]);  // two steps = one step
            }
        }
    }
    // The channels' rows are interleaved (what one evaluation reads lies side by side) ...
    EXPECT_EQ(mapped->U(0).Pitch(), mapped->U(0).RowBytes() + mapped->U(1).RowBytes() + mapped->U(2).RowBytes());
    EXPECT_EQ(mapped->SxV(1).Row(0), static_cast<const uint8_t *>(mapped->SxV(0).Row(0)) + mapped->SxV(0).RowBytes());
    // ... and the whole file comes back byte-identical to what was written, from the values and
    // from the storage (WriteDfmf gathers the interleaved rows).
    EXPECT_EQ(EncodeDfmf(mapped->ToFile()), EncodeDfmf(ReadBtfFile(dir + "/r.btf")));
    mapped->WriteDfmf(dir + "/w.btf");
    EXPECT_EQ(test::ReadFile(dir + "/w.btf"), test::ReadFile(dir + "/r.btf"));
}

INSTANTIATE_TEST_SUITE_P(Kernels, FactorKernelsTest, ::testing::Values(KernelSet{false}, KernelSet{true}),
                         [](const auto &info) { return info.param.portable ? "portable" : "native"; });

// The resident kB of this process's mappings of `path` (/proc/self/smaps), or -1 if none.
long MappedResidentKb(const std::string &path) {
    std::ifstream in("/proc/self/smaps");
    std::string line;
    long kb = -1;
    bool inFile = false;
    while (std::getline(in, line)) {
        if (!line.empty() && std::isxdigit(static_cast<unsigned char>(line[0])) && line.find('-') < 16) {
            inFile = line.size() >= path.size() && line.compare(line.size() - path.size(), path.size(), path) == 0;
            continue;
        }
        if (inFile && line.rfind("Rss:", 0) == 0) kb = std::max(kb, 0L) + std::stol(line.substr(4));
    }
    return kb;
}

// Interleaving copies file-backed rows block by block and releases each block's source pages:
// the copy holds every row of every matrix exactly, and the file's mapping is no longer resident.
TEST(InterleaveRows, FileViewsAreCopiedInBlocksAndTheirPagesReleased) {
    const std::string dir = test::TempDir("interleave-release");
    const size_t rows = 20000;
    const uint32_t ks[3] = {24, 8, 16};
    std::vector<uint16_t> halves;
    RNG rng(5);
    for (uint32_t k : ks)
        for (size_t i = 0; i < rows * k; ++i) halves.push_back(FloatToHalf(rng.Uniform() - 0.5f));
    const std::string path = std::filesystem::weakly_canonical(dir + "/m.bin").string();
    test::WriteFile(path, std::string(reinterpret_cast<const char *>(halves.data()), halves.size() * 2));
    auto file = std::make_shared<MappedFile>(path);
    std::vector<FactorMatrix> views;
    size_t offset = 0;
    for (uint32_t k : ks) {
        views.push_back(FactorMatrix::FileView(file, file->Bytes().data() + offset, rows, k, FactorMatrix::Scalar::Half));
        offset += rows * k * 2;
    }
    ASSERT_EQ(FirstNonFinite(file->Bytes().data(), halves.size(), FactorMatrix::Scalar::Half), halves.size());
    ASSERT_GT(MappedResidentKb(path), long(halves.size() * 2 / 1024) * 9 / 10);  // all of it read
    std::vector<const FactorMatrix *> ms = {&views[0], &views[1], &views[2]};
    std::vector<FactorMatrix> out = InterleaveRows(ms, 64 << 10);  // 64 KB blocks: 30 of them
    EXPECT_LE(MappedResidentKb(path), 3 * 2 * 4);  // at most each matrix's first and last (shared) page
    size_t at = 0;
    for (int m = 0; m < 3; ++m) {
        EXPECT_EQ(out[size_t(m)].Pitch(), (24 + 8 + 16) * 2u);
        for (size_t r = 0; r < rows; ++r)
            for (uint32_t j = 0; j < ks[m]; ++j) ASSERT_EQ(out[size_t(m)].At(r, j), HalfToFloat(halves[at++])) << m << " " << r;
    }
    // The views still read the file (the pages come back from the page cache).
    EXPECT_EQ(views[1].At(rows - 1, 7), out[1].At(rows - 1, 7));
    EXPECT_THROW(file->Release(file->Bytes().data() + 1, file->Bytes().size()), std::logic_error);
}

TEST(DfmfBtfLoad, NonFinitePayloadAndTruncationAreErrorsNamingTheFieldAndOffset) {
    const std::string dir = test::TempDir("factor-load-errors");
    BtfFile b = RandomHalfBtf(4, 3);
    WriteDfmfFile(dir + "/ok.btf", b);
    BtfFile head = ReadBtfFile(dir + "/ok.btf", BtfRead::HeadersOnly);
    const std::string bytes = test::ReadFile(dir + "/ok.btf");
    const uint64_t at = head.channels[1].offsetSxV + 2 * 4;  // element 4 of channel 1's SxV
    std::string bad = bytes;
    bad[at] = 0x00;
    bad[at + 1] = 0x7c;  // +inf
    test::WriteFile(dir + "/bad.btf", bad);
    auto e = test::ErrorsOf([&] { DfmfBtf::Load(dir + "/bad.btf"); });
    ASSERT_EQ(e.size(), 1u);
    EXPECT_NE(e[0].find("bad.btf: byte offset " + std::to_string(at) + ": channel 1 SxV: non-finite value at element 4"),
              std::string::npos)
        << e[0];
    test::WriteFile(dir + "/cut.btf", bytes.substr(0, bytes.size() - 3));
    e = test::ErrorsOf([&] { DfmfBtf::Load(dir + "/cut.btf"); });
    ASSERT_EQ(e.size(), 1u);
    EXPECT_NE(e[0].find("cut.btf: byte offset"), std::string::npos) << e[0];
    EXPECT_NE(e[0].find("need more bytes than the file has left"), std::string::npos) << e[0];
}

TEST(DfmfBtfLoad, EditingAMappedBtfCopiesOnlyWhatChanges) {
    const std::string dir = test::TempDir("factor-load-edit");
    WriteDfmfFile(dir + "/r.btf", RandomHalfBtf(4, 4));
    std::shared_ptr<DfmfBtf> btf = DfmfBtf::Load(dir + "/r.btf");
    const RGB before = btf->Eval(Point2f(0.4f, 0.6f), Vector3f(0, 0, 1), Vector3f(0, 0, 1));
    TextureStack s = btf->EigenTextures();
    for (float &v : s.Plane(s.FindPlane("U.0"))) v *= 2;
    EditedData edited = btf->WithEditedStack(s);
    auto *out = static_cast<const DfmfBtf *>(edited.data.get());
    EXPECT_EQ(out->U(1).Row(0), btf->U(1).Row(0));    // U is shared, not copied
    EXPECT_NE(out->SxV(1).Row(0), btf->SxV(1).Row(0));  // SxV is new
    EXPECT_EQ(out->SxV(1).Type(), FactorMatrix::Scalar::Half);  // in the file's precision
    EXPECT_NE(out->Id(), btf->Id());
    for (size_t t = 0; t < 16; ++t) {
        EXPECT_EQ(out->SxV(1).At(t, 0), HalfToFloat(FloatToHalf(2 * btf->SxV(1).At(t, 0))));
        EXPECT_EQ(out->SxV(1).At(t, 1), btf->SxV(1).At(t, 1));
    }
    const RGB after = btf->Eval(Point2f(0.4f, 0.6f), Vector3f(0, 0, 1), Vector3f(0, 0, 1));
    for (int c = 0; c < 3; ++c) EXPECT_EQ(before[c], after[c]);  // the source is unchanged
}

// An edit of one group copies out and replaces that group's planes only (the others keep their
// values); the full-stack path gives the same factors.
TEST(DfmfBtfLoad, GroupEditsTouchOnlyTheirChannel) {
    const std::string dir = test::TempDir("factor-group-edit");
    WriteDfmfFile(dir + "/r.btf", RandomHalfBtf(4, 4));
    std::shared_ptr<DfmfBtf> btf = DfmfBtf::Load(dir + "/r.btf");
    const EditGroup group = btf->EditGroups()[1];  // U
    auto [stack, planes] = btf->EditStackFor(group);
    ASSERT_EQ(stack.NumPlanes(), 5);
    ASSERT_EQ(planes, (std::vector<int>{0, 1, 2, 3, 4}));
    EXPECT_EQ(stack.PlaneName(0), "U.0");
    for (int p = 0; p < stack.NumPlanes(); ++p)
        for (float &v : stack.Plane(p)) v = -v;
    EditedData partial = btf->WithEditedStack(stack);
    auto *a = static_cast<const DfmfBtf *>(partial.data.get());
    // Y and V untouched: the same values, interleaved again with the edited U channel (one run of
    // memory per texel for evaluation).
    EXPECT_EQ(a->SxV(0).ToFloats(), btf->SxV(0).ToFloats());
    EXPECT_EQ(a->SxV(2).ToFloats(), btf->SxV(2).ToFloats());
    for (int c = 0; c < 2; ++c)
        EXPECT_EQ(static_cast<const uint8_t *>(a->SxV(c).Row(0)) + a->SxV(c).RowBytes(), a->SxV(c + 1).Row(0));
    EXPECT_EQ(a->SxV(0).Pitch(), a->SxV(0).RowBytes() + a->SxV(1).RowBytes() + a->SxV(2).RowBytes());
    TextureStack all = btf->EditStack();
    for (int p : group.planes)
        for (float &v : all.Plane(p)) v = -v;
    EditedData full = btf->WithEditedStack(all);
    auto *b = static_cast<const DfmfBtf *>(full.data.get());
    for (int c = 0; c < 3; ++c) EXPECT_EQ(a->SxV(c).ToFloats(), b->SxV(c).ToFloats()) << c;
    EXPECT_EQ(a->SxV(1).At(3, 2), -btf->SxV(1).At(3, 2));
    TextureStack missing(4, 4, 0);
    missing.AddPlane("U.0", std::vector<float>(16, 0.f));  // U.1..U.4 missing
    EXPECT_THROW(btf->WithEditedStack(missing), std::invalid_argument);
}

}  // namespace
}  // namespace bendrt
