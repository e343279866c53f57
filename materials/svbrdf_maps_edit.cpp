// SvbrdfMaps as EditableData: its edit groups, and the edited copy brought back into the
// Ashikhmin-Shirley domain.
#include <algorithm>

#include "materials/svbrdf_maps.h"

namespace bendrt {

std::vector<EditGroup> SvbrdfMaps::EditGroups() const {
    std::vector<EditGroup> g;
    for (const char *name : {"Rd", "Rs", "nu", "nv"})
        g.push_back({name, stack_.Group(name), EditMode::Image, EditRange::Log});
    if (HasHeight()) g.push_back({kHeight, {height_}, EditMode::Image, EditRange::Linear});
    return g;
}

EditedData SvbrdfMaps::WithEditedStack(const TextureStack &edited) const {
    if (edited.NumPlanes() != stack_.NumPlanes() || edited.Width() != Width() || edited.Height() != Height())
        throw std::invalid_argument("the edited stack does not have the maps' planes");
    auto out = std::make_shared<SvbrdfMaps>(*this);
    out->stack_ = edited;
    TextureStack &stack = out->stack_;
    const size_t n = stack.PlaneSize();
    std::vector<uint8_t> clamped(n, 0);
    for (int c = 0; c < 3; ++c) {
        auto rd = stack.Plane(required_[c]), rs = stack.Plane(required_[3 + c]);
        for (size_t i = 0; i < n; ++i) {
            float s = std::clamp(rs[i], 0.f, 1.f), d = std::clamp(rd[i], 0.f, 1 - s);
            if (s != rs[i] || d != rd[i]) clamped[i] = 1;
            rs[i] = s;
            rd[i] = d;
        }
    }
    for (int k : {6, 7}) {
        auto e = stack.Plane(required_[k]);
        for (size_t i = 0; i < n; ++i)
            if (e[i] < 0) {
                e[i] = 0;
                clamped[i] = 1;
            }
    }
    size_t count = 0;
    for (uint8_t c : clamped) count += c;
    out->ParametersChanged();
    EditedData r{out, ""};
    if (count)
        r.warning = std::to_string(count) +
                    " texels left the Ashikhmin-Shirley domain and were clamped (Rd + Rs <= 1, exponents >= 0)";
    return r;
}

}  // namespace bendrt
