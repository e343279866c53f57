#include "materials/btf/dome1_sampling.h"

#include <cmath>

namespace bendrt {

std::vector<BtfDirection> Dome1Directions() {
    const double theta[10] = {0, 11, 23.5, 30, 37.5, 45, 52.5, 60, 67.5, 75};
    const int count[10] = {1, 6, 12, 12, 12, 18, 18, 24, 24, 24};
    const double offset[10] = {0, 15, 0, 15, 0, 0, 7.5, 0, 7.5, 0};
    std::vector<BtfDirection> d;
    for (int r = 0; r < 10; ++r)
        for (int i = 0; i < count[r]; ++i) {
            double phi = offset[r] + 360.0 * i / count[r];
            if (phi >= 180) phi -= 360;
            d.push_back({float(theta[r] * M_PI / 180), float(phi * M_PI / 180)});
        }
    return d;
}

}  // namespace bendrt
