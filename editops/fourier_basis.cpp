#include "editops/fourier_basis.h"

#include <fftw3.h>

#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace bendrt {

namespace {

// FFTW's planner is not thread-safe: plans are made under a lock, once per size, and then
// executed from any thread with the new-array interface on fftwf_malloc'ed (equally aligned)
// buffers.
struct Plans {
    fftwf_plan forward, inverse;
};

class PlanCache {
  public:
    static PlanCache &Get() {
        static PlanCache cache;
        return cache;
    }
    // At exit: the plans, then FFTW's own planner state (what LeakSanitizer would report).
    ~PlanCache() {
        for (auto &[size, p] : plans_) {
            fftwf_destroy_plan(p.forward);
            fftwf_destroy_plan(p.inverse);
        }
        fftwf_cleanup();
    }
    Plans For(int rows, int cols) {
        std::lock_guard<std::mutex> lock(mutex_);
        auto key = std::make_pair(rows, cols);
        auto it = plans_.find(key);
        if (it != plans_.end()) return it->second;
        int wc = cols / 2 + 1;
        float *real = fftwf_alloc_real(size_t(rows) * cols);
        fftwf_complex *spec = fftwf_alloc_complex(size_t(rows) * wc);
        Plans p;
        p.forward = fftwf_plan_dft_r2c_2d(rows, cols, real, spec, FFTW_ESTIMATE);
        p.inverse = fftwf_plan_dft_c2r_2d(rows, cols, spec, real, FFTW_ESTIMATE);
        fftwf_free(real);
        fftwf_free(spec);
        if (!p.forward || !p.inverse) throw std::runtime_error("FFTW could not plan a 2D transform");
        plans_[key] = p;
        return p;
    }

  private:
    std::mutex mutex_;
    std::map<std::pair<int, int>, Plans> plans_;
};

struct Buffers {
    float *real;
    fftwf_complex *spec;
    Buffers(int rows, int cols)
        : real(fftwf_alloc_real(size_t(rows) * cols)), spec(fftwf_alloc_complex(size_t(rows) * (cols / 2 + 1))) {}
    ~Buffers() {
        fftwf_free(real);
        fftwf_free(spec);
    }
};

// The half spectrum of a plane (FFTW's r2c layout: rows x (cols/2 + 1)) in b.spec.
Plans Forward(std::span<const float> plane, int rows, int cols, Buffers &b) {
    if (rows <= 0 || cols <= 0 || plane.size() != size_t(rows) * cols)
        throw std::invalid_argument("Fourier transform of an empty or mis-sized plane");
    Plans p = PlanCache::Get().For(rows, cols);
    std::copy(plane.begin(), plane.end(), b.real);
    fftwf_execute_dft_r2c(p.forward, b.real, b.spec);
    return p;
}

}  // namespace

double BinFrequency(int ky, int kx, int rows, int cols) {
    double fx = (kx <= cols / 2 ? kx : kx - cols) / double(cols);
    double fy = (ky <= rows / 2 ? ky : ky - rows) / double(rows);
    return std::sqrt(fx * fx + fy * fy);
}

std::vector<float> RadialGainTable(int rows, int cols, const std::function<double(double)> &gain) {
    const int wc = cols / 2 + 1;
    const double norm = 1.0 / (double(rows) * cols);
    std::vector<float> t(size_t(rows) * wc);
    bool changed = false;
    for (int ky = 0; ky < rows; ++ky)
        for (int kx = 0; kx < wc; ++kx) {
            double g = gain(BinFrequency(ky, kx, rows, cols)) - 1;
            changed |= g != 0;
            t[size_t(ky) * wc + kx] = float(g * norm);
        }
    if (!changed) t.clear();
    return t;
}

void ApplyGainTable(std::span<float> plane, int rows, int cols, const std::vector<float> &table) {
    if (table.empty()) {
        if (rows <= 0 || cols <= 0 || plane.size() != size_t(rows) * cols)
            throw std::invalid_argument("Fourier transform of an empty or mis-sized plane");
        return;
    }
    Buffers b(rows, cols);
    Plans p = Forward(plane, rows, cols, b);
    // Only the change is transformed back, x + IFFT((g - 1) F): bins with gain 1 contribute
    // nothing, so an identity edit is exact and the float error scales with what changes.
    const size_t n = table.size();
    for (size_t i = 0; i < n; ++i) {
        b.spec[i][0] *= table[i];
        b.spec[i][1] *= table[i];
    }
    fftwf_execute_dft_c2r(p.inverse, b.spec, b.real);
    for (size_t i = 0; i < plane.size(); ++i) plane[i] += b.real[i];
}

void ApplyRadialGain(std::span<float> plane, int rows, int cols, const std::function<double(double)> &gain) {
    ApplyGainTable(plane, rows, cols, RadialGainTable(rows, cols, gain));
}

std::vector<std::complex<float>> HalfSpectrum(std::span<const float> plane, int rows, int cols) {
    Buffers b(rows, cols);
    Forward(plane, rows, cols, b);
    std::vector<std::complex<float>> out(size_t(rows) * (cols / 2 + 1));
    for (size_t i = 0; i < out.size(); ++i) out[i] = {b.spec[i][0], b.spec[i][1]};
    return out;
}

std::vector<float> RealFromHalfSpectrum(const std::vector<std::complex<float>> &spectrum, int rows, int cols) {
    if (rows <= 0 || cols <= 0 || spectrum.size() != size_t(rows) * (cols / 2 + 1))
        throw std::invalid_argument("inverse Fourier transform of a mis-sized spectrum");
    Buffers b(rows, cols);
    Plans p = PlanCache::Get().For(rows, cols);
    for (size_t i = 0; i < spectrum.size(); ++i) {
        b.spec[i][0] = spectrum[i].real();
        b.spec[i][1] = spectrum[i].imag();
    }
    fftwf_execute_dft_c2r(p.inverse, b.spec, b.real);  // c2r overwrites its input: b.spec is scratch
    const float norm = 1.f / (float(rows) * cols);
    std::vector<float> out(size_t(rows) * cols);
    for (size_t i = 0; i < out.size(); ++i) out[i] = b.real[i] * norm;
    return out;
}

void ApplyTransferDelta(std::span<float> plane, int rows, int cols, const std::vector<std::complex<float>> &delta) {
    Buffers b(rows, cols);
    Plans p = Forward(plane, rows, cols, b);
    if (delta.size() != size_t(rows) * (cols / 2 + 1)) throw std::invalid_argument("transfer table of the wrong size");
    for (size_t i = 0; i < delta.size(); ++i) {
        std::complex<float> v = delta[i] * std::complex<float>(b.spec[i][0], b.spec[i][1]);
        b.spec[i][0] = v.real();
        b.spec[i][1] = v.imag();
    }
    fftwf_execute_dft_c2r(p.inverse, b.spec, b.real);
    for (size_t i = 0; i < plane.size(); ++i) plane[i] += b.real[i];
}

double BandEnergy(std::span<const float> plane, int rows, int cols, double lo, double hi) {
    Buffers b(rows, cols);
    Forward(plane, rows, cols, b);
    const int wc = cols / 2 + 1;
    double e = 0;
    for (int ky = 0; ky < rows; ++ky)
        for (int kx = 0; kx < wc; ++kx) {
            double nu = BinFrequency(ky, kx, rows, cols);
            if (!(nu > lo && nu < hi)) continue;
            const fftwf_complex &c = b.spec[size_t(ky) * wc + kx];
            // The r2c half spectrum holds each bin once; the columns 1..(cols-1)/2 stand for
            // their mirror images too.
            int mult = (kx == 0 || (cols % 2 == 0 && kx == cols / 2)) ? 1 : 2;
            e += mult * (double(c[0]) * c[0] + double(c[1]) * c[1]);
        }
    return e / (double(rows) * cols);
}

}  // namespace bendrt
