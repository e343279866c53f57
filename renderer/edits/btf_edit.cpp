#include "renderer/edits/btf_edit.h"

#include "renderer/edits/edit_registry.h"

namespace bendrt {

std::shared_ptr<DfmfBtf> EditBtf(const DfmfBtf &btf, const std::string &op, const ParameterDictionary &params,
                                 const FileLoc &loc, std::span<const float> mask) {
    const bool fmf = btf.File().format == BtfFormat::FMF;
    std::string group = params.GetOneString("group", fmf ? "RGB" : "Y");
    TextureStack stack = btf.EigenTextures();
    std::vector<int> planes = stack.Group(group);
    if (planes.empty()) {
        const ParsedParameter *g = params.Find("group");
        throw UserError(g ? g->loc : loc, "\"group\": \"" + group + "\" is not a group of this BTF (" +
                                              (fmf ? std::string("RGB") : std::string("Y, U, V")) + ")");
    }
    if (group != "Y" && params.GetOneString("range", "") == "log")
        throw UserError(params.Find("range")->loc, "\"range\": \"log\" applies to the Y eigen-textures only");
    // Eigen-textures are components, not intensities: none gets a range transform here (Y is
    // stored as ln(Y + eps) already; U and V as ratios).
    TextureStack edited(stack.Width(), stack.Height(), stack.MmPerTexel());
    for (int p = 0; p < stack.NumPlanes(); ++p) {
        std::vector<float> v(stack.Plane(p).begin(), stack.Plane(p).end());
        edited.AddPlane(stack.PlaneName(p), std::move(v), PlaneEncoding::Log);
    }
    ApplyEditOp(op, edited, planes, params, loc, mask, /*eachPlane=*/true);
    auto out = std::make_shared<DfmfBtf>(btf);
    out->SetEigenTextures(edited);
    return out;
}

}  // namespace bendrt
