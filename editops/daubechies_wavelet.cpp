#include "editops/daubechies_wavelet.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bendrt {

namespace {

// rec_lo of db1..db6, as PyWavelets 1.1 and GSL 2.7 tabulate them (algorithm-notes.md §C.2).
const std::vector<double> kRecLo[6] = {
    {0.70710678118654757, 0.70710678118654757},
    {0.48296291314453416, 0.83651630373780794, 0.22414386804201339, -0.12940952255126037},
    {0.33267055295008263, 0.80689150931109255, 0.45987750211849154, -0.13501102001025458, -0.085441273882026658,
     0.035226291885709533},
    {0.23037781330889651, 0.71484657055291567, 0.63088076792985892, -0.027983769416859854, -0.18703481171909309,
     0.030841381835560764, 0.032883011666885197, -0.010597401785069032},
    {0.16010239797419293, 0.60382926979718965, 0.72430852843777294, 0.13842814590132074, -0.24229488706638203,
     -0.032244869584638375, 0.077571493840045719, -0.0062414902127982744, -0.012580751999081999,
     0.0033357252854737712},
    {0.11154074335010947, 0.49462389039845306, 0.75113390802109536, 0.31525035170919763, -0.22626469396543983,
     -0.12976686756726194, 0.097501605587323043, 0.027522865530305727, -0.03158203931748603,
     0.00055384220116149613, 0.0047772575109455108, -0.0010773010853084796},
};

// Half-sample symmetric index into [0, n): ... x1 x0 | x0 x1 ... x(n-1) | x(n-1) x(n-2) ...
int SymmetricIndex(long i, int n) {
    long p = 2L * n;
    i %= p;
    if (i < 0) i += p;
    return int(i < n ? i : p - 1 - i);
}

// One analysis step of a strided signal: n samples in -> lo, hi (each DwtCoeffLength values).
void Analyze(const double *x, int n, const DaubechiesFilters &f, WaveletBoundary mode, double *lo, double *hi) {
    const int L = f.Length();
    const int m = DwtCoeffLength(n, L, mode);
    if (mode == WaveletBoundary::Symmetric) {
        for (int k = 0; k < m; ++k) {
            double a = 0, d = 0;
            for (int j = 0; j < L; ++j) {
                double v = x[SymmetricIndex(2L * k + 1 - j, n)];
                a += f.decLo[j] * v;
                d += f.decHi[j] * v;
            }
            lo[k] = a;
            hi[k] = d;
        }
        return;
    }
    // Periodization: an odd signal is extended by its last sample; then circular filtering
    // aligned as pywt does (offset L/2 - 1). The periodic signal is laid out once with L samples
    // of wrap on both sides, so the taps are a plain strided dot product (no index arithmetic).
    const int M = n + (n & 1);
    thread_local std::vector<double> ext;
    ext.resize(size_t(M) + 2 * L);
    for (int i = -L; i < M + L; ++i) {
        int w = ((i % M) + M) % M;
        ext[size_t(i + L)] = w < n ? x[w] : x[n - 1];
    }
    const double *e = ext.data() + L + L / 2;
    for (int k = 0; k < m; ++k) {
        const double *v = e + 2 * k;
        double a = 0, d = 0;
        for (int j = 0; j < L; ++j) {
            a += f.decLo[j] * v[-j];
            d += f.decHi[j] * v[-j];
        }
        lo[k] = a;
        hi[k] = d;
    }
}

// The inverse step: m coefficients each -> n samples.
void Synthesize(const double *lo, const double *hi, int m, int n, const DaubechiesFilters &f, WaveletBoundary mode,
                double *x) {
    const int L = f.Length();
    if (mode == WaveletBoundary::Symmetric) {
        // Zero-upsample (coefficients at even positions), full convolution with rec_lo/rec_hi,
        // keep samples [L - 2, L - 2 + n).
        for (int t = 0; t < n; ++t) {
            int pos = t + L - 2;
            double s = 0;
            for (int j = 0; j < L; ++j) {
                int u = pos - j;
                if (u < 0 || (u & 1)) continue;
                int k = u / 2;
                if (k >= m) continue;
                s += f.recLo[j] * lo[k] + f.recHi[j] * hi[k];
            }
            x[t] = s;
        }
        return;
    }
    // Periodization: the analysis is an orthogonal map on the (even) extended signal, so the
    // inverse is its transpose; an odd signal drops the extension sample.
    // Accumulated on a buffer with L samples of margin each side, then folded onto the period.
    const int M = 2 * m;
    thread_local std::vector<double> buf;
    buf.assign(size_t(M) + 2 * L, 0.0);
    double *b = buf.data() + L + L / 2;
    for (int k = 0; k < m; ++k) {
        double *o = b + 2 * k;
        const double l = lo[k], h = hi[k];
        for (int j = 0; j < L; ++j) o[-j] += f.decLo[j] * l + f.decHi[j] * h;
    }
    for (int t = 0; t < n; ++t) x[t] = buf[size_t(t + L)];
    for (int i = 0; i < L; ++i) {  // the margins wrap around
        int lowT = ((i - L) % M + M) % M, highT = (M + i) % M;
        if (lowT < n) x[lowT] += buf[size_t(i)];
        if (highT < n) x[highT] += buf[size_t(M + L + i)];
    }
    // Samples of the period beyond n (the odd-length extension) are dropped, as before.
}

// The same steps along y for every column at once: output row k is a combination of input
// rows, so each tap is one contiguous row update (vectorised) instead of a strided gather per
// column. The row indices follow Analyze/Synthesize's boundary handling exactly.
int AnalysisSourceRow(int k, int j, int n, int L, WaveletBoundary mode) {
    if (mode == WaveletBoundary::Symmetric) return SymmetricIndex(2L * k + 1 - j, n);
    const int M = n + (n & 1);
    const int w = ((L / 2 + 2 * k - j) % M + M) % M;
    return w < n ? w : n - 1;
}

// in: n rows of w values; lo, hi: DwtCoeffLength rows each.
template <typename T>
void AnalyzeRows(const T *in, int n, int w, const DaubechiesFilters &f, WaveletBoundary mode, double *lo, double *hi) {
    const int L = f.Length(), m = DwtCoeffLength(n, L, mode);
    for (int k = 0; k < m; ++k) {
        double *a = lo + size_t(k) * w, *d = hi + size_t(k) * w;
        {
            const T *src = in + size_t(AnalysisSourceRow(k, 0, n, L, mode)) * w;
            for (int x = 0; x < w; ++x) {
                a[x] = f.decLo[0] * src[x];
                d[x] = f.decHi[0] * src[x];
            }
        }
        for (int j = 1; j < L; ++j) {
            const T *src = in + size_t(AnalysisSourceRow(k, j, n, L, mode)) * w;
            const double cl = f.decLo[j], ch = f.decHi[j];
            for (int x = 0; x < w; ++x) {
                a[x] += cl * src[x];
                d[x] += ch * src[x];
            }
        }
    }
}

// lo, hi: m rows of w values each; out: n rows.
template <typename TL, typename TH>
void SynthesizeRows(const TL *lo, const TH *hi, int m, int n, int w, const DaubechiesFilters &f, WaveletBoundary mode,
                    double *out) {
    const int L = f.Length();
    std::fill(out, out + size_t(n) * w, 0.0);
    auto add = [&](int t, int k, double cl, double ch) {
        double *o = out + size_t(t) * w;
        const TL *l = lo + size_t(k) * w;
        const TH *h = hi + size_t(k) * w;
        for (int x = 0; x < w; ++x) o[x] += cl * l[x] + ch * h[x];
    };
    if (mode == WaveletBoundary::Symmetric) {
        for (int t = 0; t < n; ++t)
            for (int j = 0; j < L; ++j) {
                const int u = t + L - 2 - j;
                if (u < 0 || (u & 1) || u / 2 >= m) continue;
                add(t, u / 2, f.recLo[j], f.recHi[j]);
            }
        return;
    }
    const int M = 2 * m;
    for (int k = 0; k < m; ++k)
        for (int j = 0; j < L; ++j) {
            const int t = ((L / 2 + 2 * k - j) % M + M) % M;
            if (t < n) add(t, k, f.decLo[j], f.decHi[j]);
        }
}

}  // namespace

DaubechiesFilters DaubechiesFilters::Db(int order) {
    if (order < 1 || order > 6) throw std::invalid_argument("Daubechies order must be 1..6 (db1..db6)");
    DaubechiesFilters f;
    f.order = order;
    f.recLo = kRecLo[order - 1];
    const int L = int(f.recLo.size());
    f.decLo.assign(f.recLo.rbegin(), f.recLo.rend());
    f.recHi.resize(L);
    for (int k = 0; k < L; ++k) f.recHi[k] = (k % 2 ? -1.0 : 1.0) * f.decLo[k];
    f.decHi.assign(f.recHi.rbegin(), f.recHi.rend());
    return f;
}

DaubechiesFilters DaubechiesFilters::FromName(const std::string &name) {
    if (name.size() == 3 && name[0] == 'd' && name[1] == 'b' && name[2] >= '1' && name[2] <= '6')
        return Db(name[2] - '0');
    throw std::invalid_argument("\"" + name + "\": unknown wavelet (db1 ... db6)");
}

WaveletBoundary ParseWaveletBoundary(const std::string &name) {
    if (name == "periodization") return WaveletBoundary::Periodization;
    if (name == "symmetric") return WaveletBoundary::Symmetric;
    throw std::invalid_argument("\"" + name + "\": unknown wavelet boundary (periodization, symmetric)");
}

int DwtCoeffLength(int n, int L, WaveletBoundary mode) {
    return mode == WaveletBoundary::Periodization ? (n + 1) / 2 : (n + L - 1) / 2;
}

int DwtMaxLevel(int n, int L) {
    if (L < 2 || n < L - 1) return 0;
    return int(std::floor(std::log2(double(n) / (L - 1))));
}

WaveletDecomposition Wavedec2(std::span<const float> plane, int rows, int cols, const DaubechiesFilters &f,
                              WaveletBoundary mode, int levels) {
    WaveletDecomposition d;
    Wavedec2(plane, rows, cols, f, mode, levels, &d);
    return d;
}

void Wavedec2(std::span<const float> plane, int rows, int cols, const DaubechiesFilters &f, WaveletBoundary mode,
              int levels, WaveletDecomposition *out) {
    if (levels < 1) throw std::invalid_argument("wavelet decomposition needs at least one level");
    if (rows <= 0 || cols <= 0 || plane.size() != size_t(rows) * cols)
        throw std::invalid_argument("wavelet decomposition of an empty or mis-sized plane");
    WaveletDecomposition &d = *out;
    d.rows = rows;
    d.cols = cols;
    d.levelInputSize.clear();
    d.details.resize(size_t(levels));
    // Scratch buffers are per thread and only grow: fresh multi-megabyte vectors per level and
    // plane cost page faults, which the kernel serialises across threads (measured: the db6 bend
    // of 228 planes ran on one core).
    thread_local std::vector<double> a, lo, hi, ll, lh, hl, hh;
    a.assign(plane.begin(), plane.end());
    int r = rows, c = cols;
    const int L = f.Length();
    for (int level = 0; level < levels; ++level) {
        d.levelInputSize.emplace_back(r, c);
        int mc = DwtCoeffLength(c, L, mode), mr = DwtCoeffLength(r, L, mode);
        // Along x (axis 1) for every row: low and high halves.
        lo.resize(size_t(r) * mc);
        hi.resize(size_t(r) * mc);
        for (int y = 0; y < r; ++y) Analyze(&a[size_t(y) * c], c, f, mode, &lo[size_t(y) * mc], &hi[size_t(y) * mc]);
        // Along y (axis 0) for both halves.
        for (auto *v : {&ll, &lh, &hl, &hh}) v->resize(size_t(mr) * mc);
        AnalyzeRows(lo.data(), r, mc, f, mode, ll.data(), lh.data());  // lh: low along x, high along y: pywt's cH
        AnalyzeRows(hi.data(), r, mc, f, mode, hl.data(), hh.data());  // hl: cV, hh: cD
        WaveletDetail &det = d.details[size_t(level)];  // reused: its vectors keep their capacity
        det.rows = mr;
        det.cols = mc;
        const size_t nd = size_t(mr) * mc;
        det.H.assign(lh.begin(), lh.begin() + nd);
        det.V.assign(hl.begin(), hl.begin() + nd);
        det.D.assign(hh.begin(), hh.begin() + nd);
        std::swap(a, ll);
        a.resize(nd);
        r = mr;
        c = mc;
    }
    d.approxRows = r;
    d.approxCols = c;
    d.approx.assign(a.begin(), a.begin() + size_t(r) * c);
}

std::vector<float> Waverec2(const WaveletDecomposition &d, const DaubechiesFilters &f, WaveletBoundary mode) {
    std::vector<float> out(size_t(d.rows) * d.cols);
    Waverec2(d, f, mode, out);
    return out;
}

void Waverec2(const WaveletDecomposition &d, const DaubechiesFilters &f, WaveletBoundary mode, std::span<float> out) {
    if (out.size() != size_t(d.rows) * d.cols) throw std::invalid_argument("wavelet reconstruction into a mis-sized plane");
    thread_local std::vector<double> a, lo, hi, next;  // per thread, only grow (see Wavedec2)
    a.assign(d.approx.begin(), d.approx.end());
    for (int level = int(d.details.size()) - 1; level >= 0; --level) {
        const WaveletDetail &det = d.details[level];
        auto [r, c] = d.levelInputSize[level];
        const int mr = det.rows, mc = det.cols;
        // Inverse along y: (ll, lh) -> lo, (hl, hh) -> hi.
        lo.resize(size_t(r) * mc);
        hi.resize(size_t(r) * mc);
        SynthesizeRows(a.data(), det.H.data(), mr, r, mc, f, mode, lo.data());
        SynthesizeRows(det.V.data(), det.D.data(), mr, r, mc, f, mode, hi.data());
        // Inverse along x for each row.
        next.resize(size_t(r) * c);
        for (int y = 0; y < r; ++y)
            Synthesize(&lo[size_t(y) * mc], &hi[size_t(y) * mc], mc, c, f, mode, &next[size_t(y) * c]);
        std::swap(a, next);
        a.resize(size_t(r) * c);
    }
    std::copy(a.begin(), a.begin() + out.size(), out.begin());
}

}  // namespace bendrt
