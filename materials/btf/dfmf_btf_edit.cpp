// DfmfBtf as EditableData: eigen-texture groups, and the validated edited copy.
#include <cmath>

#include "materials/btf/dfmf_btf.h"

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

size_t DfmfBtf::CountNegativeDecoded(size_t samples, size_t *examined) const {
    const size_t nL = file_.lights.size(), nV = file_.views.size(), texels = size_t(Width()) * Height();
    const size_t total = nL * nV * texels;
    // An even stride over the flattened (pair, texel) index; odd so that it does not alias
    // with power-of-two texture widths.
    size_t stride = std::max<size_t>(1, total / std::max<size_t>(samples, 1));
    if (stride > 1 && stride % 2 == 0) ++stride;
    size_t count = 0, seen = 0;
    for (size_t i = 0; i < total; i += stride, ++seen) {
        const size_t pair = i / texels, t = i % texels;
        float d[3];
        Stored(int(pair % nL), int(pair / nL), int(t % Width()), int(t / Width()), d);
        RGB rgb = DecodeUnclamped(d);
        for (int c = 0; c < 3; ++c) count += rgb[c] < 0;
    }
    *examined = seen * 3;
    return count;
}

EditedData DfmfBtf::WithEditedStack(const TextureStack &edited) const {
    for (int p = 0; p < edited.NumPlanes(); ++p)
        for (float v : edited.Plane(p))
            if (!std::isfinite(v))
                throw std::invalid_argument("eigen-texture \"" + edited.PlaneName(p) + "\": non-finite value after the edit");
    auto out = std::make_shared<DfmfBtf>(*this);
    out->SetEigenTextures(edited);
    constexpr size_t kSamples = size_t(1) << 21;
    size_t seenBefore = 0, seenAfter = 0;
    const size_t before = CountNegativeDecoded(kSamples, &seenBefore);
    const size_t after = out->CountNegativeDecoded(kSamples, &seenAfter);
    EditedData r{out, ""};
    if (after > before) {
        const size_t all = size_t(NumLights()) * NumViews() * Width() * Height() * 3;
        char buf[320];
        std::snprintf(buf, sizeof buf,
                      "%zu of %zu decoded values%s are negative after the edit (%.3g%%; %zu before) and decode "
                      "clamped to 0",
                      after, seenAfter, seenAfter < all ? " (an even subsample of all light/view pairs and texels)" : "",
                      100.0 * double(after) / double(seenAfter), before);
        r.warning = buf;
    }
    return r;
}

}  // namespace bendrt
