#include "materials/btf/dfmf_btf.h"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace bendrt {

namespace {
constexpr float kEps = 1e-5f;
}  // namespace

DfmfBtf::DfmfBtf(BtfFile file, bool nearest)
    : file_(std::move(file)), lights_(file_.lights), views_(file_.views), nearest_(nearest) {
    if (file_.format == BtfFormat::DFMF && file_.channels.size() != 3)
        throw std::invalid_argument("DFMF with " + std::to_string(file_.channels.size()) +
                                    " channels: three are needed to decode colour");
    if (file_.format == BtfFormat::FMF && file_.meta.channelNames.size() != 3)
        throw std::invalid_argument("FMF with " + std::to_string(file_.meta.channelNames.size()) +
                                    " channels: three are needed");
}

namespace {

// Σ_j a[j] b[j] for AVX2+FMA or the baseline (chosen at load time), eight partial sums.
__attribute__((target_clones("avx2,fma", "default"))) float Dot(const float *a, const float *b, uint32_t k) {
    float acc[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    uint32_t j = 0;
    for (; j + 8 <= k; j += 8)
        for (int t = 0; t < 8; ++t) acc[t] += a[j + t] * b[j + t];
    float sum = ((acc[0] + acc[1]) + (acc[2] + acc[3])) + ((acc[4] + acc[5]) + (acc[6] + acc[7]));
    for (; j < k; ++j) sum += a[j] * b[j];
    return sum;
}

}  // namespace

void DfmfBtf::Stored(int l, int v, int x, int y, float d[3]) const {
    const size_t texel = size_t(y) * file_.width + x;
    const size_t nL = file_.lights.size();
    if (file_.format == BtfFormat::DFMF) {
        for (int c = 0; c < 3; ++c) {
            const BtfFactors &f = file_.channels[c];
            d[c] = Dot(&f.U[(size_t(v) * nL + l) * f.k], &f.SxV[texel * f.k], f.k);
        }
        return;
    }
    const BtfFactors &f = file_.fmf;
    const float *s = &f.SxV[texel * f.k];
    for (int c = 0; c < 3; ++c) {
        d[c] = Dot(&f.U[((size_t(v) * nL + l) * 3 + c) * f.k], s, f.k);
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

namespace {

// Σ_j (Σ_i wu_i u_i[j]) (Σ_t ws_t s_t[j]): the interpolated U row times the interpolated SxV row.
// Compiled for AVX2+FMA and for the baseline, chosen at load time (glibc ifunc); the final sum is Dot.
__attribute__((target_clones("avx2,fma", "default"))) float InterpolatedDot(const float *const *u, const float *wu, int nu,
                                                                           const float *const *s, const float *ws,
                                                                           uint32_t k, float *ua, float *sa) {
    for (uint32_t j = 0; j < k; ++j) ua[j] = wu[0] * u[0][j];
    for (int i = 1; i < nu; ++i)
        for (uint32_t j = 0; j < k; ++j) ua[j] += wu[i] * u[i][j];
    for (uint32_t j = 0; j < k; ++j) sa[j] = ws[0] * s[0][j] + ws[1] * s[1][j] + ws[2] * s[2][j] + ws[3] * s[3][j];
    return Dot(ua, sa, k);
}

}  // namespace

std::vector<RGB> DfmfBtf::Slice(const Vector3f &wi, const Vector3f &wo) const {
    const int w = Width(), h = Height();
    std::vector<RGB> out(size_t(w) * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) out[size_t(y) * w + x] = Eval(Point2f((x + 0.5f) / w, (y + 0.5f) / h), wi, wo);
    return out;
}

RGB DfmfBtf::Eval(Point2f st, const Vector3f &wi, const Vector3f &wo) const {
    DirectionWeights L = nearest_ ? lights_.Nearest(wi) : lights_.Barycentric(wi);
    DirectionWeights V = nearest_ ? views_.Nearest(wo) : views_.Barycentric(wo);
    const int w = Width(), h = Height();
    float x = st.x * w - 0.5f, y = st.y * h - 0.5f;
    float fx0 = std::floor(x), fy0 = std::floor(y);
    float fx = x - fx0, fy = y - fy0;
    auto wrap = [](long c, int n) { return int(((c % n) + n) % n); };
    const int xs[2] = {wrap(long(fx0), w), wrap(long(fx0) + 1, w)}, ys[2] = {wrap(long(fy0), h), wrap(long(fy0) + 1, h)};
    size_t texel[4];
    float wt[4];
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            texel[j * 2 + i] = size_t(ys[j]) * file_.width + xs[i];
            wt[j * 2 + i] = (i ? fx : 1 - fx) * (j ? fy : 1 - fy);
        }
    size_t rowsLV[9];
    float wlv[9];
    int nlv = 0;
    const size_t nL = file_.lights.size();
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
            float wgt = L.weight[a] * V.weight[b];
            if (wgt == 0) continue;
            rowsLV[nlv] = size_t(V.index[b]) * nL + L.index[a];
            wlv[nlv++] = wgt;
        }
    if (nlv == 0) return RGB(0.f);
    // Between the lowest measured ring and the horizon the weights sum to W < 1 (the virtual ring
    // contributes nothing). The fade must act on the decoded value, not on the stored one: a
    // stored ln(Y + eps) faded towards 0 would decode towards Y = 1, brightening grazing angles.
    // So interpolate with normalised weights, decode, then scale by W.
    float wsum = 0;
    for (int i = 0; i < nlv; ++i) wsum += wlv[i];
    for (int i = 0; i < nlv; ++i) wlv[i] /= wsum;
    // The stored values are a bilinear form in (angular row, texel): interpolating over both is
    // exactly the dot product of the interpolated U row and the interpolated SxV row.
    float d[3];
    thread_local std::vector<float> ua, sa;
    auto dot = [&](const BtfFactors &f, size_t uOffset, size_t uStride, int c) {
        const uint32_t k = f.k;
        ua.resize(k);
        sa.resize(k);
        const float *u[9], *sv[4];
        for (int i = 0; i < nlv; ++i) u[i] = &f.U[(rowsLV[i] * uStride + uOffset) * k];
        for (int i = 0; i < 4; ++i) sv[i] = &f.SxV[texel[i] * k];
        d[c] = InterpolatedDot(u, wlv, nlv, sv, wt, k, ua.data(), sa.data());
    };
    if (file_.format == BtfFormat::DFMF) {
        for (int c = 0; c < 3; ++c) dot(file_.channels[c], 0, 1, c);
    } else {
        for (int c = 0; c < 3; ++c) dot(file_.fmf, size_t(c), 3, c);
    }
    return Decode(d) * wsum;
}

std::vector<float> DfmfBtf::EigenTexture(int c, uint32_t k) const {
    const BtfFactors &f = Factors(c);
    const size_t n = size_t(Width()) * Height();
    std::vector<float> plane(n);
    for (size_t t = 0; t < n; ++t) plane[t] = f.SxV[t * f.k + k];
    return plane;
}

TextureStack DfmfBtf::EigenTextures() const {
    TextureStack s(Width(), Height(), MmPerTexel());
    const int channels = file_.format == BtfFormat::DFMF ? 3 : 1;
    for (int c = 0; c < channels; ++c) {
        const std::string group = file_.format == BtfFormat::DFMF ? kChannelGroups[c] : "RGB";
        for (uint32_t k = 0; k < NumComponents(c); ++k)
            s.AddPlane(group + "." + std::to_string(k), EigenTexture(c, k),
                       ChannelIsLog(c) ? PlaneEncoding::Log : PlaneEncoding::Linear);
    }
    return s;
}

void DfmfBtf::SetEigenTextures(const TextureStack &s) {
    const size_t n = size_t(Width()) * Height();
    auto put = [&](BtfFactors &f, const std::string &group) {
        for (uint32_t k = 0; k < f.k; ++k) {
            int p = s.FindPlane(group + "." + std::to_string(k));
            if (p < 0) throw std::invalid_argument("eigen-texture \"" + group + "." + std::to_string(k) + "\" missing");
            auto plane = s.Plane(p);
            for (size_t t = 0; t < n; ++t) f.SxV[t * f.k + k] = plane[t];
        }
    };
    if (file_.format == BtfFormat::DFMF)
        for (int c = 0; c < 3; ++c) put(file_.channels[c], kChannelGroups[c]);
    else
        put(file_.fmf, "RGB");
}

}  // namespace bendrt
