#include "renderer/film/pixel_sensor.h"

#include <Eigen/Dense>
#include <cmath>

#include "core/camera_responses.h"
#include "core/cie_data.h"
#include "renderer/film/color_checker.h"

namespace bendrt {

namespace {

constexpr int kFirst = int(kLambdaMin), kSamples = int(kLambdaMax) - int(kLambdaMin) + 1;
// Bradford's cone space (the matrix pbrt-v4 uses).
const Matrix3d kLMSFromXYZ{0.8951, 0.2664, -0.1614, -0.7502, 1.7135, 0.0367, 0.0389, -0.0685, 1.0296};
const Matrix3d kIdentity{1, 0, 0, 0, 1, 0, 0, 0, 1};

template <class F>
std::vector<float> Dense(F f) {
    std::vector<float> v(kSamples);
    for (int i = 0; i < kSamples; ++i) v[size_t(i)] = float(f(float(kFirst + i)));
    return v;
}

std::array<double, 2> Chromaticity(const std::array<double, 3> &xyz) {
    const double sum = xyz[0] + xyz[1] + xyz[2];
    return {xyz[0] / sum, xyz[1] / sum};
}


std::array<float, 9> ToFloat(const Matrix3d &m) {
    std::array<float, 9> f;
    for (size_t i = 0; i < 9; ++i) f[i] = float(m[i]);
    return f;
}

// XYZ to XYZ: the white illuminant's chromaticity to the output's white (none: identity).
Matrix3d BalanceTo(const Spectrum *white, const RGBColorSpace &output) {
    return white ? WhiteBalance(Chromaticity(SpectrumToXYZ(*white)), output.White()) : kIdentity;
}

// The RGB basis' values are linear sRGB: balanced in XYZ, then to the output space.
Matrix3d RGBBasisBalance(const Spectrum *white, const RGBColorSpace &output) {
    return Multiply(output.RGBFromXYZ(), Multiply(BalanceTo(white, output), RGBColorSpace::SRGB().XYZFromRGB()));
}

// pbrt-v4's ProjectReflectance: a reflectance under an illuminant seen through three curves,
// divided by the second curve's response to the illuminant alone (1 nm sums).
template <class Illuminant>
std::array<double, 3> Project(const Spectrum &reflectance, Illuminant illuminant,
                              const std::array<std::vector<float>, 3> &curves) {
    std::array<double, 3> r{0, 0, 0};
    double norm = 0;
    for (int i = 0; i < kSamples; ++i) {
        const float lambda = float(kFirst + i);
        const double e = illuminant(lambda), re = reflectance(lambda) * e;
        norm += curves[1][size_t(i)] * e;
        for (size_t c = 0; c < 3; ++c) r[c] += curves[c][size_t(i)] * re;
    }
    for (double &v : r) v /= norm;
    return r;
}

double InnerProduct(const Spectrum &s, const std::vector<float> &curve) {
    double sum = 0;
    for (int i = 0; i < kSamples; ++i) sum += s(float(kFirst + i)) * curve[size_t(i)];
    return sum;
}

std::array<std::vector<float>, 3> CieCurves() { return {Dense(&CieX), Dense(&CieY), Dense(&CieZ)}; }

}  // namespace

Matrix3d WhiteBalance(std::array<double, 2> src, std::array<double, 2> dst) {
    auto xyzOf = [](std::array<double, 2> xy) { return std::array<double, 3>{xy[0] / xy[1], 1, (1 - xy[0] - xy[1]) / xy[1]}; };
    const auto s = Apply(kLMSFromXYZ, xyzOf(src)), d = Apply(kLMSFromXYZ, xyzOf(dst));
    const Matrix3d scale{d[0] / s[0], 0, 0, 0, d[1] / s[1], 0, 0, 0, d[2] / s[2]};
    return Multiply(Inverse(kLMSFromXYZ), Multiply(scale, kLMSFromXYZ));
}

PixelSensor::PixelSensor(std::array<std::vector<float>, 3> curves, const Matrix3d &xyzFromSensor,
                         const Matrix3d &rgbBasis, float imagingRatio, const RGBColorSpace &output)
    : curves_(std::move(curves)),
      xyzFromSensor_(xyzFromSensor),
      outputFromSensor_(ToFloat(Multiply(output.RGBFromXYZ(), xyzFromSensor))),
      rgbBasisBalance_(ToFloat(rgbBasis)),
      imagingRatio_(imagingRatio),
      output_(&output) {}

PixelSensor PixelSensor::Cie1931(const Spectrum *white, float imagingRatio, const RGBColorSpace &output) {
    return PixelSensor(CieCurves(), BalanceTo(white, output), RGBBasisBalance(white, output), imagingRatio, output);
}

PixelSensor PixelSensor::Camera(const Spectrum &r, const Spectrum &g, const Spectrum &b, const Spectrum &white,
                                float imagingRatio, const RGBColorSpace &output) {
    auto eval = [](const Spectrum &s) { return [&s](float l) { return s(l); }; };
    std::array<std::vector<float>, 3> camera{Dense(eval(r)), Dense(eval(g)), Dense(eval(b))};
    const auto cie = CieCurves();
    const RGBColorSpace &cs = output;
    // The swatches' XYZ under the output's illuminant, scaled as pbrt-v4 does so that the camera's
    // green and the observer's Y agree on the white illuminant.
    const double whiteScale = InnerProduct(white, cie[1]) / InnerProduct(white, camera[1]);
    Eigen::Matrix<double, kColorCheckerSwatches, 3> cameraRGB, xyz;
    for (int i = 0; i < kColorCheckerSwatches; ++i) {
        const Spectrum &refl = ColorCheckerReflectance(i);
        const auto c = Project(refl, [&](float l) { return white(l); }, camera);
        const auto x = Project(refl, [&](float l) { return cs.Illuminant(l); }, cie);
        for (int k = 0; k < 3; ++k) {
            cameraRGB(i, k) = c[size_t(k)];
            xyz(i, k) = x[size_t(k)] * whiteScale;
        }
    }
    // xyz_i = M camera_i in the least-squares sense: cameraRGB M^T = xyz.
    const Eigen::Matrix3d mt = cameraRGB.colPivHouseholderQr().solve(xyz);
    Matrix3d m;
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) m[size_t(3 * row + col)] = mt(col, row);
    return PixelSensor(std::move(camera), m, RGBBasisBalance(&white, output), imagingRatio, output);
}

float PixelSensor::Curve(int c, float lambda) const {
    const float x = lambda - float(kFirst);
    if (!(x >= 0) || x > float(kSamples - 1)) return 0;
    const int i = std::min(int(x), kSamples - 2);
    const float t = x - float(i);
    const auto &v = curves_[size_t(c)];
    return v[size_t(i)] + t * (v[size_t(i + 1)] - v[size_t(i)]);
}

std::array<double, 3> PixelSensor::SensorResponse(const Spectrum &s) const {
    std::array<double, 3> r;
    for (size_t c = 0; c < 3; ++c) r[c] = InnerProduct(s, curves_[c]) / CieYIntegral();
    return r;
}

RGB PixelSensor::ToRGB(const SampledSpectrum &L, const SampledWavelengths &lambda) const {
    auto apply = [this](const std::array<float, 9> &m, float a, float b, float c) {
        return RGB(m[0] * a + m[1] * b + m[2] * c, m[3] * a + m[4] * b + m[5] * c, m[6] * a + m[7] * b + m[8] * c) *
               imagingRatio_;
    };
    if (lambda.IsRGB()) {
        const RGB c = bendrt::ToRGB(L);
        return apply(rgbBasisBalance_, c.r, c.g, c.b);
    }
    const SampledSpectrum v = L / lambda.PDF();
    float s[3] = {0, 0, 0};
    for (int i = 0; i < kSpectrumSamples; ++i)
        for (int c = 0; c < 3; ++c) s[c] += Curve(c, lambda[i]) * v[i];
    const float norm = float(1 / (kSpectrumSamples * CieYIntegral()));
    return apply(outputFromSensor_, s[0] * norm, s[1] * norm, s[2] * norm);
}

PixelSensor CreatePixelSensor(const ParameterDictionary &film, float exposureTime, const FileLoc &) {
    const float iso = film.GetOneFloat("iso", 100);
    if (!(iso > 0)) throw UserError(film.Find("iso")->loc, "\"iso\": must be positive");
    const float imagingRatio = exposureTime * iso / 100;
    float whiteBalance = film.GetOneFloat("whitebalance", 0);
    if (whiteBalance < 0) throw UserError(film.Find("whitebalance")->loc, "\"whitebalance\": must not be negative");
    const std::string sensor = film.GetOneString("sensor", "cie1931");
    if (sensor != "cie1931" && whiteBalance == 0) whiteBalance = 6500;  // pbrt-v4's default for cameras
    const auto white = whiteBalance > 0 ? CieIlluminantD(whiteBalance) : nullptr;
    if (sensor == "cie1931") return PixelSensor::Cie1931(white.get(), imagingRatio, film.ColorSpace());
    const CameraResponse *camera = FindCameraResponse(sensor);
    if (!camera) {
        std::string names = "cie1931";
        for (const auto &n : CameraSensorNames()) names += ", " + n;
        throw UserError(film.Find("sensor")->loc, "\"sensor\": unknown sensor \"" + sensor + "\" (known: " + names + ")");
    }
    return PixelSensor::Camera(*camera->rgb[0], *camera->rgb[1], *camera->rgb[2], *white, imagingRatio,
                               film.ColorSpace());
}

}  // namespace bendrt
