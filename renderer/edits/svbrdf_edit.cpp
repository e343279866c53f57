#include "renderer/edits/svbrdf_edit.h"

#include "renderer/edits/edit_registry.h"

namespace bendrt {

SvbrdfEditResult EditSvbrdf(const SvbrdfMaps &maps, const std::string &op, const ParameterDictionary &params,
                            const FileLoc &loc, std::span<const float> mask) {
    std::string group = params.GetOneString("group", "Rd");
    if (group != "Rd" && group != "Rs" && group != "nu" && group != "nv" && group != "H") {
        const ParsedParameter *g = params.Find("group");
        throw UserError(g ? g->loc : loc, "\"group\": \"" + group + "\" is not an editable SVBRDF group (Rd, Rs, nu, nv, H)");
    }
    SvbrdfEditResult r;
    r.maps = std::make_shared<SvbrdfMaps>(maps);
    TextureStack &stack = r.maps->Stack();
    std::vector<int> planes = stack.Group(group);
    if (planes.empty()) throw UserError(loc, "\"group\": the maps have no \"" + group + "\" channel");
    ApplyEditOp(op, stack, planes, params, loc, mask);
    // Back into the model's domain.
    const size_t n = stack.PlaneSize();
    std::vector<uint8_t> clamped(n, 0);
    for (int c = 0; c < 3; ++c) {
        auto rd = stack.Plane(stack.FindPlane(SvbrdfMaps::kRequired[c]));
        auto rs = stack.Plane(stack.FindPlane(SvbrdfMaps::kRequired[3 + c]));
        for (size_t i = 0; i < n; ++i) {
            float s = std::clamp(rs[i], 0.f, 1.f), d = std::clamp(rd[i], 0.f, 1 - s);
            if (s != rs[i] || d != rd[i]) clamped[i] = 1;
            rs[i] = s;
            rd[i] = d;
        }
    }
    for (int k : {6, 7}) {
        auto e = stack.Plane(stack.FindPlane(SvbrdfMaps::kRequired[k]));
        for (size_t i = 0; i < n; ++i)
            if (e[i] < 0) {
                e[i] = 0;
                clamped[i] = 1;
            }
    }
    for (uint8_t c : clamped) r.clampedTexels += c;
    try {
        r.maps->ParametersChanged();
    } catch (const std::invalid_argument &e) {
        throw UserError(loc, std::string("edit left the maps invalid: ") + e.what());
    }
    return r;
}

}  // namespace bendrt
