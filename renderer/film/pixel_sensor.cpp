#include "renderer/film/pixel_sensor.h"

#include <cmath>

#include "core/color_space.h"
#include "core/spectra.h"
#include "core/spectrum.h"

namespace bendrt {

namespace {
using Mat3 = Matrix3d;
// Bradford's cone space (the matrix pbrt-v4 uses).
const Mat3 kLMSFromXYZ{0.8951, 0.2664, -0.1614, -0.7502, 1.7135, 0.0367, 0.0389, -0.0685, 1.0296};

std::array<double, 3> XYZFromxy(double x, double y) { return {x / y, 1, (1 - x - y) / y}; }
}  // namespace

std::array<double, 2> IlluminantChromaticity(double kelvin) {
    // pbrt-v4 corrects the temperature for the revised radiation constant c2 first.
    const double cct = kelvin * 1.4388 / 1.4380;
    if (cct < 4000) {
        auto xyz = SpectrumToXYZ(BlackbodySpectrum(float(cct)));
        double sum = xyz[0] + xyz[1] + xyz[2];
        return {xyz[0] / sum, xyz[1] / sum};
    }
    // The CIE daylight locus (CIE 015, for 4000 K to 25000 K).
    const double t = cct, t2 = t * t, t3 = t2 * t;
    double x = t <= 7000 ? -4.6070e9 / t3 + 2.9678e6 / t2 + 0.09911e3 / t + 0.244063
                         : -2.0064e9 / t3 + 1.9018e6 / t2 + 0.24748e3 / t + 0.237040;
    double y = -3 * x * x + 2.870 * x - 0.275;
    return {x, y};
}

RGB PixelSensor::ToRGB(const SampledSpectrum &L, const SampledWavelengths &lambda) const {
    if (lambda.IsRGB()) return Apply(bendrt::ToRGB(L));
    SampledSpectrum v = L / lambda.PDF();
    std::array<double, 3> xyz{0, 0, 0};
    for (int i = 0; i < kSpectrumSamples; ++i) {
        xyz[0] += CieX(lambda[i]) * v[i];
        xyz[1] += CieY(lambda[i]) * v[i];
        xyz[2] += CieZ(lambda[i]) * v[i];
    }
    const double norm = 1 / (kSpectrumSamples * CieYIntegral());
    for (double &c : xyz) c *= norm;
    return Apply(RGBColorSpace::SRGB().ToRGB(xyz));
}

PixelSensor CreatePixelSensor(const ParameterDictionary &film, float exposureTime, const FileLoc &loc) {
    PixelSensor s;
    const float iso = film.GetOneFloat("iso", 100);
    if (!(iso > 0)) throw UserError(film.Find("iso")->loc, "\"iso\": must be positive");
    s.imagingRatio = exposureTime * iso / 100;
    float whiteBalance = film.GetOneFloat("whitebalance", 0);
    const std::string sensor = film.GetOneString("sensor", "cie1931");
    if (sensor != "cie1931") {
        Warning(&film.Find("sensor")->loc, "sensor \"" + sensor +
                                               "\": its spectral response is not simulated; rendered as \"cie1931\"");
        if (whiteBalance == 0) whiteBalance = 6500;  // pbrt-v4's default for measured sensors
    }
    if (whiteBalance < 0) throw UserError(film.Find("whitebalance")->loc, "\"whitebalance\": must not be negative");
    (void)loc;
    if (whiteBalance == 0) return s;
    // From the illuminant's white to the output's: sRGB's, the XYZ of RGB (1, 1, 1).
    const RGBColorSpace &cs = RGBColorSpace::SRGB();
    auto [sx, sy] = IlluminantChromaticity(whiteBalance);
    auto src = Apply(kLMSFromXYZ, XYZFromxy(sx, sy)), dst = Apply(kLMSFromXYZ, cs.ToXYZ(RGB(1.f)));
    Mat3 diag{dst[0] / src[0], 0, 0, 0, dst[1] / src[1], 0, 0, 0, dst[2] / src[2]};
    Mat3 m = Multiply(cs.RGBFromXYZ(),
                      Multiply(Inverse(kLMSFromXYZ), Multiply(diag, Multiply(kLMSFromXYZ, cs.XYZFromRGB()))));
    for (int i = 0; i < 9; ++i) s.balance[size_t(i)] = float(m[size_t(i)]);
    return s;
}

}  // namespace bendrt
