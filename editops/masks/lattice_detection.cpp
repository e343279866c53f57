#include "editops/masks/lattice_detection.h"

#include "editops/masks/pushpin_filter.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace bendrt {

namespace {

using P = LatticePoint;
P operator+(P a, P b) { return {a.x + b.x, a.y + b.y}; }
P operator-(P a, P b) { return {a.x - b.x, a.y - b.y}; }
P operator*(float s, P a) { return {s * a.x, s * a.y}; }
float Dot(P a, P b) { return a.x * b.x + a.y * b.y; }
float Cross(P a, P b) { return a.x * b.y - a.y * b.x; }
float Len(P a) { return std::sqrt(Dot(a, a)); }

// The most frequent vector among `v` (within 10% + 1 texel), refined to its cluster mean;
// `accept` filters candidates. Returns the support (0 when none is acceptable).
int Cluster(const std::vector<P> &v, const std::function<bool(P)> &accept, P *out) {
    int best = 0;
    float bestLen = 0;
    for (const P &c : v) {
        if (!accept(c)) continue;
        int support = 0;
        for (const P &d : v) support += Len(d - c) < 0.1f * Len(c) + 1;
        if (support > best || (support == best && Len(c) < bestLen)) {
            best = support;
            bestLen = Len(c);
            *out = c;
        }
    }
    if (!best) return 0;
    P sum{0, 0};
    int n = 0;
    for (const P &d : v)
        if (Len(d - *out) < 0.1f * Len(*out) + 1) {
            sum = sum + d;
            ++n;
        }
    *out = (1.f / n) * sum;
    return best;
}

// Lagrange-Gauss reduction: the shortest basis of the same lattice, then det > 0.
void Reduce(P *a, P *b) {
    for (int it = 0; it < 32; ++it) {
        if (Dot(*b, *b) < Dot(*a, *a)) std::swap(*a, *b);
        float m = std::round(Dot(*a, *b) / Dot(*a, *a));
        if (m == 0) break;
        *b = *b - m * *a;
    }
    if (std::abs(a->y) > std::abs(a->x)) std::swap(*a, *b);  // t1 the more horizontal
    if (a->x < 0) *a = -1.f * *a;
    if (Cross(*a, *b) < 0) *b = -1.f * *b;
}

// Local maxima of R over a 9 x 9 window at or above `threshold`; the first in raster order wins a plateau.
std::vector<P> ResponsePeaks(const cv::Mat &R, float threshold) {
    const int w = R.cols, h = R.rows;
    cv::Mat dil;
    cv::dilate(R, dil, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(9, 9)));
    std::vector<P> peaks;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float v = R.at<float>(y, x);
            if (v < threshold || v < dil.at<float>(y, x)) continue;
            bool dup = false;
            for (const P &q : peaks) dup |= std::abs(q.x - x) <= 4 && std::abs(q.y - y) <= 4;
            if (!dup) peaks.push_back({float(x), float(y)});
        }
    return peaks;
}

// Each peak's differences to its 6 nearest peaks (at least 6 texels away), sign-canonical.
std::vector<P> NeighbourDifferences(const std::vector<P> &peaks) {
    std::vector<P> diffs;
    for (const P &p : peaks) {
        std::vector<std::pair<float, P>> near;
        for (const P &q : peaks)
            if (Len(q - p) >= 6) near.push_back({Len(q - p), q - p});
        std::sort(near.begin(), near.end(), [](auto &a, auto &b) { return a.first < b.first; });
        for (size_t k = 0; k < std::min<size_t>(6, near.size()); ++k) {
            P d = near[k].second;
            if (d.y < 0 || (d.y == 0 && d.x < 0)) d = -1.f * d;
            diffs.push_back(d);
        }
    }
    return diffs;
}

// The vertex index range of L: every vertex whose cell can touch the w x h map.
void SetVertexRange(Lattice &L, P seed, int w, int h, float tmax) {
    const float det = Cross(L.t1, L.t2);
    float imin = 1e9f, imax = -1e9f, jmin = 1e9f, jmax = -1e9f;
    for (P c : {P{-tmax, -tmax}, P{w + tmax, -tmax}, P{-tmax, h + tmax}, P{w + tmax, h + tmax}}) {
        P d = c - seed;
        float i = Cross(d, L.t2) / det, j = Cross(L.t1, d) / det;
        imin = std::min(imin, i), imax = std::max(imax, i), jmin = std::min(jmin, j), jmax = std::max(jmax, j);
    }
    L.i0 = int(std::floor(imin)), L.j0 = int(std::floor(jmin));
    L.ni = int(std::ceil(imax)) - L.i0 + 1, L.nj = int(std::ceil(jmax)) - L.j0 + 1;
}

// Places every vertex of L from the seed outwards (breadth first in |i| + |j|), each at the best
// match of `obs` near its prediction from placed neighbours, then refines them by ICM sweeps.
void GrowLattice(Lattice &L, P seed, const cv::Mat &obs, float tmin, const LatticeOptions &o) {
    const int w = obs.cols, h = obs.rows;
    const size_t nv = size_t(L.ni) * L.nj;
    L.vertex.assign(nv, P{});
    L.matched.assign(nv, 0);
    std::vector<char> placed(nv, 0);
    auto idx = [&](int i, int j) { return size_t(j - L.j0) * L.ni + (i - L.i0); };
    auto in = [&](int i, int j) { return i >= L.i0 && j >= L.j0 && i < L.i0 + L.ni && j < L.j0 + L.nj; };

    const float rs = std::max(2.f, o.searchFraction * tmin);
    auto match = [&](P pred, P *out) {
        if (pred.x < 0 || pred.y < 0 || pred.x > w - 1 || pred.y > h - 1) return false;
        float best = -1e30f;
        int bx = -1, by = -1;
        int r = int(std::ceil(rs));
        for (int y = std::max(0, int(pred.y) - r); y <= std::min(h - 1, int(pred.y) + r + 1); ++y)
            for (int x = std::max(0, int(pred.x) - r); x <= std::min(w - 1, int(pred.x) + r + 1); ++x) {
                float d2 = (x - pred.x) * (x - pred.x) + (y - pred.y) * (y - pred.y);
                if (d2 > rs * rs) continue;
                float e = obs.at<float>(y, x) - o.smoothness * d2 / (rs * rs);
                if (e > best) best = e, bx = x, by = y;
            }
        if (bx < 0) return false;
        // Sub-texel: a parabola through the observation in x and in y.
        auto vertex = [&](float a, float b, float c) { float d = a - 2 * b + c; return d < 0 ? 0.5f * (a - c) / d : 0.f; };
        float ox = bx > 0 && bx < w - 1 ? vertex(obs.at<float>(by, bx - 1), obs.at<float>(by, bx), obs.at<float>(by, bx + 1)) : 0;
        float oy = by > 0 && by < h - 1 ? vertex(obs.at<float>(by - 1, bx), obs.at<float>(by, bx), obs.at<float>(by + 1, bx)) : 0;
        *out = {bx + std::clamp(ox, -0.5f, 0.5f), by + std::clamp(oy, -0.5f, 0.5f)};
        return true;
    };
    const int dirs[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    auto globalStep = [&](int di, int dj) { return float(di) * L.t1 + float(dj) * L.t2; };
    // Prediction of v from placed neighbours u = v - e by their local translation.
    auto predict = [&](int i, int j, bool secondDifference) {
        P sum{0, 0};
        int n = 0;
        for (auto &d : dirs) {
            int ui = i - d[0], uj = j - d[1];
            if (!in(ui, uj) || !placed[idx(ui, uj)]) continue;
            P xu = L.vertex[idx(ui, uj)];
            int wi = i + d[0], wj = j + d[1];  // the vertex beyond v: a midpoint when placed
            if (secondDifference && in(wi, wj) && placed[idx(wi, wj)]) {
                sum = sum + 0.5f * (xu + L.vertex[idx(wi, wj)]);
            } else {
                int ti = ui - d[0], tj = uj - d[1];
                P step = in(ti, tj) && placed[idx(ti, tj)] ? xu - L.vertex[idx(ti, tj)] : globalStep(d[0], d[1]);
                sum = sum + (xu + step);
            }
            ++n;
        }
        return n ? (1.f / n) * sum : P{};
    };
    std::vector<std::pair<int, int>> order;
    for (int j = L.j0; j < L.j0 + L.nj; ++j)
        for (int i = L.i0; i < L.i0 + L.ni; ++i) order.push_back({i, j});
    std::stable_sort(order.begin(), order.end(), [](auto &a, auto &b) {
        return std::abs(a.first) + std::abs(a.second) < std::abs(b.first) + std::abs(b.second);
    });
    L.vertex[idx(0, 0)] = seed;
    L.matched[idx(0, 0)] = placed[idx(0, 0)] = 1;
    for (auto [i, j] : order) {
        if (i == 0 && j == 0) continue;
        P pred = predict(i, j, false), x;
        L.matched[idx(i, j)] = match(pred, &x);
        L.vertex[idx(i, j)] = L.matched[idx(i, j)] ? x : pred;
        placed[idx(i, j)] = 1;
    }
    for (int sweep = 0; sweep < o.icmSweeps; ++sweep)
        for (auto [i, j] : order) {
            if (i == 0 && j == 0) continue;  // the seed anchors the lattice
            P pred = predict(i, j, true), x;
            L.matched[idx(i, j)] = match(pred, &x);
            L.vertex[idx(i, j)] = L.matched[idx(i, j)] ? x : pred;
        }
}

}  // namespace

std::optional<Lattice> DetectLattice(const std::vector<float> &response, const std::vector<float> &combined, int w,
                                     int h, int px, int py, const LatticeOptions &o, std::string *whyNot,
                                     const LatticePoint *periods) {
    auto fail = [&](const std::string &why) -> std::optional<Lattice> {
        if (whyNot) *whyNot = why;
        return std::nullopt;
    };
    // Response normalised by its maximum near the puncture.
    const float r0 = ResponseAtPuncture(response, w, h, px, py);
    if (!(r0 > 0)) return fail("the pushpin gives no response at its own puncture");
    cv::Mat R(h, w, CV_32F);
    for (size_t i = 0; i < response.size(); ++i) R.ptr<float>()[i] = response[i] / r0;
    const std::vector<P> peaks = ResponsePeaks(R, o.peakThreshold);
    if (peaks.size() < 5) return fail("the pushpin response has " + std::to_string(peaks.size()) + " peak(s), fewer than 5");

    const std::vector<P> diffs = NeighbourDifferences(peaks);
    Lattice L;
    L.peaks = int(peaks.size());
    int s1 = Cluster(diffs, [](P) { return true; }, &L.t1);
    int s2 = s1 ? Cluster(diffs, [&](P c) { return std::abs(Cross(L.t1, c)) > 0.5f * Len(L.t1) * Len(c); }, &L.t2) : 0;
    if (s1 < 3 || s2 < 3) return fail("no two independent repeating translations among the pushpin peaks");
    Reduce(&L.t1, &L.t2);
    if (periods) {
        P p1 = periods[0], p2 = periods[1];
        Reduce(&p1, &p2);
        // The same lattice when each basis' vectors are integer combinations of the other's.
        auto integral = [](P a, P b, P t) {
            const float d = Cross(a, b), u = Cross(t, b) / d, v = Cross(a, t) / d;
            return std::abs(u - std::round(u)) < 0.2f && std::abs(v - std::round(v)) < 0.2f;
        };
        const bool same = integral(p1, p2, L.t1) && integral(p1, p2, L.t2) && integral(L.t1, L.t2, p1) &&
                          integral(L.t1, L.t2, p2);
        if (!same) {
            for (P *t : {&p1, &p2}) {
                // The differences are sign-canonical (y >= 0): compare in the same convention.
                const P want = t->y < 0 || (t->y == 0 && t->x < 0) ? -1.f * *t : *t;
                P refined;
                if (Cluster(diffs, [&](P c) { return Len(c - want) < 0.1f * Len(want) + 1; }, &refined) &&
                    Len(refined - want) < 0.2f * Len(want) + 1)
                    *t = refined;
            }
            Reduce(&p1, &p2);
            L.t1 = p1, L.t2 = p2, L.fromPeriods = true;
        }
    }
    const float tmin = std::min(Len(L.t1), Len(L.t2)), tmax = std::max(Len(L.t1), Len(L.t2));
    if (tmin < 4) return fail("the repetition is shorter than 4 texels");

    // Seed: the peak nearest the puncture.
    P seed = peaks[0];
    for (const P &p : peaks)
        if (Len(p - P{float(px), float(py)}) < Len(seed - P{float(px), float(py)})) seed = p;

    // Observation: NCC with the seed tile on the combined map (lightness + pushpin response).
    const int dw = std::max(3, int(std::lround(0.5f * tmax)));
    cv::Mat C(h, w, CV_32F, const_cast<float *>(combined.data())), Cp;
    cv::copyMakeBorder(C, Cp, dw, dw, dw, dw, cv::BORDER_REFLECT);
    cv::Mat tmpl = Cp(cv::Rect(int(seed.x), int(seed.y), 2 * dw + 1, 2 * dw + 1)).clone();
    cv::Mat obs;
    cv::matchTemplate(Cp, tmpl, obs, cv::TM_CCOEFF_NORMED);

    SetVertexRange(L, seed, w, h, tmax);
    GrowLattice(L, seed, obs, tmin, o);
    return L;
}

}  // namespace bendrt
