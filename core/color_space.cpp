#include "core/color_space.h"

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>

#include "core/cie_data.h"

namespace bendrt {

Matrix3d Multiply(const Matrix3d &a, const Matrix3d &b) {
    Matrix3d r{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) r[size_t(3 * i + j)] += a[size_t(3 * i + k)] * b[size_t(3 * k + j)];
    return r;
}

Matrix3d Inverse(const Matrix3d &m) {
    const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> a(m.data());
    Eigen::FullPivLU<Eigen::Matrix3d> lu(a);
    if (!lu.isInvertible()) throw std::invalid_argument("singular colour matrix");
    Matrix3d r;
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.data()) = lu.inverse();
    return r;
}

std::array<double, 3> Apply(const Matrix3d &m, const std::array<double, 3> &v) {
    return {m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
            m[6] * v[0] + m[7] * v[1] + m[8] * v[2]};
}

RGBColorSpace::RGBColorSpace(std::string name, std::array<double, 2> r, std::array<double, 2> g,
                             std::array<double, 2> b, double (*illuminant)(double))
    : name_(std::move(name)), illuminant_(illuminant) {
    double X = 0, Y = 0, Z = 0;
    for (int l = int(kLambdaMin); l <= int(kLambdaMax); ++l) {
        double e = illuminant(l);
        X += CieX(float(l)) * e;
        Y += CieY(float(l)) * e;
        Z += CieZ(float(l)) * e;
    }
    illuminantScale_ = CieYIntegral() / Y;
    const std::array<double, 3> white{X / Y, 1, Z / Y};
    auto fromxy = [](const std::array<double, 2> &c) {
        return std::array<double, 3>{c[0] / c[1], 1, (1 - c[0] - c[1]) / c[1]};
    };
    auto R = fromxy(r), G = fromxy(g), B = fromxy(b);
    Matrix3d primaries{R[0], G[0], B[0], R[1], G[1], B[1], R[2], G[2], B[2]};
    auto s = Apply(Inverse(primaries), white);
    xyzFromRGB_ = Multiply(primaries, Matrix3d{s[0], 0, 0, 0, s[1], 0, 0, 0, s[2]});
    rgbFromXYZ_ = Inverse(xyzFromRGB_);
}

RGB RGBColorSpace::ToRGB(const std::array<double, 3> &xyz) const {
    auto v = Apply(rgbFromXYZ_, xyz);
    return RGB(float(v[0]), float(v[1]), float(v[2]));
}

std::array<double, 3> RGBColorSpace::ToXYZ(const RGB &rgb) const { return Apply(xyzFromRGB_, {rgb.r, rgb.g, rgb.b}); }

SpectrumFitTarget RGBColorSpace::FitTarget() const {
    return SpectrumFitTarget{[this](double l) { return Illuminant(l); }, rgbFromXYZ_, xyzFromRGB_};
}

const RGBColorSpace &RGBColorSpace::SRGB() {
    static const RGBColorSpace cs("srgb", {0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06},
                                  [](double l) { return double(CieD65(float(l))); });
    return cs;
}

}  // namespace bendrt
