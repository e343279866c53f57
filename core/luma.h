// BT.601 luma, Y = 0.299 R + 0.587 G + 0.114 B: the Y of UBO2014's colour model 11
// (materials/btf/color_model11.h), the channel the edit pipeline edits in RGB groups, and the grey
// of comparison images. Not the renderer's Rec. 709 luminance (RGB::Luminance, core/color.h).
// T is the arithmetic's precision (float for the colour model's bit-exact files, double elsewhere).
#pragma once

namespace bendrt {

template <typename T> constexpr T Bt601Luma(T r, T g, T b) { return T(0.299) * r + T(0.587) * g + T(0.114) * b; }

}  // namespace bendrt
