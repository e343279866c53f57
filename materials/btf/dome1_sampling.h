// The 151-direction "UBO Dome 1" sampling of the Bonn camera dome (ubo2014-format.md §2): rings
// of constant polar angle (0, 11, 23.5, 30, 37.5, 45, 52.5, 60, 67.5, 75 degrees) with 1, 6, 12,
// 12, 12, 18, 18, 24, 24, 24 equally spaced azimuths from a ring offset (0, 15, 0, 15, 0, 0, 7.5,
// 0, 7.5, 0 degrees), azimuths >= 180 mapped to [-180, 180); zenith first, rings by increasing
// theta, azimuths increasing from the offset. Used to bake BTFs; readers use the file's list.
#pragma once
#include <vector>

#include "materials/btf/ubo2014_file.h"

namespace bendrt {

std::vector<BtfDirection> Dome1Directions();

}  // namespace bendrt
