// How a texture's planes meet an edit: the range transform the edit runs in and whether the
// planes are one image or independent components. Materials declare these for their groups
// (materials/editable_data.h) without knowing any edit code; edit_pipeline.h applies them.
#pragma once

namespace bendrt {

enum class EditRange { Log, Linear };
enum class EditMode {
    Image,       // one plane, or three RGB planes edited in luminance
    Components,  // every plane independently (eigen-textures of a linear decomposition)
};

inline constexpr double kEditEps = 1e-5;  // the range transform's (and colour model 11's) epsilon

const char *EditRangeName(EditRange r);

}  // namespace bendrt
