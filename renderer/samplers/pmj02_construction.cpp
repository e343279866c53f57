#include "renderer/samplers/pmj02_construction.h"

#include <algorithm>
#include <bit>
#include <stdexcept>
#include <string>

#include "core/rng.h"

namespace bendrt {

namespace {

// The elementary intervals of a level of M = 2^m points: shape a has 2^a columns and 2^(m-a)
// rows; a point in fine cell (i, j) of the M x M grid lies in column i >> (m - a), row j >> a.
class ElementaryIntervals {
  public:
    explicit ElementaryIntervals(int m) : m_(m), occupied_(size_t(m + 1), std::vector<uint8_t>(size_t(1) << m, 0)) {}
    size_t Cell(int a, uint32_t i, uint32_t j) const { return (size_t(i >> (m_ - a)) << (m_ - a)) | (j >> a); }
    bool Free(int a, uint32_t i, uint32_t j) const { return !occupied_[size_t(a)][Cell(a, i, j)]; }
    void Mark(uint32_t i, uint32_t j) {
        for (int a = 0; a <= m_; ++a) occupied_[size_t(a)][Cell(a, i, j)] = 1;
    }
    int Log2Count() const { return m_; }

  private:
    int m_;
    std::vector<std::vector<uint8_t>> occupied_;
};

// A region of the fine grid, aligned and a power of two on each side: the subquadrant the pmj
// rule assigns to a new point.
struct Region {
    uint32_t x0, y0, side;
};

// A fine row j for column i that leaves every elementary interval free, searched depth first
// over the bits of j from the top (after t bits the interval of shape m - t is decided), both
// branches in random order; false where none exists.
bool FindRow(const ElementaryIntervals &ei, uint32_t i, const Region &r, RNG &rng, uint32_t *j) {
    const int m = ei.Log2Count();
    const int freeBits = std::countr_zero(r.side);
    struct Frame {
        int t;
        uint32_t prefix;
    };
    std::vector<Frame> stack{{m - freeBits, r.y0 >> freeBits}};
    while (!stack.empty()) {
        Frame f = stack.back();
        stack.pop_back();
        // All of j's bits from the top t are fixed: the intervals of shapes a >= m - t are decided.
        uint32_t jTop = f.prefix << (m - f.t);
        bool ok = true;
        for (int a = m - f.t; a <= m && ok; ++a) ok = ei.Free(a, i, jTop);
        if (!ok) continue;
        if (f.t == m) {
            *j = f.prefix;
            return true;
        }
        uint32_t first = rng.Uniform32() & 1;
        stack.push_back({f.t + 1, (f.prefix << 1) | (first ^ 1)});
        stack.push_back({f.t + 1, (f.prefix << 1) | first});
    }
    return false;
}

uint64_t ToroidalDistance2(FixedPoint2 a, FixedPoint2 b) {
    // The wrapped difference of two fixed-point fractions is their distance on the torus.
    int64_t dx = int32_t(a.x - b.x), dy = int32_t(a.y - b.y);
    return uint64_t(dx * dx) + uint64_t(dy * dy);
}

// One new point in region r. The (0,2) conditions leave few valid fine cells (in practice one: the
// last points of a level are forced), so the blue-noise freedom is the jitter inside them:
// `candidates` jittered positions over the valid cells, and the one farthest from `placed` wins.
bool PlacePoint(ElementaryIntervals &ei, const Region &r, const std::vector<FixedPoint2> &placed, int candidates,
                RNG &rng, FixedPoint2 *out) {
    const int m = ei.Log2Count();
    std::vector<uint32_t> columns;
    for (uint32_t i = r.x0; i < r.x0 + r.side; ++i)
        if (ei.Free(m, i, 0)) columns.push_back(i);
    for (size_t k = columns.size(); k > 1; --k) std::swap(columns[k - 1], columns[rng.Uniform32() % k]);
    std::vector<std::pair<uint32_t, uint32_t>> cells;
    for (uint32_t i : columns) {
        uint32_t j;
        if (FindRow(ei, i, r, rng, &j)) cells.emplace_back(i, j);
        if (int(cells.size()) == candidates) break;
    }
    if (cells.empty()) return false;
    uint64_t best = 0;
    size_t bestCell = 0;
    for (int c = 0; c < std::max(candidates, 1); ++c) {
        const auto [i, j] = cells[size_t(c) % cells.size()];
        FixedPoint2 p{(i << (32 - m)) | (rng.Uniform32() >> m), (j << (32 - m)) | (rng.Uniform32() >> m)};
        uint64_t nearest = ~uint64_t(0);
        for (const FixedPoint2 &q : placed) nearest = std::min(nearest, ToroidalDistance2(p, q));
        if (c == 0 || nearest > best) {
            best = nearest;
            *out = p;
            bestCell = size_t(c) % cells.size();
        }
    }
    ei.Mark(cells[bestCell].first, cells[bestCell].second);
    return true;
}

// The fine cell of a point on the 2^m grid.
uint32_t Fine(uint32_t v, int m) { return m == 0 ? 0 : v >> (32 - m); }

}  // namespace

std::vector<FixedPoint2> GeneratePmj02bn(int count, uint64_t seed, int candidates) {
    if (count < 1 || !std::has_single_bit(uint32_t(count)) || count > (1 << 20))
        throw std::invalid_argument("pmj02bn: point count " + std::to_string(count) + " is not a power of two <= 2^20");
    RNG rng(seed);
    std::vector<FixedPoint2> points{{rng.Uniform32(), rng.Uniform32()}};
    while (int(points.size()) < count) {
        const int n = int(points.size()), m = std::countr_zero(uint32_t(n)) + 1;  // level of M = 2n points
        const bool evenStep = (m & 1) == 1;  // n = 4^k: fill the diagonally opposite subquadrants
        const int k = evenStep ? (m - 1) / 2 : (m - 2) / 2;
        const uint32_t quadrantSide = 1u << (m - k - 1);  // a subquadrant of a 2^-k cell, in fine cells
        bool done = false;
        for (int attempt = 0; attempt < 64 && !done; ++attempt) {
            ElementaryIntervals ei(m);
            for (const FixedPoint2 &p : points) ei.Mark(Fine(p.x, m), Fine(p.y, m));
            std::vector<FixedPoint2> placed = points;
            std::vector<uint8_t> oddFirstChoice(size_t(n), 0);
            done = true;
            for (int q = 0; q < n && done; ++q) {
                // The old point whose 2^-k cell the new point q goes into, and its subquadrant there.
                const int base = evenStep ? q : q % (n / 2);
                const FixedPoint2 p = points[size_t(base)];
                uint32_t cx = k == 0 ? 0 : p.x >> (32 - k), cy = k == 0 ? 0 : p.y >> (32 - k);
                uint32_t qx = (p.x >> (31 - k)) & 1, qy = (p.y >> (31 - k)) & 1;
                uint32_t tx, ty;
                if (evenStep) {
                    tx = qx ^ 1;
                    ty = qy ^ 1;
                } else {
                    // The two subquadrants left empty, (qx, 1-qy) and (1-qx, qy): a random one for
                    // the first half of the level, the other for the second.
                    if (q < n / 2) oddFirstChoice[size_t(q)] = uint8_t(rng.Uniform32() & 1);
                    bool keepX = oddFirstChoice[size_t(base)] ^ (q >= n / 2);
                    tx = keepX ? qx : qx ^ 1;
                    ty = keepX ? qy ^ 1 : qy;
                }
                Region r{((cx << 1) | tx) * quadrantSide, ((cy << 1) | ty) * quadrantSide, quadrantSide};
                FixedPoint2 np;
                if (!PlacePoint(ei, r, placed, candidates, rng, &np)) {
                    done = false;
                    break;
                }
                placed.push_back(np);
            }
            if (done) points = std::move(placed);
        }
        if (!done)
            throw std::runtime_error("pmj02bn: no (0,2) extension found for level " + std::to_string(2 * n));
    }
    return points;
}

int Pmj02NetPrefixLog2(const std::vector<FixedPoint2> &points) {
    int best = -1;
    for (int m = 0; (size_t(1) << m) <= points.size(); ++m) {
        ElementaryIntervals ei(m);
        for (size_t q = 0; q < (size_t(1) << m); ++q) {
            uint32_t i = Fine(points[q].x, m), j = Fine(points[q].y, m);
            for (int a = 0; a <= m; ++a)
                if (!ei.Free(a, i, j)) return best;
            ei.Mark(i, j);
        }
        best = m;
    }
    return best;
}

}  // namespace bendrt
