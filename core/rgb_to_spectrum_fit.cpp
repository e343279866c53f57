// The build-time half of rgb_to_spectrum.h: Gauss-Newton fits of sigmoid polynomials and the
// whole table. Compiled into the table generator as well as the core library (tests check fits).
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/cie_data.h"
#include "core/rgb_to_spectrum.h"

namespace bendrt {

namespace {

struct FitTables {
    std::vector<double> lambda01;            // normalised wavelengths of the quadrature
    std::vector<std::array<double, 3>> rgb;  // per wavelength: weight x illuminant x CMFs -> RGB
    std::array<double, 3> white;             // XYZ of the illuminant (Y = 1)
    std::array<double, 9> xyzFromRGB;
};

FitTables Prepare(const SpectrumFitTarget &t) {
    FitTables f;
    const double step = 1;  // nm; trapezoid rule over 360..830
    std::vector<std::array<double, 3>> xyz;
    double norm = 0;
    for (double l = kLambdaMin; l <= kLambdaMax + 1e-9; l += step) {
        double w = (l == kLambdaMin || l >= kLambdaMax - 1e-9) ? step / 2 : step;
        double e = t.illuminant(l) * w;
        xyz.push_back({CieX(float(l)) * e, CieY(float(l)) * e, CieZ(float(l)) * e});
        norm += CieY(float(l)) * e;
        f.lambda01.push_back((l - kLambdaMin) / (kLambdaMax - kLambdaMin));
    }
    f.white = {0, 0, 0};
    for (auto &v : xyz) {
        for (double &c : v) c /= norm;
        for (int j = 0; j < 3; ++j) f.white[size_t(j)] += v[size_t(j)];
        const auto &m = t.rgbFromXYZ;
        f.rgb.push_back({m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
                         m[6] * v[0] + m[7] * v[1] + m[8] * v[2]});
    }
    f.xyzFromRGB = t.xyzFromRGB;
    return f;
}


std::array<double, 3> Lab(const FitTables &f, const std::array<double, 3> &rgb) {
    const auto &m = f.xyzFromRGB;
    double xyz[3] = {m[0] * rgb[0] + m[1] * rgb[1] + m[2] * rgb[2], m[3] * rgb[0] + m[4] * rgb[1] + m[5] * rgb[2],
                     m[6] * rgb[0] + m[7] * rgb[1] + m[8] * rgb[2]};
    auto fn = [](double t) {
        const double d = 6.0 / 29;
        return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29;
    };
    double fx = fn(xyz[0] / f.white[0]), fy = fn(xyz[1] / f.white[1]), fz = fn(xyz[2] / f.white[2]);
    return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

// The spectrum's linear RGB and its derivatives in the three coefficients, in one pass over
// the quadrature (the sigmoid's derivative is 1 / (2 (1 + x^2)^(3/2))).
std::array<double, 3> SpectrumRGB(const FitTables &f, const std::array<double, 3> &c, Eigen::Matrix3d *dRGB) {
    std::array<double, 3> out{0, 0, 0};
    dRGB->setZero();
    for (size_t i = 0; i < f.lambda01.size(); ++i) {
        const double l = f.lambda01[i], x = (c[0] * l + c[1]) * l + c[2];
        const double q = 1 / std::sqrt(1 + x * x), s = 0.5 + 0.5 * x * q, ds = 0.5 * q * q * q;
        const double dx[3] = {l * l, l, 1};
        for (int j = 0; j < 3; ++j) {
            const double w = f.rgb[i][size_t(j)];
            out[size_t(j)] += w * s;
            for (int k = 0; k < 3; ++k) (*dRGB)(j, k) += w * ds * dx[k];
        }
    }
    return out;
}

double Fit(const FitTables &f, const std::array<double, 3> &rgb, std::array<double, 3> *c) {
    double norm = 0;
    const auto target = Lab(f, rgb);
    for (int it = 0; it < 15; ++it) {
        Eigen::Matrix3d dRGB;
        const std::array<double, 3> now = SpectrumRGB(f, *c, &dRGB);
        const auto lab = Lab(f, now);
        const std::array<double, 3> r{target[0] - lab[0], target[1] - lab[1], target[2] - lab[2]};
        norm = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
        if (norm < 1e-3) break;  // CIELAB units: far below a just-noticeable difference
        // d residual / d c = -(d Lab / d RGB)(d RGB / d c); Lab's derivative by central
        // differences (cheap: no quadrature), the spectrum's analytically.
        Eigen::Matrix3d dLab;
        const double delta = 1e-6;
        for (int k = 0; k < 3; ++k) {
            std::array<double, 3> lo = now, hi = now;
            lo[size_t(k)] -= delta;
            hi[size_t(k)] += delta;
            const auto a = Lab(f, lo), b = Lab(f, hi);
            for (int j = 0; j < 3; ++j) dLab(j, k) = (b[size_t(j)] - a[size_t(j)]) / (2 * delta);
        }
        const Eigen::Matrix3d J = -dLab * dRGB;
        Eigen::FullPivLU<Eigen::Matrix3d> lu(J);
        if (!lu.isInvertible()) break;
        const Eigen::Vector3d x = lu.solve(Eigen::Vector3d(r[0], r[1], r[2]));
        for (int i = 0; i < 3; ++i) (*c)[size_t(i)] -= x(i);
        // Keep the polynomial bounded (pbrt-v4's optimiser does the same): beyond this the
        // sigmoid is a step and the Jacobian vanishes.
        double m = std::max({std::abs((*c)[0]), std::abs((*c)[1]), std::abs((*c)[2])});
        if (m > 200)
            for (double &v : *c) v *= 200 / m;
    }
    return norm;
}

}  // namespace

double FitSigmoidPolynomial(const SpectrumFitTarget &target, const std::array<double, 3> &rgb,
                            std::array<double, 3> *coefficients) {
    return Fit(Prepare(target), rgb, coefficients);
}

RGBSigmoidPolynomial ToNanometres(const std::array<double, 3> &c) {
    const double c0 = kLambdaMin, c1 = 1.0 / (kLambdaMax - kLambdaMin);
    const double A = c[0], B = c[1], C = c[2];
    return {float(A * c1 * c1), float(B * c1 - 2 * A * c0 * c1 * c1), float(C - B * c0 * c1 + A * c0 * c0 * c1 * c1)};
}

float RGBToSpectrumTable::ZNode(int k) {
    auto smooth = [](double x) { return x * x * (3 - 2 * x); };
    return float(smooth(smooth(double(k) / (kRGBToSpectrumRes - 1))));
}

double ComputeRGBToSpectrumTable(const SpectrumFitTarget &target, float *out,
                                 const std::function<void(int n, const std::function<void(int)> &)> &parallel) {
    const FitTables f = Prepare(target);
    const int res = kRGBToSpectrumRes;
    std::vector<double> worst(size_t(3 * res), 0);
    parallel(3 * res, [&](int task) {
        const int l = task / res, j = task % res;
        const double y = double(j) / (res - 1);
        for (int i = 0; i < res; ++i) {
            const double x = double(i) / (res - 1);
            // From a fifth of the way up, outwards both ways, each fit starting at its
            // neighbour's solution (the coefficients change smoothly with brightness).
            const int start = res / 5;
            for (int pass = 0; pass < 2; ++pass) {
                std::array<double, 3> c{0, 0, 0};
                for (int k = pass == 0 ? start : start - 1; pass == 0 ? k < res : k >= 0; k += pass == 0 ? 1 : -1) {
                    const double b = RGBToSpectrumTable::ZNode(k);
                    std::array<double, 3> rgb{};
                    rgb[size_t(l)] = b;
                    rgb[size_t((l + 1) % 3)] = x * b;
                    rgb[size_t((l + 2) % 3)] = y * b;
                    double e = Fit(f, rgb, &c);
                    worst[size_t(task)] = std::max(worst[size_t(task)], e);
                    RGBSigmoidPolynomial p = ToNanometres(c);
                    float *o = out + ((size_t(l * res + k) * res + j) * res + i) * 3;
                    o[0] = p.c0;
                    o[1] = p.c1;
                    o[2] = p.c2;
                }
            }
        }
    });
    return *std::max_element(worst.begin(), worst.end());
}

}  // namespace bendrt
