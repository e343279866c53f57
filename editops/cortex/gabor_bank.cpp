// The cortex filter bank's parameters. Sources (../shared/design/algorithm-notes.md, section A):
// - Peak frequency: De Valois, Albrecht & Thorell 1982, Fig. 6, as digitised by Brain-Score
//   (Marques et al. 2021): cell counts per half-octave bin, foveal and parafoveal. The thesis
//   merges them by normalised summation and extends the histogram towards 20.8 c/° with a Gaussian
//   fitted in log frequency whose mean is moved to the log-middle of the new range and whose
//   standard deviation is stretched by the ratio of the log ranges (Ch. 5.2.3). Its per-bin table is
//   empty in our copy; the counts below are derived exactly that way (BinTable prints them).
//   The new range ends at 25.6 c/°, the Nyquist frequency of the 256-texel, 5° retina: De Valois'
//   last bin (16–22.4) is split at the thesis' label 20.8, and the added bin is 20.8–25.6.
//   Our one addition: every bin first holds one filter per orientation iπ/8 (16 per bin, Lee's 16
//   directions), and only the remaining 309 follow the Gaussian. The Gaussian alone leaves 5
//   filters above 16 c/°, and the identity learned on that bank misses photographs by 0.09–0.21
//   (max |T − G_I T|); with the floor it is within 1.5e-3 (tests/cortex_identity_test.cpp).
// - Bandwidth: De Valois Fig. 7 could not be found offline. We draw B ~ N(μ(ν), 0.3 oct),
//   clipped to [0.8, 3.0] octaves (the range Foster et al. 1985 report for macaque V1), with
//   μ falling linearly in log frequency from 2.0 octaves at ≤ 0.5 c/° to 1.2 octaves at ≥ 8 c/°
//   (the trend De Valois describe: broad at low, narrow at high frequencies; foveal mean 1.4).
//   σu follows by Eq. 5.5.
// - σv: Ringach 2002, Fig. 4 (VOneNet's digitisation): ν·σv as a function of ν·σu is the monotone
//   cubic spline (Fritsch–Carlson) through the four conditional geometric means (0.13, 0.19),
//   (0.23, 0.22), (0.40, 0.51), (0.69, 0.79), extended outside by the end points' ratio. (The
//   interpolating cubic polynomial through those points is not monotone.)
// - Phase: Ringach Fig. 7's histogram could not be found; the paper says phases cluster at even
//   and odd symmetry. We draw the cluster (0, π/2, π, 3π/2) uniformly and add N(0, 15°).
// - Orientation: iπ/8, i = 1…16, in orthogonal pairs (φ, φ + π/2) sharing the other parameters;
//   within a bin the four pair axes are stratified (every block of four pairs covers all of them),
//   so a bin with eight or more filters covers every orientation.
// - Frequencies are drawn log2-uniformly within their bin.
#include "editops/cortex/gabor_bank.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <list>
#include <mutex>
#include <numbers>
#include <random>
#include <sstream>
#include <tuple>

#include <Eigen/Dense>

namespace bendrt {

namespace {

constexpr double kPi = std::numbers::pi;

// Portable draws from mt19937_64 (the engine is specified by the standard; its distributions are not).
struct Draw {
    std::mt19937_64 engine;
    explicit Draw(uint64_t seed) : engine(seed) {}
    double Uniform() { return double(engine() >> 11) * 0x1.0p-53; }
    double Normal() {
        double u1 = 1.0 - Uniform(), u2 = Uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * kPi * u2);
    }
    int Below(int n) { return int(Uniform() * n) % n; }
};

// De Valois 1982, Fig. 6 (Brain-Score digitisation), simple + complex cells.
constexpr std::array<double, 13> kDeValoisEdges = {0.35, 0.5, 0.7, 1.0, 1.4, 2.0, 2.8, 4.0, 5.6, 8.0, 11.2, 16.0, 22.4};
constexpr std::array<int, 12> kFoveal = {0, 4, 4, 17, 34, 40, 36, 51, 24, 13, 5, 4};
constexpr std::array<int, 12> kParafoveal = {3, 6, 11, 14, 23, 22, 31, 12, 7, 2, 0, 0};
// The bank's bins: De Valois' with the last split at 20.8 and one added up to 25.6 c/°.
constexpr std::array<double, 14> kBankEdges = {0.35, 0.5, 0.7, 1.0, 1.4, 2.0, 2.8, 4.0, 5.6, 8.0, 11.2, 16.0, 20.8, 25.6};
constexpr std::array<double, 13> kLabels = {0.4, 0.5, 0.7, 1.0, 1.4, 2.0, 2.8, 4.0, 5.6, 8.0, 11.2, 16.0, 20.8};
constexpr int kFloorPerBin = 16;

double Phi(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

// Fits a·exp(-(x-μ)²/(2s²)) to (x, y) by Gauss-Newton, from the moments.
std::array<double, 3> FitGaussian(const std::vector<double> &x, const std::vector<double> &y) {
    double sw = 0, sx = 0, sxx = 0, ymax = 0;
    for (size_t i = 0; i < x.size(); ++i) sw += y[i], sx += y[i] * x[i], sxx += y[i] * x[i] * x[i], ymax = std::max(ymax, y[i]);
    double mu = sx / sw, s = std::sqrt(std::max(1e-6, sxx / sw - mu * mu)), a = ymax;
    for (int it = 0; it < 100; ++it) {
        Eigen::MatrixXd J(x.size(), 3);
        Eigen::VectorXd r(x.size());
        for (size_t i = 0; i < x.size(); ++i) {
            double d = x[i] - mu, e = std::exp(-d * d / (2 * s * s));
            r[i] = y[i] - a * e;
            J(i, 0) = e;
            J(i, 1) = a * e * d / (s * s);
            J(i, 2) = a * e * d * d / (s * s * s);
        }
        Eigen::Vector3d step = (J.transpose() * J).ldlt().solve(J.transpose() * r);
        a += step[0], mu += step[1], s = std::abs(s + step[2]);
        if (step.norm() < 1e-12) break;
    }
    return {a, mu, s};
}

std::vector<FrequencyBin> DeriveBins() {
    std::vector<FrequencyBin> bins;
    int nf = 0, np = 0;
    for (int i = 0; i < 12; ++i) nf += kFoveal[i], np += kParafoveal[i];
    std::vector<double> x, y, merged(12);
    for (int i = 0; i < 12; ++i) {
        merged[i] = 50.0 * (double(kFoveal[i]) / nf + double(kParafoveal[i]) / np);
        x.push_back(0.5 * (std::log2(kDeValoisEdges[i]) + std::log2(kDeValoisEdges[i + 1])));
        y.push_back(merged[i]);
    }
    auto [a, mu, s] = FitGaussian(x, y);
    (void)a;
    // Move the mean to the log-middle of the new range, stretch s by the ratio of log ranges.
    const double lo = std::log2(kBankEdges.front()), hi = std::log2(kBankEdges.back());
    const double oldLo = std::log2(kDeValoisEdges.front()), oldHi = std::log2(kDeValoisEdges.back());
    const double mu2 = mu + (0.5 * (lo + hi) - 0.5 * (oldLo + oldHi));
    const double s2 = s * (hi - lo) / (oldHi - oldLo);
    const double total = Phi((hi - mu2) / s2) - Phi((lo - mu2) / s2);
    // Every bin first gets one filter per orientation iπ/8 (16); the remaining 309 are shared
    // out in proportion to the extended Gaussian, by largest remainder.
    const int rest = GaborBank::kFilterCount - 13 * kFloorPerBin;
    std::vector<double> exact;
    int sum = 0;
    for (int i = 0; i < 13; ++i) {
        FrequencyBin b;
        b.lo = kBankEdges[i], b.hi = kBankEdges[i + 1], b.label = kLabels[i];
        b.deValoisPercent = i < 12 ? merged[i] : 0;
        b.fittedPercent = 100 * (Phi((std::log2(b.hi) - mu2) / s2) - Phi((std::log2(b.lo) - mu2) / s2)) / total;
        exact.push_back(rest * b.fittedPercent / 100);
        b.count = kFloorPerBin + int(std::floor(exact.back()));
        sum += b.count;
        bins.push_back(b);
    }
    std::vector<int> order(13);
    for (int i = 0; i < 13; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](int p, int q) {
        return exact[p] - std::floor(exact[p]) > exact[q] - std::floor(exact[q]);
    });
    for (int k = 0; sum < GaborBank::kFilterCount; ++k, ++sum) bins[order[k]].count++;
    return bins;
}

// Fritsch–Carlson monotone cubic through Ringach's conditional means.
constexpr std::array<double, 4> kNx = {0.13, 0.23, 0.40, 0.69};
constexpr std::array<double, 4> kNy = {0.19, 0.22, 0.51, 0.79};

double BandwidthMean(double nu) {
    double t = std::clamp(std::log2(nu / 0.5) / 4.0, 0.0, 1.0);
    return 2.0 + t * (1.2 - 2.0);
}

// Periodic sum over integer frequency shifts of one Gaussian lobe centred at c (texel units).
double LobeSum(double fx, double fy, double cx, double cy, double su, double sv, double cphi, double sphi,
               const std::vector<std::pair<int, int>> &shifts) {
    double v = 0;
    for (auto [mx, my] : shifts) {
        double dx = fx + mx - cx, dy = fy + my - cy;
        double du = dx * cphi + dy * sphi, dv = -dx * sphi + dy * cphi;
        double e = -2 * kPi * kPi * (su * su * du * du + sv * sv * dv * dv);
        if (e > -50) v += std::exp(e);
    }
    return v;
}

}  // namespace

double RingachNy(double nx) {
    if (nx <= kNx[0]) return nx * kNy[0] / kNx[0];
    if (nx >= kNx[3]) return nx * kNy[3] / kNx[3];
    std::array<double, 3> d;
    for (int i = 0; i < 3; ++i) d[i] = (kNy[i + 1] - kNy[i]) / (kNx[i + 1] - kNx[i]);
    std::array<double, 4> m = {d[0], 0, 0, d[2]};
    for (int i = 1; i < 3; ++i) m[i] = d[i - 1] * d[i] <= 0 ? 0 : (d[i - 1] + d[i]) / 2;
    for (int i = 0; i < 3; ++i) {  // Fritsch–Carlson limiter
        if (d[i] == 0) { m[i] = m[i + 1] = 0; continue; }
        double a = m[i] / d[i], b = m[i + 1] / d[i], h = a * a + b * b;
        if (h > 9) { double t = 3 / std::sqrt(h); m[i] = t * a * d[i]; m[i + 1] = t * b * d[i]; }
    }
    int k = nx < kNx[1] ? 0 : nx < kNx[2] ? 1 : 2;
    double h = kNx[k + 1] - kNx[k], t = (nx - kNx[k]) / h;
    double h00 = 2 * t * t * t - 3 * t * t + 1, h10 = t * t * t - 2 * t * t + t;
    double h01 = -2 * t * t * t + 3 * t * t, h11 = t * t * t - t * t;
    return h00 * kNy[k] + h10 * h * m[k] + h01 * kNy[k + 1] + h11 * h * m[k + 1];
}

double TexelsPerDegree(double mmPerTexel, double distanceCm) {
    if (!(mmPerTexel > 0)) return GaborBank::kRetinaTexelsPerDegree;
    return distanceCm * 10.0 * std::tan(kPi / 180) / mmPerTexel;
}

double MmPerTexel(double tpd, double distanceCm) { return distanceCm * 10.0 * std::tan(kPi / 180) / tpd; }

std::shared_ptr<const GaborBank> GaborBank::Create(uint64_t seed) {
    auto bank = std::make_shared<GaborBank>();
    bank->seed_ = seed;
    bank->bins_ = DeriveBins();
    Draw rng(seed);
    const double kappaConst = std::sqrt(2 * std::log(2.0));
    for (int bi = 0; bi < int(bank->bins_.size()); ++bi) {
        const FrequencyBin &b = bank->bins_[bi];
        std::array<int, 4> types = {0, 1, 2, 3};
        int made = 0, pairIndex = 0;
        while (made < b.count) {
            if (pairIndex % 4 == 0)  // a new block: the four pair axes in random order
                for (int k = 3; k > 0; --k) std::swap(types[k], types[rng.Below(k + 1)]);
            int type = types[pairIndex % 4];
            int i = type + 1 + 4 * rng.Below(4);  // i in 1..16
            ++pairIndex;
            GaborFilter f;
            f.bin = bi;
            f.frequency = std::exp2(std::log2(b.lo) + rng.Uniform() * (std::log2(b.hi) - std::log2(b.lo)));
            f.bandwidth = std::clamp(BandwidthMean(f.frequency) + 0.3 * rng.Normal(), 0.8, 3.0);
            double p2 = std::exp2(f.bandwidth);
            double kappa = kappaConst * (p2 + 1) / (p2 - 1);  // Eq. 5.5: 2πν σu
            f.sigmaU = kappa / (2 * kPi * f.frequency);
            f.sigmaV = RingachNy(kappa / (2 * kPi)) / f.frequency;
            f.phase = std::fmod(kPi / 2 * rng.Below(4) + kPi / 12 * rng.Normal() + 4 * kPi, 2 * kPi);
            for (int k = 0; k < 2 && made < b.count; ++k, ++made) {
                f.orientation = ((i + 4 * k - 1) % 16 + 1) * kPi / 8;
                bank->filters_.push_back(f);
            }
        }
    }
    return bank;
}

bool GaborBank::Resolvable(int i, double tpd) const { return filters_[i].frequency / tpd < 0.5; }

void GaborBank::Spectrum(int i, int rows, int cols, double tpd, std::complex<double> *out) const {
    const GaborFilter &f = filters_[i];
    const int wc = cols / 2 + 1;
    const double nu = f.frequency / tpd, su = f.sigmaU * tpd, sv = f.sigmaV * tpd;
    const double c = std::cos(f.orientation), s = std::sin(f.orientation);
    const double cx = nu * c, cy = nu * s;
    // Integer shifts (sampling on the texel grid periodises the spectrum) that a lobe can reach.
    const double reach = 1.2 / std::min(su, sv) + 0.75;
    std::vector<std::pair<int, int>> shifts;
    const int range = int(std::ceil(reach + nu)) + 1;
    for (int my = -range; my <= range; ++my)
        for (int mx = -range; mx <= range; ++mx)
            if (std::hypot(mx - cx, my - cy) < reach || std::hypot(mx + cx, my + cy) < reach) shifts.push_back({mx, my});
    const std::complex<double> ep = std::polar(0.5, f.phase), em = std::conj(ep);
    for (int ky = 0; ky < rows; ++ky) {
        double fy = (ky <= rows / 2 ? ky : ky - rows) / double(rows);
        for (int kx = 0; kx < wc; ++kx) {
            double fx = kx / double(cols);
            double a = LobeSum(fx, fy, cx, cy, su, sv, c, s, shifts);
            double b = LobeSum(fx, fy, -cx, -cy, su, sv, c, s, shifts);
            out[size_t(ky) * wc + kx] = ep * a + em * b;
        }
    }
}

std::shared_ptr<const std::vector<std::complex<double>>> GaborBank::Spectra(int rows, int cols, double tpd) const {
    using Spectra = std::shared_ptr<const std::vector<std::complex<double>>>;
    using Entry = std::tuple<uint64_t, int, int, double, Spectra>;
    static std::mutex mutex;
    static std::list<Entry> cache;
    auto find = [&]() -> Spectra {
        for (auto it = cache.begin(); it != cache.end(); ++it)
            if (std::get<0>(*it) == seed_ && std::get<1>(*it) == rows && std::get<2>(*it) == cols && std::get<3>(*it) == tpd) {
                cache.splice(cache.begin(), cache, it);
                return std::get<4>(cache.front());
            }
        return nullptr;
    };
    {
        std::lock_guard<std::mutex> lock(mutex);
        if (Spectra hit = find()) return hit;
    }
    // Computed without the lock: parallel_for may run other tasks on this thread (work stealing),
    // and one of them may ask for spectra too; holding the mutex here would deadlock it. Two
    // threads that miss together both compute the same (deterministic) spectra; the first stored wins.
    const size_t block = size_t(rows) * (cols / 2 + 1);
    auto spectra = std::make_shared<std::vector<std::complex<double>>>(block * filters_.size());
    tbb::parallel_for(0, Size(), [&](int i) { Spectrum(i, rows, cols, tpd, spectra->data() + block * i); });
    std::lock_guard<std::mutex> lock(mutex);
    if (Spectra hit = find()) return hit;
    cache.emplace_front(seed_, rows, cols, tpd, spectra);
    if (cache.size() > 2) cache.pop_back();
    return spectra;
}

std::string GaborBank::BinTable() const {
    std::ostringstream o;
    o << "| bin (c/°) | label | De Valois 1982 merged % | extended Gaussian % | filters |\n|---|---|---|---|---|\n";
    char line[160];
    int total = 0;
    for (const auto &b : bins_) {
        std::snprintf(line, sizeof line, "| %.2f–%.1f | %.1f | %.2f | %.2f | %d |\n", b.lo, b.hi, b.label,
                      b.deValoisPercent, b.fittedPercent, b.count);
        o << line;
        total += b.count;
    }
    o << "| all | | 100 | 100 | " << total << " |\n";
    return o.str();
}

}  // namespace bendrt
