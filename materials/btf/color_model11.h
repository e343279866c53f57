// UBO2014 colour model 11 (btflib's Ylog_UdivY_VdivY): BT.601 YUV of linear RGB stored as
// (ln(Y + eps), U / (Y + eps), V / (Y + eps)), eps = 1e-5; DfmfBtf decodes it.
#pragma once
#include <algorithm>
#include <cmath>

#include "core/luma.h"
#include "core/color.h"

namespace bendrt {

inline void EncodeColorModel11(const RGB &c, float d[3]) {
    constexpr float kEps = 1e-5f;
    const float Y = Bt601Luma(c.r, c.g, c.b);
    const float U = -0.14714f * c.r - 0.28886f * c.g + 0.436f * c.b;
    const float V = 0.615f * c.r - 0.51499f * c.g - 0.10001f * c.b;
    const float y = std::max(Y, 0.f) + kEps;
    d[0] = std::log(y);
    d[1] = U / y;
    d[2] = V / y;
}

}  // namespace bendrt
