// libbendrt_heavy.so, the library of functions whose dependencies are slow to load (OpenImageIO,
// OpenCV's contrib and video modules; plugins/bendrt_heavy.cpp), opened with dlopen on first use.
// It is looked for in $BENDRT_HEAVY_LIBRARY, next to the running executable, then in
// ../lib/bendrt. Below renderer, materials and editops: each part declares the table of
// functions it needs (core/heavy_library.h, editops/masks/tile_mask_vision.h).
#pragma once

namespace bendrt {

// The table the library's function `symbol` returns (its first member: int version). Throws
// std::runtime_error saying where the library was looked for, or that it is another version.
const void *OnDemandTable(const char *symbol, int version);

}  // namespace bendrt
