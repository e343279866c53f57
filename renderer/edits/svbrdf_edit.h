// Edits of SVBRDF maps: the "group" parameter names the planes (Rd, Rs: RGB; nu, nv, H: one
// plane each; default Rd), the operator runs on a copy (copy-on-write: the same file may also
// be used unedited), and the result is brought back into the model's domain (Rd, Rs >= 0,
// Rd + Rs <= 1 by lowering Rd, exponents >= 0) before ParametersChanged() rebuilds the
// derived data.
#pragma once
#include <memory>
#include <span>

#include "materials/svbrdf_maps.h"
#include "renderer/core/paramdict.h"

namespace bendrt {

struct SvbrdfEditResult {
    std::shared_ptr<SvbrdfMaps> maps;
    size_t clampedTexels = 0;  // texels brought back into the model's domain
};

// `params` must not have had "mask" read by anyone but the caller; "group" is read here.
SvbrdfEditResult EditSvbrdf(const SvbrdfMaps &maps, const std::string &op, const ParameterDictionary &params,
                            const FileLoc &loc, std::span<const float> mask);

}  // namespace bendrt
