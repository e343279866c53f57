#include "editops/cortex/edge_enhancement.h"

#include <cmath>
#include <numbers>
#include <random>

#include "editops/fourier_basis.h"

namespace bendrt {

namespace {

constexpr double kPi = std::numbers::pi;

double U(std::mt19937_64 &g) { return double(g() >> 11) * 0x1.0p-53; }

// |K̂|² of a small kernel placed at the origin of the periodic grid, on the half spectrum.
std::vector<double> KernelPower(const std::vector<float> &kernel, int rows, int cols) {
    auto spec = HalfSpectrum(kernel, rows, cols);
    std::vector<double> p(spec.size());
    double peak = 0;
    for (size_t i = 0; i < p.size(); ++i) peak = std::max(peak, p[i] = std::norm(std::complex<double>(spec[i])));
    for (double &v : p) v = peak > 0 ? v / peak : 0;
    return p;
}

std::vector<float> SobelKernel(int rows, int cols, bool transposed) {
    std::vector<float> k(size_t(rows) * cols, 0.f);
    const int smooth[3] = {1, 2, 1}, deriv[3] = {1, 0, -1};
    for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b) {
            int y = (a + rows) % rows, x = (b + cols) % cols;
            k[size_t(y) * cols + x] = float(transposed ? deriv[a + 1] * smooth[b + 1] : smooth[a + 1] * deriv[b + 1]);
        }
    return k;
}

std::vector<float> GaborKernel(const EdgeEnhancement &e, int rows, int cols) {
    std::vector<float> k(size_t(rows) * cols, 0.f);
    const int r = int(std::ceil(4 * e.gaborSigma));
    const double c = std::cos(e.gaborOrientation), s = std::sin(e.gaborOrientation);
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
            double u = dx * c + dy * s;
            double v = std::exp(-(dx * dx + dy * dy) / (2 * e.gaborSigma * e.gaborSigma)) * std::cos(2 * kPi * e.gaborFrequency * u);
            int y = ((dy % rows) + rows) % rows, x = ((dx % cols) + cols) % cols;
            k[size_t(y) * cols + x] += float(v);
        }
    return k;
}

}  // namespace

EdgeEnhancement DrawEdgeEnhancement(uint64_t seed, int index) {
    std::mt19937_64 g(seed * 0x9E3779B97F4A7C15ull + uint64_t(index) * 0xD1B54A32D192ED03ull + 1);
    EdgeEnhancement e;
    e.sobelX = 0.5 * U(g);
    e.sobelY = 0.5 * U(g);
    e.gabor = 0.5 * U(g);
    e.gaborFrequency = 0.1 + 0.3 * U(g);
    e.gaborOrientation = kPi * U(g);
    e.gaborSigma = (0.5 + 0.5 * U(g)) / e.gaborFrequency;  // half to one period
    return e;
}

std::vector<double> EdgeEnhancementTransfer(const EdgeEnhancement &e, int rows, int cols) {
    auto px = KernelPower(SobelKernel(rows, cols, false), rows, cols);
    auto py = KernelPower(SobelKernel(rows, cols, true), rows, cols);
    auto pg = KernelPower(GaborKernel(e, rows, cols), rows, cols);
    std::vector<double> h(px.size());
    for (size_t i = 0; i < h.size(); ++i) h[i] = 1 + e.sobelX * px[i] + e.sobelY * py[i] + e.gabor * pg[i];
    return h;
}

std::vector<double> MeanEdgeEnhancementTransfer(uint64_t seed, int count, int rows, int cols) {
    std::vector<double> mean;
    for (int i = 0; i < count; ++i) {
        auto h = EdgeEnhancementTransfer(DrawEdgeEnhancement(seed, i), rows, cols);
        if (mean.empty()) mean.assign(h.size(), 0.0);
        for (size_t k = 0; k < h.size(); ++k) mean[k] += h[k] / count;
    }
    return mean;
}

void ApplyEdgeEnhancement(std::vector<float> &plane, int rows, int cols, const std::vector<double> &transfer) {
    std::vector<std::complex<float>> delta(transfer.size());
    const double norm = 1.0 / (double(rows) * cols);
    for (size_t i = 0; i < delta.size(); ++i) delta[i] = float((transfer[i] - 1) * norm);
    ApplyTransferDelta(plane, rows, cols, delta);
}

}  // namespace bendrt
