#include "editops/daubechies_wavelet.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>

#include "editops/wavelet_tap_sums.h"
#include "platform/cpu_features.h"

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

// The source sample that analysis position p reads (output k, tap j read p = 2k + offset - j):
// pywt's boundary rules. Inside the signal this is p itself; only the L or so positions past
// either end need the wrap arithmetic.
struct AnalysisBoundary {
    int n, L;
    WaveletBoundary mode;
    int Offset() const { return mode == WaveletBoundary::Symmetric ? 1 : L / 2; }
    int Source(long p) const {
        if (p >= 0 && p < n) return int(p);
        if (mode == WaveletBoundary::Symmetric) return SymmetricIndex(p, n);
        // Periodization: an odd signal is extended by its last sample, then wrapped.
        const long M = n + (n & 1);
        const long w = ((p % M) + M) % M;
        return int(w < n ? w : n - 1);
    }
};

// The filter-bank loops are compiled twice, portable and for AVX2 + FMA, and one is picked at
// run time (platform/cpu_features.h): every helper below is inlined into the two entry points
// at the end of this namespace, so each copy is vectorised for its instruction set.
using wavelet::CombinedTapSums;
using wavelet::TwoFilterSums;
constexpr int kMaxTaps = 12;  // db6

// One analysis step of a contiguous signal: n samples in -> lo, hi (DwtCoeffLength values each).
// Polyphase form: the samples that output k's taps read are split into their even and odd
// phases once, so that each tap reads a contiguous run over all outputs (vectorised) rather
// than a strided dot product per output.
template <int W>
BENDRT_WAVELET_KERNEL void Analyze(const double *x, int n, const DaubechiesFilters &f, WaveletBoundary mode,
                                   double *lo, double *hi) {
    const int L = f.Length(), m = DwtCoeffLength(n, L, mode);
    const AnalysisBoundary b{n, L, mode};
    // Position q = 2k + (L - 1) - j in [0, 2m + L - 2] reads p = q + offset - (L - 1).
    const long p0 = b.Offset() - (L - 1);
    const int phase = m + L / 2;
    thread_local std::vector<double> even, odd;
    even.resize(size_t(phase));
    odd.resize(size_t(phase));
    for (int i = 0; i < phase; ++i) {
        even[size_t(i)] = x[b.Source(p0 + 2L * i)];
        odd[size_t(i)] = x[b.Source(p0 + 2L * i + 1)];
    }
    const double *src[kMaxTaps];
    for (int j = 0; j < L; ++j) {
        const int q0 = L - 1 - j;
        src[j] = ((q0 & 1) ? odd.data() : even.data()) + q0 / 2;
    }
    TwoFilterSums<W>(src, f.decLo.data(), f.decHi.data(), L, m, lo, hi);
}

// lo and hi copied behind and followed by `pad` zeros, so that the synthesis taps need no
// bounds tests.
BENDRT_WAVELET_KERNEL void Padded(const double *v, int m, int pad, std::vector<double> &out) {
    out.resize(size_t(m) + 2 * size_t(pad));
    for (int i = 0; i < pad; ++i) out[size_t(i)] = out[size_t(pad + m + i)] = 0.0;
    for (int i = 0; i < m; ++i) out[size_t(pad + i)] = v[i];
}

// The taps of one output phase (half of the filter's taps), as source runs into the padded
// coefficients and their filter values.
struct PhaseTaps {
    const double *lo[kMaxTaps / 2], *hi[kMaxTaps / 2];
    double cl[kMaxTaps / 2], ch[kMaxTaps / 2];
    int n = 0;
};

// The inverse step: m coefficients each -> n samples, in the same polyphase form: each output
// phase is a sum over its taps of contiguous coefficient runs.
template <int W>
BENDRT_WAVELET_KERNEL void Synthesize(const double *lo, const double *hi, int m, int n, const DaubechiesFilters &f,
                                      WaveletBoundary mode, double *x) {
    const int L = f.Length(), pad = L / 2;
    thread_local std::vector<double> even, odd, lp, hp, joined;
    Padded(lo, m, pad, lp);
    Padded(hi, m, pad, hp);
    PhaseTaps taps[2];  // by output phase
    const bool symmetric = mode == WaveletBoundary::Symmetric;
    for (int j = 0; j < L; ++j) {
        // Symmetric (pywt: zero-upsample, full convolution with rec_lo and rec_hi, keep samples
        // [L - 2, L - 2 + n)): output t = 2i + s takes the taps j of parity s (L is even),
        // coefficient k = i + (L - 2 + s - j) / 2; past m they are zero.
        // Periodization: the analysis is an orthogonal map on the (even) extended signal, so
        // the inverse is its transpose: coefficient k's tap j adds to position
        // q = 2k + (L - 1) - j, which is signal sample q + 1 - L/2 on the period M = 2m.
        const int s = symmetric ? (j & 1) : ((L - 1 - j) & 1);
        const int shift = symmetric ? pad + (L - 2 + s - j) / 2 : pad - (L - 1 - j) / 2;
        PhaseTaps &t = taps[s];
        t.lo[t.n] = lp.data() + shift;
        t.hi[t.n] = hp.data() + shift;
        t.cl[t.n] = symmetric ? f.recLo[j] : f.decLo[j];
        t.ch[t.n] = symmetric ? f.recHi[j] : f.decHi[j];
        ++t.n;
    }
    if (symmetric) {
        const int ne = (n + 1) / 2, no = n / 2;
        even.resize(size_t(ne));
        odd.resize(size_t(no));
        CombinedTapSums<W>(taps[0].lo, taps[0].hi, taps[0].cl, taps[0].ch, taps[0].n, ne, even.data());
        CombinedTapSums<W>(taps[1].lo, taps[1].hi, taps[1].cl, taps[1].ch, taps[1].n, no, odd.data());
        for (int i = 0; i < ne; ++i) x[2 * i] = even[size_t(i)];
        for (int i = 0; i < no; ++i) x[2 * i + 1] = odd[size_t(i)];
        return;
    }
    const int M = 2 * m, phase = m + pad;
    even.resize(size_t(phase));
    odd.resize(size_t(phase));
    CombinedTapSums<W>(taps[0].lo, taps[0].hi, taps[0].cl, taps[0].ch, taps[0].n, phase, even.data());
    CombinedTapSums<W>(taps[1].lo, taps[1].hi, taps[1].cl, taps[1].ch, taps[1].n, phase, odd.data());
    joined.resize(2 * size_t(phase));
    for (int i = 0; i < phase; ++i) {
        joined[2 * size_t(i)] = even[size_t(i)];
        joined[2 * size_t(i) + 1] = odd[size_t(i)];
    }
    // Folded onto the period (an odd signal drops the extension sample): positions
    // [pad - 1, pad - 1 + M) are one period, its first n samples kept; the L positions outside
    // it wrap onto it.
    const double *main = joined.data() + pad - 1;
    for (int t = 0; t < n; ++t) x[t] = main[t];
    for (int q = 0; q < 2 * phase; ++q) {
        if (q == pad - 1) q += M;
        if (q >= 2 * phase) break;
        const int t = ((q + 1 - pad) % M + M) % M;
        if (t < n) x[t] += joined[size_t(q)];
    }
}

// The same steps along y for every column at once: output row k is a combination of input
// rows, so each tap is a contiguous row (vectorised) instead of a strided gather per column.
// The rows are the ones Analyze's samples are (AnalysisBoundary), so both axes share one
// boundary rule.
// in: n rows of w values; lo, hi: DwtCoeffLength rows each.
template <int W>
BENDRT_WAVELET_KERNEL void AnalyzeRows(const double *in, int n, int w, const DaubechiesFilters &f,
                                       WaveletBoundary mode, double *lo, double *hi) {
    const int L = f.Length(), m = DwtCoeffLength(n, L, mode);
    const AnalysisBoundary b{n, L, mode};
    const double *src[kMaxTaps];
    for (int k = 0; k < m; ++k) {
        for (int j = 0; j < L; ++j) src[j] = in + size_t(b.Source(2L * k + b.Offset() - j)) * w;
        TwoFilterSums<W>(src, f.decLo.data(), f.decHi.data(), L, w, lo + size_t(k) * w, hi + size_t(k) * w);
    }
}

// lo, hi: m rows of w values each; out: n rows. Output-centric: row t is the sum of its taps'
// coefficient rows.
template <int W, typename TL, typename TH>
BENDRT_WAVELET_KERNEL void SynthesizeRows(const TL *lo, const TH *hi, int m, int n, int w, const DaubechiesFilters &f,
                                          WaveletBoundary mode, double *out) {
    const int L = f.Length();
    const TL *l[kMaxTaps];
    const TH *h[kMaxTaps];
    double cl[kMaxTaps], ch[kMaxTaps];
    for (int t = 0; t < n; ++t) {
        int taps = 0;
        for (int j = 0; j < L; ++j) {
            int k;
            if (mode == WaveletBoundary::Symmetric) {
                const int u = t + L - 2 - j;
                if (u < 0 || (u & 1) || u / 2 >= m) continue;
                k = u / 2;
                cl[taps] = f.recLo[j];
                ch[taps] = f.recHi[j];
            } else {
                // Position L/2 + 2k - j on the period 2m is t: one k for each j of t's parity.
                const int u = t - L / 2 + j;
                if (u & 1) continue;
                k = ((u / 2) % m + m) % m;
                cl[taps] = f.decLo[j];
                ch[taps] = f.decHi[j];
            }
            l[taps] = lo + size_t(k) * w;
            h[taps] = hi + size_t(k) * w;
            ++taps;
        }
        CombinedTapSums<W>(l, h, cl, ch, taps, w, out + size_t(t) * w);
    }
}

// A per-thread scratch buffer of at least n values. It only grows: resizing the vectors down and
// up again per level and plane cleared them each time (memset was 15 % of the db6 bend).
inline double *Scratch(std::vector<double> &v, size_t n) {
    if (v.size() < n) v.resize(n);
    return v.data();
}

// The bodies of Wavedec2 and Waverec2 (sizes checked by the callers).
template <int W>
BENDRT_WAVELET_KERNEL void AnalyzeLevels(std::span<const float> plane, int rows, int cols, const DaubechiesFilters &f,
                                         WaveletBoundary mode, int levels, WaveletDecomposition &d) {
    d.rows = rows;
    d.cols = cols;
    d.levelInputSize.clear();
    d.details.resize(size_t(levels));
    // Scratch buffers are per thread and only grow: fresh multi-megabyte vectors per level and
    // plane cost page faults, which the kernel serialises across threads (measured: the db6 bend
    // of 228 planes ran on one core).
    thread_local std::vector<double> bufA, bufB, bufLo, bufHi, bufLh, bufHl, bufHh;
    // The approximation being analysed and the next one; symmetric-mode coefficients of small
    // planes outnumber their samples, so every buffer is sized for what it holds.
    std::vector<double> *approx = &bufA, *nextApprox = &bufB;
    std::copy(plane.begin(), plane.end(), Scratch(*approx, plane.size()));
    int r = rows, c = cols;
    const int L = f.Length();
    for (int level = 0; level < levels; ++level) {
        d.levelInputSize.emplace_back(r, c);
        int mc = DwtCoeffLength(c, L, mode), mr = DwtCoeffLength(r, L, mode);
        // Along x (axis 1) for every row: low and high halves.
        double *lo = Scratch(bufLo, size_t(r) * mc), *hi = Scratch(bufHi, size_t(r) * mc);
        const double *a = approx->data();
        for (int y = 0; y < r; ++y) Analyze<W>(&a[size_t(y) * c], c, f, mode, &lo[size_t(y) * mc], &hi[size_t(y) * mc]);
        // Along y (axis 0) for both halves.
        const size_t nd = size_t(mr) * mc;
        double *ll = Scratch(*nextApprox, nd), *lh = Scratch(bufLh, nd), *hl = Scratch(bufHl, nd),
               *hh = Scratch(bufHh, nd);
        AnalyzeRows<W>(lo, r, mc, f, mode, ll, lh);  // lh: low along x, high along y: pywt's cH
        AnalyzeRows<W>(hi, r, mc, f, mode, hl, hh);  // hl: cV, hh: cD
        WaveletDetail &det = d.details[size_t(level)];  // reused: its vectors keep their capacity
        det.rows = mr;
        det.cols = mc;
        det.H.assign(lh, lh + nd);
        det.V.assign(hl, hl + nd);
        det.D.assign(hh, hh + nd);
        std::swap(approx, nextApprox);
        r = mr;
        c = mc;
    }
    d.approxRows = r;
    d.approxCols = c;
    d.approx.assign(approx->data(), approx->data() + size_t(r) * c);
}

template <int W>
BENDRT_WAVELET_KERNEL void SynthesizeLevels(const WaveletDecomposition &d, const DaubechiesFilters &f,
                                            WaveletBoundary mode, std::span<float> out) {
    thread_local std::vector<double> bufA, bufNext, bufLo, bufHi;  // per thread, only grow (see Scratch)
    std::vector<double> *approx = &bufA, *next = &bufNext;  // sized as in AnalyzeLevels
    std::copy(d.approx.begin(), d.approx.end(), Scratch(*approx, d.approx.size()));
    for (int level = int(d.details.size()) - 1; level >= 0; --level) {
        const WaveletDetail &det = d.details[level];
        auto [r, c] = d.levelInputSize[level];
        const int mr = det.rows, mc = det.cols;
        // Inverse along y: (ll, lh) -> lo, (hl, hh) -> hi.
        double *lo = Scratch(bufLo, size_t(r) * mc), *hi = Scratch(bufHi, size_t(r) * mc);
        SynthesizeRows<W>(approx->data(), det.H.data(), mr, r, mc, f, mode, lo);
        SynthesizeRows<W>(det.V.data(), det.D.data(), mr, r, mc, f, mode, hi);
        // Inverse along x for each row.
        double *x = Scratch(*next, size_t(r) * c);
        for (int y = 0; y < r; ++y) Synthesize<W>(&lo[size_t(y) * mc], &hi[size_t(y) * mc], mc, c, f, mode, &x[size_t(y) * c]);
        std::swap(approx, next);
    }
    std::copy(approx->data(), approx->data() + out.size(), out.begin());
}

__attribute__((target("avx2,fma"))) void AnalyzeLevelsAvx2(std::span<const float> plane, int rows, int cols,
                                                           const DaubechiesFilters &f, WaveletBoundary mode,
                                                           int levels, WaveletDecomposition &d) {
    AnalyzeLevels<4>(plane, rows, cols, f, mode, levels, d);
}
void AnalyzeLevelsPortable(std::span<const float> plane, int rows, int cols, const DaubechiesFilters &f,
                           WaveletBoundary mode, int levels, WaveletDecomposition &d) {
    AnalyzeLevels<2>(plane, rows, cols, f, mode, levels, d);  // SSE2: two doubles per register
}
__attribute__((target("avx2,fma"))) void SynthesizeLevelsAvx2(const WaveletDecomposition &d,
                                                              const DaubechiesFilters &f, WaveletBoundary mode,
                                                              std::span<float> out) {
    SynthesizeLevels<4>(d, f, mode, out);
}
void SynthesizeLevelsPortable(const WaveletDecomposition &d, const DaubechiesFilters &f, WaveletBoundary mode,
                              std::span<float> out) {
    SynthesizeLevels<2>(d, f, mode, out);
}

std::atomic<bool> forcePortable{false};
bool UseAvx2() { return CpuHasAvx2Fma() && !forcePortable.load(std::memory_order_relaxed); }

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
    if (UseAvx2()) AnalyzeLevelsAvx2(plane, rows, cols, f, mode, levels, *out);
    else AnalyzeLevelsPortable(plane, rows, cols, f, mode, levels, *out);
}

std::vector<float> Waverec2(const WaveletDecomposition &d, const DaubechiesFilters &f, WaveletBoundary mode) {
    std::vector<float> out(size_t(d.rows) * d.cols);
    Waverec2(d, f, mode, out);
    return out;
}

void Waverec2(const WaveletDecomposition &d, const DaubechiesFilters &f, WaveletBoundary mode, std::span<float> out) {
    if (out.size() != size_t(d.rows) * d.cols) throw std::invalid_argument("wavelet reconstruction into a mis-sized plane");
    if (UseAvx2()) SynthesizeLevelsAvx2(d, f, mode, out);
    else SynthesizeLevelsPortable(d, f, mode, out);
}

const char *WaveletKernels() { return UseAvx2() ? "avx2-fma" : "portable"; }
void ForcePortableWaveletKernels(bool portable) { forcePortable = portable; }

}  // namespace bendrt
