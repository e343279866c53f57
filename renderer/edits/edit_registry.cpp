#include "renderer/edits/edit_registry.h"

#include <algorithm>

#include "editops/edit_pipeline.h"
#include "renderer/edits/scene_edit_params.h"

namespace bendrt {

const char kEditCommonDoc[] = R"(### Parameters of every `Edit`

| parameter | default | meaning |
|---|---|---|
| `string group` | the texture's first group | which planes are edited: SVBRDF `Rd`, `Rs` (RGB), `nu`, `nv`, `H`; BTF `Y`, `U`, `V` eigen-textures (FMF: `RGB`) |
| `string range` | the group's: `log` for reflectances, exponents and BTF `Y`; `linear` for `H` and BTF `U`, `V` | `log`: the operator sees ln(x + 1e-5) (Weber-Fechner); `linear`: x |
| `string mask` | — | a `Mask` name: α per texel, blended in the range domain: R⁻¹(α·op(R x) + (1 − α)·R x) |

RGB groups (and RGB images in `bendrt edit`) are edited in luminance (BT.601 Y, as colour model 11)
with the chroma ratios kept. A BTF's eigen-textures are edited as components: the operator must be
linear and the range must be the group's stored domain (`Y` holds ln(Y + 1e-5)); then editing the
eigen-textures is exactly editing every decoded texture, masks included. Anything else is refused
with an error rather than approximated. After an SVBRDF edit, texels outside the model's domain are
clamped (Rd + Rs ≤ 1, exponents ≥ 0) with a warning giving their count; after a BTF edit a warning
counts decoded values the edit pushed below zero (the decode clamps them).
)";

namespace {
const EditParamSpec kCommonParams[] = {
    {"string", "group", 1, "", 0, 0, "", "which planes are edited (the texture's groups)"},
    {"string", "range", 1, "", 0, 0, "log|linear", "the domain the operator sees (default: the group's)"},
    {"string", "mask", 1, "", 0, 0, "", "a Mask name: alpha per texel"},
};
}  // namespace

std::span<const EditParamSpec> EditCommonParams() { return kCommonParams; }

namespace {

struct Resolved {
    const EditOperator *op;
    std::shared_ptr<const EditOpSettings> settings;
    EditGroup group;
    EditRange range;
};

Resolved Resolve(const EditableData &data, const std::string &opName, const ParameterDictionary &params,
                 const FileLoc &loc, const std::string &searchDirectory) {
    SceneEditParams p(params, loc, searchDirectory);
    Resolved r;
    r.op = &EditOperatorRegistry().Get(opName, loc);
    auto groups = data.EditGroups();
    std::string group = params.GetOneString("group", groups.front().name);
    const int g = FindEditGroup(groups, group);
    if (g < 0)
        p.Fail("group", "\"" + group + "\" is not a group of this " + data.Kind() + " (" + EditGroupNames(groups) + ")");
    r.group = groups[size_t(g)];
    std::string range = params.GetOneString("range", EditRangeName(r.group.defaultRange));
    if (range == "log") r.range = EditRange::Log;
    else if (range == "linear") r.range = EditRange::Linear;
    else p.Fail("range", "\"" + range + "\" unknown (log, linear)");
    r.settings = r.op->parse(p);
    params.ReportUnused();
    return r;
}

[[noreturn]] void Rethrow(const std::exception &e, const ParameterDictionary &params, const FileLoc &loc) {
    if (auto *pe = dynamic_cast<const EditParamError *>(&e))
        throw UserError(SceneEditParams(params, loc).LocOf(pe->Param()), pe->what());
    throw UserError(loc, e.what());
}

}  // namespace

const Registry<const EditOperator *> &EditOperatorRegistry() {
    static const Registry<const EditOperator *> r(EditOperators(), "edit operator");
    return r;
}

EditedData EditMaterialData(const EditableData &data, const std::string &op, const ParameterDictionary &params,
                            const FileLoc &loc, std::span<const float> mask, const std::string &searchDirectory) {
    Resolved r = Resolve(data, op, params, loc, searchDirectory);
    auto [stack, planes] = data.EditStackFor(r.group);  // a BTF copies out the edited group only
    try {
        ApplyEdit(*r.op, *r.settings, stack, planes, r.group.mode, r.range, mask);
    } catch (const std::invalid_argument &e) {
        Rethrow(e, params, loc);
    }
    try {
        return data.WithEditedStack(stack);
    } catch (const std::invalid_argument &e) {
        throw UserError(loc, std::string("the edit left the ") + data.Kind() + " invalid: " + e.what());
    }
}

std::string ExplainEdit(const EditableData &data, const std::string &op, const ParameterDictionary &params,
                        const FileLoc &loc, bool masked, const std::string &searchDirectory) {
    Resolved r = Resolve(data, op, params, loc, searchDirectory);
    std::string s = std::string("operator: ") + r.op->name + (r.op->linear ? " (linear)" : " (not linear)") + "\n";
    s += "group: " + r.group.name + " (" + std::to_string(r.group.planes.size()) + " planes of " +
         std::to_string(data.Width()) + "x" + std::to_string(data.Height()) + ")\n";
    try {
        s += r.op->explain(*r.settings, data.Height(), data.Width(), data.MmPerTexel());
    } catch (const std::invalid_argument &e) {
        Rethrow(e, params, loc);
    }
    return s + ExplainEditPipeline(r.group.mode, r.group.planes.size(), r.range, masked);
}

}  // namespace bendrt
