#include "core/rgb_to_spectrum.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/vecmath.h"

// The colour spaces' tables, one after another in RGBColorSpace::All()'s order, fitted at build
// time (tools/make_rgb_spectrum_tables.cpp) and embedded by the generated rgb_spectrum_tables.S.
extern "C" const float bendrt_rgb_spectrum_tables[];
extern "C" const float bendrt_rgb_spectrum_tables_end[];

namespace bendrt {

float RGBSigmoidPolynomial::MaxValue() const {
    // The sigmoid is monotone in x, so the maximum is at an end or at the parabola's vertex.
    float m = std::max((*this)(360.f), (*this)(830.f));
    if (c0 != 0) {
        float vertex = -c1 / (2 * c0);
        if (vertex >= 360 && vertex <= 830) m = std::max(m, (*this)(vertex));
    }
    return m;
}

RGBToSpectrumTable::RGBToSpectrumTable(std::span<const float> data) : data_(data) {
    if (data.size() != kRGBToSpectrumTableFloats) throw std::invalid_argument("RGB-to-spectrum table of the wrong size");
}

RGBSigmoidPolynomial RGBToSpectrumTable::operator()(RGB rgb) const {
    for (int c = 0; c < 3; ++c) rgb[c] = std::clamp(rgb[c], 0.f, 1.f);
    // Greys are exact without the table: the constant sigmoid of value v.
    if (rgb.r == rgb.g && rgb.g == rgb.b) {
        float v = rgb.r;
        if (v <= 0) return {0, 0, -Infinity};
        if (v >= 1) return {0, 0, Infinity};
        return {0, 0, (v - 0.5f) / std::sqrt(v * (1 - v))};
    }
    const int res = kRGBToSpectrumRes;
    int maxc = rgb.r > rgb.g ? (rgb.r > rgb.b ? 0 : 2) : (rgb.g > rgb.b ? 1 : 2);
    float z = rgb[maxc];
    float x = rgb[(maxc + 1) % 3] * (res - 1) / z, y = rgb[(maxc + 2) % 3] * (res - 1) / z;
    int xi = std::min(int(x), res - 2), yi = std::min(int(y), res - 2);
    static const std::array<float, kRGBToSpectrumRes> zNodes = [] {
        std::array<float, kRGBToSpectrumRes> n{};
        for (int k = 0; k < kRGBToSpectrumRes; ++k) n[size_t(k)] = ZNode(k);
        return n;
    }();
    // The last node below z (nodes increase).
    int zi = int(std::upper_bound(zNodes.begin() + 1, zNodes.end() - 1, z) - zNodes.begin()) - 1;
    float dx = x - float(xi), dy = y - float(yi), dz = (z - zNodes[size_t(zi)]) / (zNodes[size_t(zi + 1)] - zNodes[size_t(zi)]);
    float c[3] = {0, 0, 0};
    for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b)
            for (int d = 0; d < 2; ++d) {
                float w = (a ? dz : 1 - dz) * (b ? dy : 1 - dy) * (d ? dx : 1 - dx);
                const float *e = data_.data() + ((size_t(maxc * res + zi + a) * res + yi + b) * res + xi + d) * 3;
                for (int i = 0; i < 3; ++i) c[i] += w * e[i];
            }
    return {c[0], c[1], c[2]};
}

const RGBToSpectrumTable &RGBToSpectrumTable::Embedded(int index) {
    static const std::vector<RGBToSpectrumTable> tables = [] {
        const size_t size = kRGBToSpectrumTableFloats;
        const std::span<const float> all(bendrt_rgb_spectrum_tables, bendrt_rgb_spectrum_tables_end);
        if (all.size() % size != 0) throw std::logic_error("embedded RGB-to-spectrum tables of the wrong size");
        std::vector<RGBToSpectrumTable> t;
        for (size_t i = 0; i < all.size() / size; ++i) t.emplace_back(all.subspan(i * size, size));
        return t;
    }();
    if (index < 0 || size_t(index) >= tables.size())
        throw std::invalid_argument("no embedded RGB-to-spectrum table " + std::to_string(index));
    return tables[size_t(index)];
}

}  // namespace bendrt
