#include "materials/btf/ubo2014_file.h"

#include <algorithm>
#include <Eigen/Core>

#include <immintrin.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <memory>

#include "materials/btf/factor_matrix.h"
#include "platform/cpu_features.h"
#include "core/error.h"
#include "core/mapped_file.h"
#include "core/file_path.h"

namespace bendrt {

float HalfToFloat(uint16_t bits) { return float(Eigen::numext::bit_cast<Eigen::half>(bits)); }
uint16_t FloatToHalf(float v) { return Eigen::numext::bit_cast<uint16_t>(Eigen::half(v)); }

namespace {

// The file's halves need not be 2-byte aligned (a mapped file's fields start anywhere): loads go
// through memcpy, which compiles to a plain unaligned load.
inline uint16_t LoadHalfBits(const uint16_t *p) {
    uint16_t v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

// Half to float for n values, stopping at the first non-finite one; returns its index or n.
// F16C (checked at run time) converts 8 at a time; elsewhere Eigen's portable conversion.
__attribute__((target("f16c,avx"))) size_t HalfsToFloatsF16c(const uint16_t *in, float *out, size_t n) {
    size_t i = 0;
    for (; i + 8 <= n; i += 8) {
        __m128i h = _mm_loadu_si128(reinterpret_cast<const __m128i *>(in + i));
        _mm256_storeu_ps(out + i, _mm256_cvtph_ps(h));
        // A half is non-finite when its exponent bits are all ones.
        for (int j = 0; j < 8; ++j)
            if ((LoadHalfBits(in + i + j) & 0x7c00) == 0x7c00) return i + j;
    }
    for (; i < n; ++i) {
        uint16_t bits = LoadHalfBits(in + i);
        if ((bits & 0x7c00) == 0x7c00) return i;
        out[i] = HalfToFloat(bits);
    }
    return n;
}

size_t HalfsToFloatsPortable(const uint16_t *in, float *out, size_t n) {
    for (size_t i = 0; i < n; ++i) {
        uint16_t bits = LoadHalfBits(in + i);
        if ((bits & 0x7c00) == 0x7c00) return i;
        out[i] = HalfToFloat(bits);
    }
    return n;
}

size_t HalfsToFloats(const uint16_t *in, float *out, size_t n) {
    static const bool f16c = CpuHasF16c();
    return f16c ? HalfsToFloatsF16c(in, out, n) : HalfsToFloatsPortable(in, out, n);
}

class ByteReader {
  public:
    // headersOnly: matrices are skipped (their sizes still checked against the file).
    ByteReader(std::string path, std::string_view data, bool headersOnly = false)
        : path_(std::move(path)), data_(data), headersOnly_(headersOnly) {}
    bool HeadersOnly() const { return headersOnly_; }
    size_t Offset() const { return pos_; }
    size_t Remaining() const { return data_.size() - pos_; }
    [[noreturn]] void Fail(const std::string &field, const std::string &msg, size_t at) const {
        throw UserError(path_ + ": byte offset " + std::to_string(at) + ": " + field + ": " + msg);
    }
    void Need(size_t n, const std::string &field) const {
        if (n > Remaining())
            Fail(field, "truncated (needs " + std::to_string(n) + " bytes, " + std::to_string(Remaining()) + " left)", pos_);
    }
    template <typename T> T Get(const std::string &field) {
        Need(sizeof(T), field);
        T v;
        std::memcpy(&v, data_.data() + pos_, sizeof(T));  // little-endian host, unaligned data
        pos_ += sizeof(T);
        return v;
    }
    std::string Chars(size_t n, const std::string &field) {
        Need(n, field);
        std::string s(data_.substr(pos_, n));
        pos_ += n;
        return s;
    }
    // n scalars of `size` bytes each, converted to float and checked to be finite.
    std::vector<float> Scalars(size_t n, int size, const std::string &field) {
        size_t at = pos_;
        Need(n * size, field);
        if (headersOnly_) {
            pos_ += n * size;
            return {};
        }
        std::vector<float> v(n);
        const char *p = data_.data() + pos_;
        if (size == 2) {
            // In parallel chunks straight from the mapped file (unaligned 16-bit reads are fine on x86).
            constexpr size_t kChunk = size_t(1) << 20;
            const uint16_t *h = reinterpret_cast<const uint16_t *>(p);
            std::atomic<size_t> bad{n};
            tbb::parallel_for(size_t(0), (n + kChunk - 1) / kChunk, [&](size_t c) {
                size_t b = c * kChunk, e = std::min(n, b + kChunk);
                size_t k = HalfsToFloats(h + b, v.data() + b, e - b);
                if (k < e - b) {
                    size_t idx = b + k, cur = bad.load();
                    while (idx < cur && !bad.compare_exchange_weak(cur, idx)) {}
                }
            });
            if (const size_t i = bad.load(); i < n) Fail(field, "non-finite value at element " + std::to_string(i), at + i * size);
            pos_ += n * size;
            return v;
        }
        for (size_t i = 0; i < n; ++i, p += size) {
            if (size == 2) {
                uint16_t h;
                std::memcpy(&h, p, 2);
                v[i] = HalfToFloat(h);
            } else if (size == 4) {
                std::memcpy(&v[i], p, 4);
            } else {
                double d;
                std::memcpy(&d, p, 8);
                v[i] = float(d);
            }
            if (!std::isfinite(v[i])) Fail(field, "non-finite value at element " + std::to_string(i), at + i * size);
        }
        pos_ += n * size;
        return v;
    }
    const std::string &Path() const { return path_; }

  private:
    std::string path_;
    std::string_view data_;
    bool headersOnly_;
    size_t pos_ = 0;
};

std::string Trim(const std::string &s) { return s.substr(0, s.find('\0')); }

void ReadMeta(ByteReader &r, BtfMeta *m) {
    size_t start = r.Offset();
    uint32_t metaSize = r.Get<uint32_t>("meta_size");
    if (metaSize < 4 || metaSize > r.Remaining() + 4) r.Fail("meta_size", std::to_string(metaSize) + " exceeds the file", start);
    m->version = r.Get<uint32_t>("version");
    if (m->version < 1 || m->version > 4) r.Fail("version", "unsupported meta version " + std::to_string(m->version), start + 4);
    m->measurementSetup = Trim(r.Chars(80, "measurement_setup"));
    m->imageSensor = Trim(r.Chars(80, "image_sensor"));
    m->lightSource = Trim(r.Chars(80, "light_source"));
    m->ppmm = r.Get<float>("ppmm");
    for (float &c : m->rgbScale) c = r.Get<float>("rgb_scale_factor");
    m->cosineFlag = m->version > 1 ? r.Get<uint32_t>("cosine_flag") : 0;
    m->xml.clear();
    if (m->version > 2) {
        uint32_t n = r.Get<uint32_t>("xml_len");
        m->xml = r.Chars(n, "xml");
    }
    m->channelNames = {"R", "G", "B"};
    if (m->version > 3) {
        size_t at = r.Offset();
        uint32_t nc = r.Get<uint32_t>("num_channels");
        if (nc == 0 || nc > 64) r.Fail("num_channels", std::to_string(nc) + " channels", at);
        m->channelNames.clear();
        for (uint32_t c = 0; c < nc; ++c) {
            uint32_t len = r.Get<uint32_t>("channel_name length");
            m->channelNames.push_back(r.Chars(len, "channel_name"));
        }
    }
    if (r.Offset() - start != metaSize)
        r.Fail("meta_size", std::to_string(metaSize) + " but the block is " + std::to_string(r.Offset() - start) + " bytes",
               start);
}

void ReadSampling(ByteReader &r, BtfFile *b, bool rotations) {
    size_t at = r.Offset();
    uint32_t nV = r.Get<uint32_t>("num_views");
    if (nV == 0 || size_t(nV) * 12 > r.Remaining()) r.Fail("num_views", std::to_string(nV) + " views do not fit the file", at);
    for (uint32_t v = 0; v < nV; ++v) {
        BtfDirection d{r.Get<float>("view theta"), r.Get<float>("view phi")};
        b->views.push_back(d);
        size_t lat = r.Offset();
        uint32_t nL = r.Get<uint32_t>("num_lights");
        if (nL == 0 || size_t(nL) * 8 > r.Remaining())
            r.Fail("num_lights", std::to_string(nL) + " lights do not fit the file", lat);
        if (v > 0 && nL != b->lights.size())
            r.Fail("num_lights", "view " + std::to_string(v) + " has " + std::to_string(nL) + " lights, view 0 has " +
                                     std::to_string(b->lights.size()) + " (only a fixed light hemisphere is supported)",
                   lat);
        for (uint32_t l = 0; l < nL; ++l) {
            BtfDirection d{r.Get<float>("light theta"), r.Get<float>("light phi")};
            if (v == 0) b->lights.push_back(d);
        }
    }
    for (const auto &d : b->views)
        if (!std::isfinite(d.theta) || !std::isfinite(d.phi)) r.Fail("directions", "non-finite angle", at);
    b->width = r.Get<uint32_t>("width");
    b->height = r.Get<uint32_t>("height");
    if (b->width == 0 || b->height == 0 || b->width > 65536 || b->height > 65536)
        r.Fail("width/height", std::to_string(b->width) + "x" + std::to_string(b->height), r.Offset() - 8);
    if (rotations) {
        size_t rat = r.Offset();
        uint32_t n = r.Get<uint32_t>("num_rotations");
        if (size_t(n) * 36 > r.Remaining()) r.Fail("num_rotations", std::to_string(n) + " do not fit the file", rat);
        for (uint32_t i = 0; i < n; ++i) {
            std::array<float, 9> m;
            for (float &x : m) x = r.Get<float>("rotation");
            b->rotations.push_back(m);
        }
    }
}

BtfFactors ReadFactors(ByteReader &r, int scalarSize, uint32_t k, const std::string &what) {
    BtfFactors f;
    f.scalarSize = scalarSize;
    f.k = k;
    size_t at = r.Offset();
    f.rows = r.Get<uint32_t>(what + " rows");
    f.cols = r.Get<uint32_t>(what + " cols");
    if (k == 0 || k > std::min(f.rows, f.cols))
        r.Fail(what + " k", std::to_string(k) + " components for a " + std::to_string(f.rows) + " x " +
                                std::to_string(f.cols) + " matrix", at - 4);
    // Validate the sizes against the file before allocating anything.
    unsigned __int128 need = (unsigned __int128)(1 + uint64_t(f.rows) + f.cols) * k * scalarSize;
    if (need > r.Remaining())
        r.Fail(what, "k = " + std::to_string(k) + ", rows = " + std::to_string(f.rows) + ", cols = " +
                         std::to_string(f.cols) + " need more bytes than the file has left (" +
                         std::to_string(r.Remaining()) + ")",
               at);
    f.offsetS = r.Offset();
    f.S = r.Scalars(k, scalarSize, what + " S");
    f.offsetU = r.Offset();
    f.U = r.Scalars(size_t(f.rows) * k, scalarSize, what + " U");
    f.offsetSxV = r.Offset();
    f.SxV = r.Scalars(size_t(f.cols) * k, scalarSize, what + " SxV");
    return f;
}

int CheckScalarSize(ByteReader &r, const std::string &what) {
    size_t at = r.Offset();
    int s = r.Get<uint8_t>(what);
    if (s != 2 && s != 4 && s != 8) r.Fail(what, "scalar size " + std::to_string(s) + " (2, 4 or 8 expected)", at);
    return s;
}

}  // namespace

namespace {

// The signature at the start of the file: the format and the signature's length.
size_t ReadSignature(ByteReader &r, const std::string &path, BtfFile &b) {
    const std::string head = r.Chars(std::min<size_t>(10, r.Remaining()), "signature");
    auto starts = [&](const char *sig) { return head.compare(0, std::strlen(sig), sig) == 0; };
    size_t sigLen;
    if (starts("!DFMF08FCR")) {
        b.format = BtfFormat::DFMF;
        sigLen = 10;
    } else if (starts("!FMF12FCER")) {
        b.format = BtfFormat::FMF;
        sigLen = 10;
    } else if (starts("!FMF06FCR")) {
        b.format = BtfFormat::FMF;
        sigLen = 9;
    } else if (starts("!FMF06FC")) {
        b.format = BtfFormat::FMF;
        sigLen = 8;
    } else {
        std::string printable;
        for (char c : head) printable += std::isprint((unsigned char)c) ? c : '?';
        throw UserError(path + ": byte offset 0: signature: \"" + printable +
                        "\" is not a supported BTF signature (!DFMF08FCR, !FMF12FCER, !FMF06FCR, !FMF06FC)");
    }
    b.signature = head.substr(0, sigLen);
    return sigLen;
}

// DFMF after the sampling: the colour model and one factorised matrix per channel.
void ReadDfmfChannels(ByteReader &r, BtfFile &b, uint32_t nL, uint32_t nV, uint64_t texels) {
    r.Get<uint32_t>("num_components_max");
    size_t at = r.Offset();
    b.colorModel = r.Get<int32_t>("color_model");
    if (b.colorModel != 0 && b.colorModel != 11)
        r.Fail("color_model", "colour model " + std::to_string(b.colorModel) +
                                  " is not supported (0 = RGB and 11 = Ylog_UdivY_VdivY are)",
               at);
    for (float &x : b.colorMean) x = r.Get<float>("color_mean");
    for (float &x : b.colorTransform) x = r.Get<float>("color_transform");
    for (size_t c = 0; c < b.meta.channelNames.size(); ++c) {
        std::string what = "channel " + std::to_string(c);
        int size = CheckScalarSize(r, what + " scalar_size");
        uint32_t k = r.Get<uint32_t>(what + " k");
        size_t rat = r.Offset();
        BtfFactors f = ReadFactors(r, size, k, what);
        if (f.rows != uint64_t(nL) * nV || f.cols != texels)
            r.Fail(what, "rows x cols = " + std::to_string(f.rows) + " x " + std::to_string(f.cols) + ", expected " +
                             std::to_string(uint64_t(nL) * nV) + " x " + std::to_string(texels),
                   rat);
        b.channels.push_back(std::move(f));
    }
}

// FMF after the sampling: the FMF12 header extension (height map) and the one factorised matrix.
void ReadFmfMatrix(ByteReader &r, BtfFile &b, uint32_t nL, uint32_t nV, uint64_t texels) {
    if (b.signature == "!FMF12FCER") {
        size_t at = r.Offset();
        b.headerVersion = r.Get<uint8_t>("header_version");
        if (b.headerVersion >= 3) r.Fail("header_version", std::to_string(b.headerVersion) + " (< 3 expected)", at);
        if (b.headerVersion >= 1) b.dynamicRangeReduction = r.Get<uint32_t>("dynamic_range_reduction_method");
        if (b.headerVersion >= 2) {
            b.heightMapWidth = r.Get<uint32_t>("hm_width");
            b.heightMapHeight = r.Get<uint32_t>("hm_height");
            uint64_t n = uint64_t(b.heightMapWidth) * b.heightMapHeight;
            if (n * 2 > r.Remaining()) r.Fail("height map", "does not fit the file", r.Offset() - 8);
            b.heightMap = r.Scalars(size_t(n), 2, "height map");
        }
    }
    uint32_t k = r.Get<uint32_t>("num_components");
    int size = CheckScalarSize(r, "scalar_size");
    size_t at = r.Offset();
    uint32_t k2 = r.Get<uint32_t>("num_components (again)");
    if (k2 != k) r.Fail("num_components", std::to_string(k2) + " differs from " + std::to_string(k), at);
    size_t fat = r.Offset();
    b.fmf = ReadFactors(r, size, k, "FMF");
    uint64_t nC = b.meta.channelNames.size();
    if (b.fmf.rows != nC * nL * nV || b.fmf.cols != texels)
        r.Fail("FMF", "rows x cols = " + std::to_string(b.fmf.rows) + " x " + std::to_string(b.fmf.cols) +
                          ", expected " + std::to_string(nC * nL * nV) + " x " + std::to_string(texels),
               fat);
}

}  // namespace

BtfFile ReadBtfFile(const std::string &path, BtfRead mode) {
    std::unique_ptr<MappedFile> file;
    try {
        file = std::make_unique<MappedFile>(path);
    } catch (const UserError &e) {
        throw UserError(path + ": cannot open BTF file", e.Causes()[0]);
    }
    const bool headersOnly = mode == BtfRead::HeadersOnly;
    ByteReader r(path, file->Bytes(), headersOnly);
    BtfFile b;
    const size_t sigLen = ReadSignature(r, path, b);
    r = ByteReader(path, file->Bytes(), headersOnly);
    r.Chars(sigLen, "signature");
    ReadMeta(r, &b.meta);
    ReadSampling(r, &b, b.signature.back() == 'R');
    const uint32_t nL = uint32_t(b.lights.size()), nV = uint32_t(b.views.size());
    const uint64_t texels = uint64_t(b.width) * b.height;
    if (b.format == BtfFormat::DFMF) {
        ReadDfmfChannels(r, b, nL, nV, texels);
    } else {
        ReadFmfMatrix(r, b, nL, nV, texels);
    }
    if (r.Remaining() != 0)
        r.Fail("end of data", std::to_string(r.Remaining()) + " trailing bytes after the last matrix", r.Offset());
    return b;
}

namespace {
class ByteWriter {
  public:
    template <typename T> void Put(T v) {
        const char *p = reinterpret_cast<const char *>(&v);
        data.insert(data.end(), p, p + sizeof(T));
    }
    void Chars(const std::string &s, size_t padTo = 0) {
        data.insert(data.end(), s.begin(), s.end());
        for (size_t i = s.size(); i < padTo; ++i) data.push_back(0);
    }
    // The singular values (the factors are streamed, StreamMatrix).
    void Scalars(const std::vector<float> &v, int size) {
        for (float x : v) {
            if (size == 2) Put(FloatToHalf(x));
            else if (size == 4) Put(x);
            else Put(double(x));
        }
    }
    std::vector<uint8_t> data;
};
}  // namespace

namespace {

// Writes m's values as `size`-byte scalars: straight from its storage when the types agree and
// its rows are packed, gathered row by row when they are interleaved with other channels', else
// converted; both in parallel chunks.
void StreamMatrix(std::ostream &out, const FactorMatrix &m, int size) {
    const size_t n = m.Rows() * m.K();
    if (n == 0) return;
    const bool sameType = (size == 2 && m.Type() == FactorMatrix::Scalar::Half) || (size == 4 && m.Type() == FactorMatrix::Scalar::Float);
    if (sameType && m.Packed()) {
        out.write(static_cast<const char *>(m.Row(0)), std::streamsize(n * size_t(size)));
        return;
    }
    constexpr size_t kRows = 4096;
    std::vector<uint8_t> buf;
    for (size_t r0 = 0; r0 < m.Rows(); r0 += kRows) {
        const size_t r1 = std::min(m.Rows(), r0 + kRows);
        buf.resize((r1 - r0) * m.K() * size_t(size));
        tbb::parallel_for(r0, r1, size_t(256), [&](size_t r) {
            for (size_t e = std::min(r1, r + 256); r < e; ++r) {
                if (sameType) {  // interleaved rows: gathered as they are
                    std::memcpy(buf.data() + (r - r0) * m.RowBytes(), m.Row(r), m.RowBytes());
                    continue;
                }
                for (uint32_t j = 0; j < m.K(); ++j) {
                    const float v = m.At(r, j);
                    uint8_t *p = buf.data() + ((r - r0) * m.K() + j) * size_t(size);
                    if (size == 2) {
                        uint16_t h = FloatToHalf(v);
                        std::memcpy(p, &h, 2);
                    } else if (size == 4) {
                        std::memcpy(p, &v, 4);
                    } else {
                        double d = v;
                        std::memcpy(p, &d, 8);
                    }
                }
            }
        });
        out.write(reinterpret_cast<const char *>(buf.data()), std::streamsize(buf.size()));
    }
}

bool ExceedsHalf(const FactorMatrix &m) {
    if (m.Type() == FactorMatrix::Scalar::Half) return false;
    std::atomic<bool> any{false};
    tbb::parallel_for(size_t(0), m.Rows(), size_t(1024), [&](size_t r) {
        for (size_t e = std::min(m.Rows(), r + 1024); r < e && !any; ++r)
            for (uint32_t j = 0; j < m.K(); ++j)
                if (!(std::abs(m.At(r, j)) <= 65504.f)) any = true;
    });
    return any;
}

}  // namespace

namespace {

// What the writer refuses before writing a byte.
void CheckDfmfWritable(const BtfFile &b) {
    if (b.signature != "!DFMF08FCR") throw UserError("DFMF writer: signature must be !DFMF08FCR");
    if (b.colorModel != 0 && b.colorModel != 11)
        throw UserError("DFMF writer: colour model " + std::to_string(b.colorModel) + " is not supported");
    const BtfMeta &m = b.meta;
    if (m.version < 1 || m.version > 4) throw UserError("DFMF writer: meta version must be 1..4");
    if (m.version < 4 && m.channelNames.size() != 3)
        throw UserError("DFMF writer: meta versions below 4 imply three channels");
    if (b.channels.size() != m.channelNames.size())
        throw UserError("DFMF writer: " + std::to_string(b.channels.size()) + " factorised channels for " +
                        std::to_string(m.channelNames.size()) + " channel names");
    for (const std::string *s : {&m.measurementSetup, &m.imageSensor, &m.lightSource})
        if (s->size() > 80) throw UserError("DFMF writer: meta strings hold at most 80 bytes");
}

// The meta block (versions 1 to 4) after the signature.
void PutMeta(ByteWriter &w, const BtfMeta &m) {
    uint32_t metaSize = 4 + 4 + 240 + 4 + 12 + (m.version > 1 ? 4 : 0) + (m.version > 2 ? 4 + uint32_t(m.xml.size()) : 0);
    if (m.version > 3) {
        metaSize += 4;
        for (const auto &n : m.channelNames) metaSize += 4 + uint32_t(n.size());
    }
    w.Put(metaSize);
    w.Put(m.version);
    w.Chars(m.measurementSetup, 80);
    w.Chars(m.imageSensor, 80);
    w.Chars(m.lightSource, 80);
    w.Put(m.ppmm);
    for (float c : m.rgbScale) w.Put(c);
    if (m.version > 1) w.Put(m.cosineFlag);
    if (m.version > 2) {
        w.Put(uint32_t(m.xml.size()));
        w.Chars(m.xml);
    }
    if (m.version > 3) {
        w.Put(uint32_t(m.channelNames.size()));
        for (const auto &n : m.channelNames) {
            w.Put(uint32_t(n.size()));
            w.Chars(n);
        }
    }
}

// Views, each with the light list; the texel size; the rotations.
void PutSampling(ByteWriter &w, const BtfFile &b) {
    w.Put(uint32_t(b.views.size()));
    for (const auto &v : b.views) {
        w.Put(v.theta);
        w.Put(v.phi);
        w.Put(uint32_t(b.lights.size()));  // the light list repeats for every view
        for (const auto &l : b.lights) {
            w.Put(l.theta);
            w.Put(l.phi);
        }
    }
    w.Put(b.width);
    w.Put(b.height);
    w.Put(uint32_t(b.rotations.size()));
    for (const auto &rot : b.rotations)
        for (float x : rot) w.Put(x);
}

}  // namespace

void EncodeDfmf(const BtfFile &b, const std::vector<DfmfChannelValues> &values, std::ostream &out) {
    CheckDfmfWritable(b);
    const BtfMeta &m = b.meta;
    const uint64_t rows = uint64_t(b.lights.size()) * b.views.size(), cols = uint64_t(b.width) * b.height;
    if (values.size() != b.channels.size()) throw UserError("DFMF writer: factor values for every channel are needed");
    ByteWriter w;
    w.Chars(b.signature);
    PutMeta(w, m);
    PutSampling(w, b);
    uint32_t kMax = 0;
    for (const auto &c : b.channels) kMax = std::max(kMax, c.k);
    w.Put(kMax);
    w.Put(b.colorModel);
    for (float x : b.colorMean) w.Put(x);
    for (float x : b.colorTransform) w.Put(x);
    for (size_t ci = 0; ci < b.channels.size(); ++ci) {
        const BtfFactors &c = b.channels[ci];
        const FactorMatrix &U = values[ci].U, &SxV = values[ci].SxV;
        if (c.scalarSize != 2 && c.scalarSize != 4 && c.scalarSize != 8)
            throw UserError("DFMF writer: scalar size must be 2, 4 or 8");
        if (c.rows != rows || c.cols != cols || c.S.size() != c.k || U.Rows() != rows || U.K() != c.k ||
            SxV.Rows() != cols || SxV.K() != c.k)
            throw UserError("DFMF writer: a channel's factor sizes do not match its light x view x texel counts");
        // Halves reach 65504: a channel with a larger value (the leading singular value of a large
        // BTF's ln Y exceeds it from about 200 x 200 texels) is stored as floats, which btflib's
        // per-channel scalar size allows, rather than as infinities.
        int size = c.scalarSize;
        const bool sExceeds = std::any_of(c.S.begin(), c.S.end(), [](float x) { return !(std::abs(x) <= 65504.f); });
        if (size == 2 && (sExceeds || ExceedsHalf(U) || ExceedsHalf(SxV))) size = 4;
        w.Put(uint8_t(size));
        w.Put(c.k);
        w.Put(c.rows);
        w.Put(c.cols);
        w.Scalars(c.S, size);
        out.write(reinterpret_cast<const char *>(w.data.data()), std::streamsize(w.data.size()));
        w.data.clear();
        StreamMatrix(out, U, size);
        StreamMatrix(out, SxV, size);
    }
    out.write(reinterpret_cast<const char *>(w.data.data()), std::streamsize(w.data.size()));
}

namespace {
// A BtfFile's float factors as matrices (views of its vectors, no copies).
std::vector<DfmfChannelValues> ValuesOf(const BtfFile &b) {
    std::vector<DfmfChannelValues> v;
    for (const auto &c : b.channels) {
        if (c.U.size() != size_t(c.rows) * c.k || c.SxV.size() != size_t(c.cols) * c.k)
            throw UserError("DFMF writer: a channel's factor sizes do not match its light x view x texel counts");
        v.push_back({FactorMatrix::View(nullptr, c.U.data(), c.rows, c.k, FactorMatrix::Scalar::Float),
                     FactorMatrix::View(nullptr, c.SxV.data(), c.cols, c.k, FactorMatrix::Scalar::Float)});
    }
    return v;
}
}  // namespace

std::vector<uint8_t> EncodeDfmf(const BtfFile &b) {
    std::ostringstream out(std::ios::binary);
    EncodeDfmf(b, ValuesOf(b), out);
    const std::string s = out.str();
    return std::vector<uint8_t>(s.begin(), s.end());
}

void WriteDfmfFile(const std::string &path, const BtfFile &header, const std::vector<DfmfChannelValues> &values) {
    WriteAtomically(path, [&](const std::string &tmp) {
        std::ofstream out(tmp, std::ios::binary);
        EncodeDfmf(header, values, out);
        out.flush();
        if (!out) throw UserError(path + ": cannot write");
    });
}

void WriteDfmfFile(const std::string &path, const BtfFile &b) { WriteDfmfFile(path, b, ValuesOf(b)); }

}  // namespace bendrt
