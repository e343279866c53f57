#include "materials/btf/dfmf_btf.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "core/error.h"
#include "core/mapped_file.h"

namespace bendrt {

namespace {
constexpr float kEps = 1e-5f;

uint64_t NextId() {
    static std::atomic<uint64_t> next{1};
    return next++;
}

// The factor groups of a file: DFMF one per channel, FMF one.
std::vector<BtfFactors *> FactorsOf(BtfFile &f) {
    std::vector<BtfFactors *> out;
    if (f.format == BtfFormat::DFMF)
        for (auto &c : f.channels) out.push_back(&c);
    else
        out.push_back(&f.fmf);
    return out;
}

}  // namespace

DfmfBtf::DfmfBtf(BtfFile file, bool nearest) : DfmfBtf(std::move(file), {}, nearest) {}

DfmfBtf::DfmfBtf(BtfFile header, std::vector<ChannelFactors> factors, bool nearest)
    : file_(std::move(header)), lights_(file_.lights), views_(file_.views), nearest_(nearest), id_(NextId()) {
    Check();
    if (factors.empty())  // from a BtfFile with values: keep them as floats
        for (BtfFactors *f : FactorsOf(file_)) {
            factors.push_back({FactorMatrix::FromFloats(std::move(f->U), f->rows, f->k, FactorMatrix::Scalar::Float),
                               FactorMatrix::FromFloats(std::move(f->SxV), f->cols, f->k, FactorMatrix::Scalar::Float)});
            f->U.clear();
            f->SxV.clear();
        }
    factors_ = std::move(factors);
    if (file_.format == BtfFormat::DFMF) {
        InterleaveChannels(&ChannelFactors::U);
        texelsInterleaved_ = InterleaveChannels(&ChannelFactors::SxV);
    }
    for (BtfFactors *f : FactorsOf(file_)) {
        f->U.shrink_to_fit();
        f->SxV.shrink_to_fit();
    }
}

bool DfmfBtf::Interleaved(FactorMatrix ChannelFactors::*factor) const {
    size_t pitch = 0;
    for (const ChannelFactors &f : factors_) pitch += (f.*factor).RowBytes();
    const uint8_t *next = static_cast<const uint8_t *>((factors_[0].*factor).Row(0));
    for (const ChannelFactors &f : factors_) {
        const FactorMatrix &m = f.*factor;
        if (m.Pitch() != pitch || m.Row(0) != next) return false;
        next += m.RowBytes();
    }
    return true;
}

bool DfmfBtf::InterleaveChannels(FactorMatrix ChannelFactors::*factor) {
    std::vector<const FactorMatrix *> ms;
    for (const ChannelFactors &f : factors_) {
        ms.push_back(&(f.*factor));
        if (ms.back()->Type() != ms[0]->Type()) return false;  // mixed precisions: left as they are
    }
    if (Interleaved(factor)) return true;
    std::vector<FactorMatrix> out = InterleaveRows(ms);
    for (size_t c = 0; c < factors_.size(); ++c) factors_[c].*factor = std::move(out[c]);
    return true;
}

void DfmfBtf::PrefetchTexels(const size_t *texels, int n) const {
    if (texelsInterleaved_) {
        PrefetchRows(factors_[0].SxV, texels, n, factors_[0].SxV.Pitch());
        return;
    }
    for (const ChannelFactors &f : factors_) PrefetchRows(f.SxV, texels, n, f.SxV.RowBytes());
}

void DfmfBtf::Check() const {
    if (file_.format == BtfFormat::DFMF && file_.channels.size() != 3)
        throw std::invalid_argument("DFMF with " + std::to_string(file_.channels.size()) +
                                    " channels: three are needed to decode colour");
    if (file_.format == BtfFormat::FMF && file_.meta.channelNames.size() != 3)
        throw std::invalid_argument("FMF with " + std::to_string(file_.meta.channelNames.size()) +
                                    " channels: three are needed");
}

std::shared_ptr<DfmfBtf> DfmfBtf::Load(const std::string &path, bool nearest) {
    BtfFile header = ReadBtfFile(path, BtfRead::HeadersOnly);
    auto mapping = std::make_shared<MappedFile>(path);
    const std::string_view bytes = mapping->Bytes();
    std::vector<ChannelFactors> factors;
    int index = 0;
    for (BtfFactors *f : FactorsOf(header)) {
        const std::string what = header.format == BtfFormat::DFMF ? "channel " + std::to_string(index++) : "FMF";
        const size_t size = size_t(f->scalarSize);
        auto matrix = [&](uint64_t offset, size_t rows, const char *name) {
            const size_t n = rows * f->k;
            if (offset + n * size > bytes.size())  // the file changed since its headers were read
                throw UserError(path + ": byte offset " + std::to_string(offset) + ": " + what + " " + name + ": truncated");
            const char *p = bytes.data() + offset;
            if (size == 8) {  // doubles: converted (the kernels read half and float)
                std::vector<float> v(n);
                for (size_t i = 0; i < n; ++i) {
                    double d;
                    std::memcpy(&d, p + 8 * i, 8);
                    v[i] = float(d);
                    if (!std::isfinite(v[i]))
                        throw UserError(path + ": byte offset " + std::to_string(offset + 8 * i) + ": " + what + " " + name +
                                        ": non-finite value at element " + std::to_string(i));
                }
                return FactorMatrix::FromFloats(std::move(v), rows, f->k, FactorMatrix::Scalar::Float);
            }
            const auto scalar = size == 2 ? FactorMatrix::Scalar::Half : FactorMatrix::Scalar::Float;
            // Checked in pieces, each released once read: the check alone would otherwise make
            // the whole file resident before the interleaved copy is made beside it.
            constexpr size_t kPiece = size_t(4) << 20;
            for (size_t b = 0; b < n; b += kPiece) {
                const size_t len = std::min(kPiece, n - b);
                if (size_t i = FirstNonFinite(p + size * b, len, scalar); i < len)
                    throw UserError(path + ": byte offset " + std::to_string(offset + size * (b + i)) + ": " + what + " " +
                                    name + ": non-finite value at element " + std::to_string(b + i));
                mapping->Release(p, size * (b + len));  // all read so far: no page left between pieces
            }
            return FactorMatrix::FileView(mapping, p, rows, f->k, scalar);
        };
        factors.push_back({matrix(f->offsetU, f->rows, "U"), matrix(f->offsetSxV, f->cols, "SxV")});
        FactorMatrix S = matrix(f->offsetS, 1, "S");
        f->S = S.ToFloats();
    }
    try {
        return std::shared_ptr<DfmfBtf>(new DfmfBtf(std::move(header), std::move(factors), nearest));
    } catch (const std::invalid_argument &e) {
        throw UserError(path + ": " + e.what());
    }
}

BtfFile DfmfBtf::ToFile() const {
    BtfFile f = file_;
    size_t i = 0;
    for (BtfFactors *c : FactorsOf(f)) {
        c->U = factors_[i].U.ToFloats();
        c->SxV = factors_[i].SxV.ToFloats();
        ++i;
    }
    return f;
}

void DfmfBtf::WriteDfmf(const std::string &path) const {
    if (file_.format != BtfFormat::DFMF) throw UserError(path + ": only DFMF files can be written (this BTF is FMF)");
    std::vector<DfmfChannelValues> values;
    for (const ChannelFactors &f : factors_) values.push_back({f.U, f.SxV});
    WriteDfmfFile(path, file_, values);
}

void DfmfBtf::Stored(int l, int v, int x, int y, float d[3]) const {
    const size_t texel = size_t(y) * file_.width + x;
    const size_t nL = file_.lights.size();
    const float one = 1;
    thread_local std::vector<float> s;
    if (file_.format == BtfFormat::DFMF) {
        for (int c = 0; c < 3; ++c) {
            const ChannelFactors &f = factors_[size_t(c)];
            s.resize(f.SxV.K());
            WeightedRowSum(f.SxV, &texel, &one, 1, s.data());
            const size_t row = size_t(v) * nL + l;
            d[c] = WeightedRowsDot(f.U, &row, &one, 1, s.data());
        }
        return;
    }
    const ChannelFactors &f = factors_[0];
    s.resize(f.SxV.K());
    WeightedRowSum(f.SxV, &texel, &one, 1, s.data());
    for (int c = 0; c < 3; ++c) {
        const size_t row = (size_t(v) * nL + l) * 3 + c;
        d[c] = WeightedRowsDot(f.U, &row, &one, 1, s.data());
    }
}

RGB DfmfBtf::Decode(const float d[3]) const { return ClampZero(DecodeUnclamped(d)); }

RGB DfmfBtf::DecodeUnclamped(const float d[3]) const {
    RGB rgb;
    if (file_.format == BtfFormat::FMF) {
        for (int c = 0; c < 3; ++c) rgb[c] = file_.dynamicRangeReduction ? std::exp(d[c]) - kEps : d[c];
    } else if (file_.colorModel == 0) {
        rgb = RGB(d[0], d[1], d[2]);
    } else {  // 11: Ylog_UdivY_VdivY (btflib's decoding)
        float Y = std::exp(d[0]) - kEps;
        float U = d[1] * (Y + kEps), V = d[2] * (Y + kEps);
        rgb = RGB(Y + 1.13983f * V, Y - 0.39465f * U - 0.58060f * V, Y + 2.03211f * U);
    }
    return rgb;
}

RGB DfmfBtf::Sample(int l, int v, int x, int y) const {
    float d[3];
    Stored(l, v, x, y, d);
    return Decode(d);
}


std::vector<RGB> DfmfBtf::Slice(const Vector3f &wi, const Vector3f &wo) const {
    const int w = Width(), h = Height();
    std::vector<RGB> out(size_t(w) * h);
    BtfShadingPoint sp;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            Prepare(Point2f((x + 0.5f) / w, (y + 0.5f) / h), wo, &sp);
            out[size_t(y) * w + x] = Eval(sp, wi);
        }
    return out;
}

void DfmfBtf::Prepare(Point2f st, const Vector3f &wo, BtfShadingPoint *sp) const {
    sp->btf = this;
    sp->btfId = id_;
    sp->st = st;
    sp->wo = wo;
    DirectionWeights V = nearest_ ? views_.Nearest(wo) : views_.Barycentric(wo, &sp->viewTriangle);
    const size_t nL = file_.lights.size();
    sp->nViews = 0;
    sp->viewSum = 0;
    for (int b = 0; b < 3; ++b) {
        if (V.weight[b] == 0) continue;
        sp->viewRows[sp->nViews] = size_t(V.index[b]) * nL;
        sp->viewWeights[sp->nViews++] = V.weight[b];
        sp->viewSum += V.weight[b];
    }
    for (int i = 0; i < sp->nViews; ++i) sp->viewWeights[i] /= sp->viewSum;
    // The bilinear texel weights (with wrap), applied to each channel's SxV rows once.
    const int w = Width(), h = Height();
    float x = st.x * w - 0.5f, y = st.y * h - 0.5f;
    float fx0 = std::floor(x), fy0 = std::floor(y);
    float fx = x - fx0, fy = y - fy0;
    auto wrap = [](long c, int n) {  // st in [0, 1) needs no division (c in [-1, n])
        if (c >= 0 && c < n) return int(c);
        if (c == -1) return n - 1;
        if (c == n) return 0;
        return int(((c % n) + n) % n);
    };
    const int xs[2] = {wrap(long(fx0), w), wrap(long(fx0) + 1, w)}, ys[2] = {wrap(long(fy0), h), wrap(long(fy0) + 1, h)};
    size_t texel[4];
    float wt[4];
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            texel[j * 2 + i] = size_t(ys[j]) * file_.width + xs[i];
            wt[j * 2 + i] = (i ? fx : 1 - fx) * (j ? fy : 1 - fy);
        }
    PrefetchTexels(texel, 4);
    size_t total = 0;
    for (const ChannelFactors &f : factors_) total += f.SxV.K();
    sp->texel.resize(total);
    float *out = sp->texel.data();
    for (const ChannelFactors &f : factors_) {
        WeightedRowSum(f.SxV, texel, wt, 4, out);
        out += f.SxV.K();
    }
}

RGB DfmfBtf::Eval(Point2f st, const Vector3f &wi, const Vector3f &wo) const {
    thread_local BtfShadingPoint sp;
    Prepare(st, wo, &sp);
    return Eval(sp, wi);
}

RGB DfmfBtf::Eval(const BtfShadingPoint &sp, const Vector3f &wi) const {
    if (sp.nViews == 0) return RGB(0.f);
    DirectionWeights L = nearest_ ? lights_.Nearest(wi) : lights_.Barycentric(wi, &sp.lightTriangle);
    int nl = 0;
    int lights[3];
    float wl[3], lightSum = 0;
    for (int a = 0; a < 3; ++a) {
        if (L.weight[a] == 0) continue;
        lights[nl] = L.index[a];
        wl[nl++] = L.weight[a];
        lightSum += L.weight[a];
    }
    if (nl == 0) return RGB(0.f);
    // Between the lowest measured ring and the horizon the weights sum to W < 1 (the virtual ring
    // contributes nothing). The fade must act on the decoded value, not on the stored one: a
    // stored ln(Y + eps) faded towards 0 would decode towards Y = 1, brightening grazing angles.
    // So interpolate with normalised weights, decode, then scale by W.
    size_t rows[9];
    float w[9];
    int n = 0;
    for (int b = 0; b < sp.nViews; ++b)
        for (int a = 0; a < nl; ++a) {
            rows[n] = sp.viewRows[b] + size_t(lights[a]);
            w[n++] = sp.viewWeights[b] * wl[a] / lightSum;
        }
    // The stored values are a bilinear form in (angular row, texel): interpolating over both is
    // exactly the dot product of the interpolated U row and the interpolated SxV row.
    float d[3];
    // The U rows are not prefetched: the 9 rows' loads are independent already (RowsDot keeps
    // one accumulator per row), and prefetching them made renders slower (3.37-3.50 s against
    // 3.56-3.71 s, BM_BtfSphereRender/material:2, alternating runs).
    if (file_.format == BtfFormat::DFMF) {
        const float *s = sp.texel.data();
        for (int c = 0; c < 3; ++c) {
            d[c] = WeightedRowsDot(factors_[size_t(c)].U, rows, w, n, s);
            s += factors_[size_t(c)].SxV.K();
        }
    } else {
        for (int c = 0; c < 3; ++c) {
            size_t rc[9];
            for (int i = 0; i < n; ++i) rc[i] = rows[i] * 3 + size_t(c);
            d[c] = WeightedRowsDot(factors_[0].U, rc, w, n, sp.texel.data());
        }
    }
    return Decode(d) * (sp.viewSum * lightSum);
}

std::vector<float> DfmfBtf::EigenTexture(int c, uint32_t k) const {
    std::vector<float> plane(size_t(Width()) * Height());
    factors_[size_t(c)].SxV.Column(k, plane.data());
    return plane;
}

namespace {
void AddChannelPlanes(TextureStack &s, const std::string &group, const FactorMatrix &m, PlaneEncoding encoding) {
    std::vector<std::vector<float>> planes = m.Columns();
    for (uint32_t k = 0; k < m.K(); ++k) s.AddPlane(group + "." + std::to_string(k), std::move(planes[k]), encoding);
}
}  // namespace

TextureStack DfmfBtf::EigenTextures() const {
    TextureStack s(Width(), Height(), MmPerTexel());
    const int channels = file_.format == BtfFormat::DFMF ? 3 : 1;
    for (int c = 0; c < channels; ++c)
        AddChannelPlanes(s, file_.format == BtfFormat::DFMF ? kChannelGroups[c] : "RGB", factors_[size_t(c)].SxV,
                         ChannelIsLog(c) ? PlaneEncoding::Log : PlaneEncoding::Linear);
    return s;
}

std::pair<TextureStack, std::vector<int>> DfmfBtf::EditStackFor(const EditGroup &group) const {
    const int channels = file_.format == BtfFormat::DFMF ? 3 : 1;
    for (int c = 0; c < channels; ++c) {
        const std::string name = file_.format == BtfFormat::DFMF ? kChannelGroups[c] : "RGB";
        if (name != group.name) continue;
        TextureStack s(Width(), Height(), MmPerTexel());
        AddChannelPlanes(s, name, factors_[size_t(c)].SxV, ChannelIsLog(c) ? PlaneEncoding::Log : PlaneEncoding::Linear);
        std::vector<int> planes(size_t(s.NumPlanes()));
        for (int p = 0; p < s.NumPlanes(); ++p) planes[size_t(p)] = p;
        return {std::move(s), std::move(planes)};
    }
    return EditableData::EditStackFor(group);
}

void DfmfBtf::SetEigenTextures(const TextureStack &s) {
    // The planes of a channel's eigen-textures, or none when the stack leaves the channel as it is.
    auto columnsOf = [&](const FactorMatrix &m, const std::string &group) {
        std::vector<const float *> columns;
        if (s.FindPlane(group + ".0") < 0) return columns;
        for (uint32_t k = 0; k < m.K(); ++k) {
            int p = s.FindPlane(group + "." + std::to_string(k));
            if (p < 0) throw std::invalid_argument("eigen-texture \"" + group + "." + std::to_string(k) + "\" missing");
            columns.push_back(s.Plane(p).data());
        }
        return columns;
    };
    if (file_.format == BtfFormat::DFMF) {
        std::vector<std::vector<const float *>> columns;
        bool all = true;
        for (int c = 0; c < 3; ++c) {
            columns.push_back(columnsOf(factors_[size_t(c)].SxV, kChannelGroups[c]));
            all = all && !columns.back().empty() && factors_[size_t(c)].SxV.Type() == factors_[0].SxV.Type();
        }
        if (all) {  // every channel new: made interleaved
            std::vector<FactorMatrix> m = InterleavedFromColumns(columns, factors_[0].SxV.Rows(), factors_[0].SxV.Type());
            for (size_t c = 0; c < 3; ++c) factors_[c].SxV = std::move(m[c]);
        } else {
            for (size_t c = 0; c < 3; ++c)
                if (!columns[c].empty())
                    factors_[c].SxV = FactorMatrix::FromColumns(columns[c], factors_[c].SxV.Rows(), factors_[c].SxV.Type());
        }
        texelsInterleaved_ = InterleaveChannels(&ChannelFactors::SxV);  // a no-op when made interleaved
    } else if (std::vector<const float *> c = columnsOf(factors_[0].SxV, "RGB"); !c.empty())
        factors_[0].SxV = FactorMatrix::FromColumns(c, factors_[0].SxV.Rows(), factors_[0].SxV.Type());
    id_ = NextId();  // new values: shading points prepared for the old ones must not be reused
}

}  // namespace bendrt
