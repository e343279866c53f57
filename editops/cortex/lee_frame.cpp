#include "editops/cortex/lee_frame.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace bendrt {

LeeFrame MakeLeeFrame(int rows, int cols, int orientations, int stepsPerOctave, double stride) {
    constexpr double kPi = std::numbers::pi;
    const double kappa = std::sqrt(2 * std::log(2.0)) * (std::exp2(1.5) + 1) / (std::exp2(1.5) - 1);  // 1.5 octaves
    LeeFrame frame;
    const int wc = cols / 2 + 1;
    frame.highestFrequency = 0.4;
    frame.lowestFrequency = 1.0 / std::max(rows, cols);
    const int steps = int(std::floor(stepsPerOctave * std::log2(frame.highestFrequency / frame.lowestFrequency))) + 1;
    std::vector<double> s(size_t(rows) * wc, 0.0);
    const double dc = std::exp(-kappa * kappa / 2);
    for (int j = 0; j < steps; ++j) {
        const double nu = frame.highestFrequency * std::exp2(-double(j) / stepsPerOctave);
        const double sx = kappa / (2 * kPi * nu), sy = 2 * sx, delta = stride / nu;
        for (int o = 0; o < orientations; ++o) {
            const double th = 2 * kPi * o / orientations, c = std::cos(th), sn = std::sin(th);
            for (int ky = 0; ky < rows; ++ky) {
                const double fy = (ky <= rows / 2 ? ky : ky - rows) / double(rows);
                for (int kx = 0; kx < wc; ++kx) {
                    const double fx = kx / double(cols);
                    // Both half-planes: the r2c bin (fx, fy) also stands for (-fx, -fy).
                    double sum = 0;
                    for (int sign : {1, -1}) {
                        const double gx = sign * fx, gy = sign * fy;
                        const double u = gx * c + gy * sn, v = -gx * sn + gy * c;
                        const double g = std::exp(-2 * kPi * kPi * (sx * sx * (u - nu) * (u - nu) + sy * sy * v * v)) -
                                         dc * std::exp(-2 * kPi * kPi * (sx * sx * u * u + sy * sy * v * v));
                        sum += g * g;
                    }
                    // L2-normalised wavelets have |ψ̂|² ∝ 1/ν² at the peak; translations every Δ = stride/ν
                    // weigh them by 1/Δ²: the product is scale-free (1/stride²).
                    s[size_t(ky) * wc + kx] += 0.5 * sum / (nu * nu * delta * delta);
                }
            }
        }
        frame.wavelets += orientations;
    }
    // Bounds over the frequencies the family is meant to cover: from two octaves above the lowest
    // wavelet to the highest (beyond them a frame of finitely many scales cannot be tight).
    frame.lower = std::numeric_limits<double>::max();
    for (int ky = 0; ky < rows; ++ky)
        for (int kx = 0; kx < wc; ++kx) {
            const double fy = (ky <= rows / 2 ? ky : ky - rows) / double(rows), f = std::hypot(kx / double(cols), fy);
            if (f < 4 * frame.lowestFrequency || f > frame.highestFrequency) continue;
            frame.lower = std::min(frame.lower, s[size_t(ky) * wc + kx]);
            frame.upper = std::max(frame.upper, s[size_t(ky) * wc + kx]);
        }
    const double scale = 2 / (frame.lower + frame.upper);
    frame.transfer.resize(s.size());
    for (size_t i = 0; i < s.size(); ++i) frame.transfer[i] = scale * s[i];
    frame.transfer[0] = 1;  // the mean, which the wavelets do not carry
    return frame;
}

}  // namespace bendrt
