#include "core/spectrum.h"

#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

#include "core/spectra.h"

namespace bendrt {

namespace {
// Linear sRGB of a spectrum given as a function of nm: the CIE 1931 observer (core/cie_data), 1 nm sums.
template <typename F> RGB Project(F spectrum) {
    std::array<double, 3> xyz{0, 0, 0};
    for (int l = int(kLambdaMin); l <= int(kLambdaMax); ++l) {
        double s = spectrum(double(l));
        xyz[0] += s * CieX(float(l));
        xyz[1] += s * CieY(float(l));
        xyz[2] += s * CieZ(float(l));
    }
    return RGBColorSpace::SRGB().ToRGB(xyz);
}
RGB WhiteRGB() {
    static const RGB w = Project([](double) { return 1.0; });
    return w;
}
}  // namespace

RGB BlackbodyToRGB(float kelvin) {
    if (!(kelvin > 0)) throw std::invalid_argument("blackbody temperature must be positive");
    // The colour a spectral render gives it: CIE 1931 XYZ to linear sRGB, no white division.
    BlackbodySpectrum b(kelvin);
    auto xyz = SpectrumToXYZ(b);
    RGB rgb = RGBColorSpace::SRGB().ToRGB(xyz);
    return xyz[1] > 0 ? rgb / float(xyz[1]) : RGB(0.f);
}

RGB SampledSpectrumToRGB(std::span<const float> p) {
    if (p.size() < 2 || p.size() % 2)
        throw std::invalid_argument("spectrum needs (wavelength, value) pairs");
    for (size_t i = 2; i < p.size(); i += 2)
        if (p[i] <= p[i - 2]) throw std::invalid_argument("spectrum wavelengths must increase");
    size_t n = p.size() / 2;
    auto value = [&](double l) -> double {
        if (l <= p[0]) return p[1];
        if (l >= p[2 * (n - 1)]) return p[2 * n - 1];
        size_t i = 0;
        while (p[2 * (i + 1)] < l) ++i;
        double t = (l - p[2 * i]) / (p[2 * i + 2] - p[2 * i]);
        return (1 - t) * p[2 * i + 1] + t * p[2 * i + 3];
    };
    return Project(value) / WhiteRGB();
}

std::optional<RGB> NamedSpectrumRGB(const std::string &name) {
    // Complex IORs sampled near 650/550/450 nm; glasses by their d-line index.
    static const std::map<std::string, RGB> table = {
        {"metal-Ag-eta", {0.155265f, 0.116723f, 0.138342f}},
        {"metal-Ag-k", {4.82835f, 3.12225f, 2.14696f}},
        {"metal-Al-eta", {1.65746f, 0.880369f, 0.521229f}},
        {"metal-Al-k", {9.22387f, 6.26952f, 4.837f}},
        {"metal-Au-eta", {0.143119f, 0.374957f, 1.44248f}},
        {"metal-Au-k", {3.98316f, 2.38572f, 1.60322f}},
        {"metal-Cu-eta", {0.200438f, 0.924033f, 1.10221f}},
        {"metal-Cu-k", {3.91295f, 2.45285f, 2.14219f}},
        {"metal-CuZn-eta", {0.444f, 0.527f, 1.094f}},
        {"metal-CuZn-k", {3.695f, 2.765f, 1.829f}},
        {"glass-BK7", RGB(1.5168f)},
        {"glass-BAF10", RGB(1.6700f)},
        {"glass-FK51A", RGB(1.4866f)},
        {"glass-LASF9", RGB(1.8503f)},
        {"glass-F5", RGB(1.6034f)},
        {"glass-F10", RGB(1.6200f)},
        {"glass-F11", RGB(1.6210f)},
        {"fused-silica", RGB(1.4585f)},
    };
    auto it = table.find(name);
    if (it != table.end()) return it->second;
    // Standard illuminants, normalised to luminance 1 like pbrt-v4's light spectra. D65 is
    // the working space's white point; the others are represented by their correlated
    // colour temperature as a blackbody (CIE A is defined as one, at 2856 K).
    if (name == "stdillum-D65") return RGB(1.f);
    if (name == "stdillum-A") return BlackbodyToRGB(2856);
    if (name == "stdillum-D50") return BlackbodyToRGB(5003);
    return std::nullopt;
}

}  // namespace bendrt
