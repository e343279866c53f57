// Edits of a BTF's eigen-textures (the spatial factors SxV): "group" Y (default), U or V names
// the stored channel; every eigen-texture of the group is edited with the same operator. For
// linear operators (bend) this equals editing every decoded texture of the channel, because
// decompression is linear; colour model 11 stores ln(Y + eps), so Y is already in the log
// range and U, V are edited as stored. A mask blends per texel, exactly, per eigen-texture.
#pragma once
#include <memory>
#include <span>

#include "materials/btf/dfmf_btf.h"
#include "renderer/core/paramdict.h"

namespace bendrt {

std::shared_ptr<DfmfBtf> EditBtf(const DfmfBtf &btf, const std::string &op, const ParameterDictionary &params,
                                 const FileLoc &loc, std::span<const float> mask);

}  // namespace bendrt
