// The one way an edit operator meets a texture's planes, the same for every operator and every
// material: E = R^-1 o blend_alpha(op, id) o R.
//   R      range transform: ln(x + 1e-5) ("log") or x ("linear"); planes stored log-encoded
//          (a BTF's Y eigen-textures hold ln(Y + 1e-5)) are already in the log domain;
//   op     the operator, on planes in that domain;
//   blend  alpha * op(R x) + (1 - alpha) * R x per texel — the mask blends in the range domain,
//          so a masked edit of eigen-textures equals the masked edit of every decoded texture.
// Image groups are one plane, or three linear planes taken as RGB: only luminance (BT.601 Y) is
// edited and the chroma ratios are kept, RGB' = s (RGB + eps) - eps with s = (Y' + eps)/(Y + eps).
// Component groups (a BTF's eigen-textures) edit every plane independently; there the operator
// must be linear and the range must be the planes' stored domain (otherwise the edit would not
// be the edit of the decoded textures: refused, never approximated).
#pragma once
#include <span>
#include <string>
#include <vector>

#include "editops/edit_domain.h"
#include "editops/edit_operator.h"
#include "editops/texture_stack.h"

namespace bendrt {

// Applies `op` with `settings` to `planes` of `stack`. `mask` is H x W alpha in [0, 1] or empty.
// Throws EditParamError: "range" for a component group whose stored domain is not the range,
// "mask" for a mask of the wrong size, the operator's own errors; std::invalid_argument for an
// image group of neither one nor three planes or a non-linear operator on components.
void ApplyEdit(const EditOperator &op, const EditOpSettings &settings, TextureStack &stack,
               const std::vector<int> &planes, EditMode mode, EditRange range, std::span<const float> mask = {});

// What ApplyEdit does besides the operator: the range, the blend domain, the RGB handling.
std::string ExplainEditPipeline(EditMode mode, size_t planes, EditRange range, bool masked);

}  // namespace bendrt
