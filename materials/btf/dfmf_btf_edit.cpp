// DfmfBtf as EditableData: eigen-texture groups, and the validated edited copy.
#include <cmath>

#include "materials/btf/dfmf_btf.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <functional>

#include <Eigen/Dense>

namespace bendrt {

// The groups of EigenTextures()'s layout (one plane per component, channel after channel),
// derived from the factor counts: the stack itself is not copied out to find them.
std::vector<EditGroup> DfmfBtf::EditGroups() const {
    std::vector<EditGroup> g;
    int next = 0;
    auto add = [&](const char *name, uint32_t k, bool log) {
        std::vector<int> planes(k);
        for (int &p : planes) p = next++;
        g.push_back({name, std::move(planes), EditMode::Components, log ? EditRange::Log : EditRange::Linear});
    };
    if (file_.format == BtfFormat::DFMF)
        for (int c = 0; c < 3; ++c) add(kChannelGroups[c], file_.channels[c].k, ChannelIsLog(c));
    else
        add("RGB", file_.fmf.k, ChannelIsLog(0));
    return g;
}

using RowMajorMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct DfmfBtf::NegativeCountScratch {
    std::vector<std::vector<float>> u;  // per factor: U as floats
    std::vector<RowMajorMatrix> decoded;  // per factor: rows x sampled texels
};

size_t DfmfBtf::CountNegativeDecoded(size_t samples, size_t *examined) const {
    NegativeCountScratch scratch;
    return CountNegativeDecoded(samples, examined, scratch, std::vector<bool>(factors_.size(), true));
}

size_t DfmfBtf::CountNegativeDecoded(size_t samples, size_t *examined, NegativeCountScratch &scratch,
                                     const std::vector<bool> &recompute) const {
    const size_t nL = file_.lights.size(), nV = file_.views.size(), texels = size_t(Width()) * Height();
    const size_t pairs = nL * nV;
    // Every light/view pair at an even subset of texels (an odd stride, so that it does not alias
    // with power-of-two widths): per channel one matrix product U · SxV(subset)ᵀ (Eigen), which
    // streams the factors instead of gathering a row per sample.
    size_t stride = std::max<size_t>(1, texels * pairs / std::max<size_t>(samples, 1));
    stride = std::min(stride, texels);
    if (stride > 1 && stride % 2 == 0) ++stride;
    std::vector<size_t> subset;
    for (size_t t = 0; t < texels; t += stride) subset.push_back(t);
    const Eigen::Index T = Eigen::Index(subset.size());
    scratch.u.resize(factors_.size());
    scratch.decoded.resize(factors_.size());
    for (size_t c = 0; c < factors_.size(); ++c) {
        const ChannelFactors &f = factors_[c];
        RowMajorMatrix &D = scratch.decoded[c];
        if (!recompute[c] && D.rows() == Eigen::Index(f.U.Rows()) && D.cols() == T) continue;
        if (scratch.u[c].empty()) scratch.u[c] = f.U.ToFloats();
        Eigen::Map<const RowMajorMatrix> U(scratch.u[c].data(), Eigen::Index(f.U.Rows()), f.U.K());
        RowMajorMatrix S(T, f.SxV.K());
        const float one = 1;
        for (Eigen::Index i = 0; i < T; ++i) WeightedRowSum(f.SxV, &subset[size_t(i)], &one, 1, S.row(i).data());
        D.resize(Eigen::Index(f.U.Rows()), T);  // the same size after the edit: its pages are reused
        D.noalias() = U * S.transpose();
    }
    const std::vector<RowMajorMatrix> &D = scratch.decoded;
    const bool fmf = file_.format != BtfFormat::DFMF;
    const size_t count = tbb::parallel_reduce(
        tbb::blocked_range<size_t>(0, pairs, 64), size_t(0),
        [&](const tbb::blocked_range<size_t> &r, size_t n) {
            for (size_t p = r.begin(); p < r.end(); ++p)
                for (Eigen::Index i = 0; i < T; ++i) {
                    float d[3];
                    for (int c = 0; c < 3; ++c) d[c] = fmf ? D[0](Eigen::Index(p * 3 + c), i) : D[c](Eigen::Index(p), i);
                    RGB rgb = DecodeUnclamped(d);
                    for (int c = 0; c < 3; ++c) n += rgb[c] < 0;
                }
            return n;
        },
        std::plus<size_t>());
    *examined = pairs * subset.size() * 3;
    return count;
}

EditedData DfmfBtf::WithEditedStack(const TextureStack &edited) const {
    for (int p = 0; p < edited.NumPlanes(); ++p)  // FirstNonFinite checks each plane in parallel
        if (FirstNonFinite(edited.Plane(p).data(), edited.Plane(p).size(), FactorMatrix::Scalar::Float) < edited.Plane(p).size())
            throw std::invalid_argument("eigen-texture \"" + edited.PlaneName(p) + "\": non-finite value after the edit");
    auto out = std::make_shared<DfmfBtf>(*this);
    out->SetEigenTextures(edited);
    constexpr size_t kSamples = size_t(1) << 21;
    size_t seenBefore = 0, seenAfter = 0;
    // The factors the edit replaced (SetEigenTextures replaces the channels the stack holds).
    std::vector<bool> changed(factors_.size(), true);
    if (file_.format == BtfFormat::DFMF)
        for (size_t c = 0; c < factors_.size(); ++c) changed[c] = edited.FindPlane(std::string(kChannelGroups[c]) + ".0") >= 0;
    NegativeCountScratch scratch;
    const size_t before = CountNegativeDecoded(kSamples, &seenBefore, scratch, std::vector<bool>(factors_.size(), true));
    const size_t after = out->CountNegativeDecoded(kSamples, &seenAfter, scratch, changed);
    EditedData r{out, ""};
    if (after > before) {
        const size_t all = size_t(NumLights()) * NumViews() * Width() * Height() * 3;
        char buf[320];
        std::snprintf(buf, sizeof buf,
                      "%zu of %zu decoded values%s are negative after the edit (%.3g%%; %zu before) and decode "
                      "clamped to 0",
                      after, seenAfter, seenAfter < all ? " (every light/view pair at an even subset of texels)" : "",
                      100.0 * double(after) / double(seenAfter), before);
        r.warning = buf;
    }
    return r;
}

}  // namespace bendrt
