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

RGBColorSpace::RGBColorSpace(std::string name, int index, std::array<double, 2> r, std::array<double, 2> g,
                             std::array<double, 2> b, double (*illuminant)(double))
    : name_(std::move(name)), index_(index), primaries_{r[0], r[1], g[0], g[1], b[0], b[1]}, illuminant_(illuminant) {
    double X = 0, Y = 0, Z = 0;
    for (int l = int(kLambdaMin); l <= int(kLambdaMax); ++l) {
        double e = illuminant(l);
        X += CieX(float(l)) * e;
        Y += CieY(float(l)) * e;
        Z += CieZ(float(l)) * e;
    }
    illuminantScale_ = CieYIntegral() / Y;
    const std::array<double, 3> white{X / Y, 1, Z / Y};
    white_ = {X / (X + Y + Z), Y / (X + Y + Z)};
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

RGB RGBColorSpace::Convert(const RGB &rgb, const RGBColorSpace &to) const {
    return &to == this ? rgb : to.ToRGB(ToXYZ(rgb));
}

std::array<double, 3> RGBColorSpace::ToXYZ(const RGB &rgb) const { return Apply(xyzFromRGB_, {rgb.r, rgb.g, rgb.b}); }

SpectrumFitTarget RGBColorSpace::FitTarget() const {
    return SpectrumFitTarget{[this](double l) { return Illuminant(l); }, rgbFromXYZ_, xyzFromRGB_};
}

std::array<float, 8> RGBColorSpace::Chromaticities() const {
    std::array<float, 8> c;
    for (size_t i = 0; i < 6; ++i) c[i] = float(primaries_[i]);
    c[6] = float(white_[0]);
    c[7] = float(white_[1]);
    return c;
}

namespace {
double D65(double l) { return CieD65(float(l)); }
// The ACES white: CIE daylight at the chromaticity ACES specifies (0.32168, 0.33767), the "D60"
// of its illuminant.
double AcesD60(double l) { return CieDaylight(0.32168, 0.33767, float(l)); }
}  // namespace

const std::vector<const RGBColorSpace *> &RGBColorSpace::All() {
    // pbrt-v4's primaries (colorspace.cpp): sRGB / BT.709, DCI-P3 with a D65 white, ITU-R BT.2020
    // and ACES2065-1 (AP0, whose green and blue lie outside the spectral locus).
    static const RGBColorSpace srgb("srgb", 0, {0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06}, &D65);
    static const RGBColorSpace p3("dci-p3", 1, {0.680, 0.320}, {0.265, 0.690}, {0.150, 0.060}, &D65);
    static const RGBColorSpace rec2020("rec2020", 2, {0.708, 0.292}, {0.170, 0.797}, {0.131, 0.046}, &D65);
    static const RGBColorSpace aces("aces2065-1", 3, {0.7347, 0.2653}, {0.0, 1.0}, {0.0001, -0.0770}, &AcesD60);
    static const std::vector<const RGBColorSpace *> all{&srgb, &p3, &rec2020, &aces};
    return all;
}

const RGBColorSpace &RGBColorSpace::SRGB() { return *All()[0]; }

const RGBColorSpace *RGBColorSpace::Named(const std::string &name) {
    for (const RGBColorSpace *cs : All())
        if (cs->Name() == name) return cs;
    return nullptr;
}

const RGBColorSpace *RGBColorSpace::WithChromaticities(const std::array<float, 8> &c) {
    for (const RGBColorSpace *cs : All()) {
        const auto own = cs->Chromaticities();
        bool same = true;
        for (size_t i = 0; i < 8; ++i) same = same && std::abs(own[i] - c[i]) < 1e-3f;
        if (same) return cs;
    }
    return nullptr;
}

}  // namespace bendrt
