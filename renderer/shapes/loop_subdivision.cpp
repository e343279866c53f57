#include "renderer/shapes/loop_subdivision.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>

namespace bendrt {

namespace {
// The mesh's connectivity, from its half-edges sorted by edge: every unique edge once (in the
// order of its (smaller, larger) vertex pair), the edge each face corner starts, and each
// vertex's one-ring in compressed rows. (A std::map of edges was most of a subdivided mesh's
// load time.)
struct Topology {
    std::vector<std::array<int, 2>> edges;     // (smaller, larger) vertex index
    std::vector<std::array<int, 2>> opposite;  // an edge's opposite vertices in its first two faces
    std::vector<int> faceCount;                // faces sharing the edge (1: a boundary edge)
    std::vector<int> edgeOfCorner;             // corner i of the index list starts edge edgeOfCorner[i]
    std::vector<int> ringStart, ring;          // vertex v's neighbours: ring[ringStart[v] .. ringStart[v + 1])
    std::vector<bool> boundary;
    std::vector<std::array<int, 2>> boundaryNeighbours;  // the first two along boundary edges
    std::vector<int> boundaryCount;
    size_t Valence(size_t v) const { return size_t(ringStart[v + 1] - ringStart[v]); }
};

Topology Analyse(const std::vector<int> &idx, size_t nVerts) {
    Topology t;
    std::vector<std::pair<uint64_t, int>> corners(idx.size());
    for (size_t f = 0; f < idx.size(); f += 3)
        for (size_t k = 0; k < 3; ++k) {
            const uint32_t a = uint32_t(idx[f + k]), b = uint32_t(idx[f + (k + 1) % 3]);
            corners[f + k] = {uint64_t(std::min(a, b)) << 32 | std::max(a, b), int(f + k)};
        }
    std::sort(corners.begin(), corners.end());
    t.edgeOfCorner.resize(idx.size());
    for (size_t i = 0; i < corners.size(); ++i) {
        const int corner = corners[i].second;
        const size_t f = size_t(corner) / 3 * 3, k = size_t(corner) % 3;
        const int c = idx[f + (k + 2) % 3];
        if (i == 0 || corners[i].first != corners[i - 1].first) {
            t.edges.push_back({int(corners[i].first >> 32), int(corners[i].first & 0xffffffffu)});
            t.opposite.push_back({c, c});
            t.faceCount.push_back(0);
        } else if (t.faceCount.back() == 1) {
            t.opposite.back()[1] = c;
        }
        ++t.faceCount.back();
        t.edgeOfCorner[size_t(corner)] = int(t.edges.size() - 1);
    }
    t.ringStart.assign(nVerts + 1, 0);
    for (const auto &e : t.edges) {
        ++t.ringStart[size_t(e[0]) + 1];
        ++t.ringStart[size_t(e[1]) + 1];
    }
    for (size_t v = 0; v < nVerts; ++v) t.ringStart[v + 1] += t.ringStart[v];
    t.ring.resize(size_t(t.ringStart[nVerts]));
    std::vector<int> fill(t.ringStart.begin(), t.ringStart.end() - 1);
    t.boundary.assign(nVerts, false);
    t.boundaryNeighbours.assign(nVerts, {0, 0});
    t.boundaryCount.assign(nVerts, 0);
    for (size_t e = 0; e < t.edges.size(); ++e) {
        const int a = t.edges[e][0], b = t.edges[e][1];
        t.ring[size_t(fill[size_t(a)]++)] = b;
        t.ring[size_t(fill[size_t(b)]++)] = a;
        if (t.faceCount[e] != 1) continue;
        for (auto [v, w] : {std::pair{a, b}, std::pair{b, a}}) {
            t.boundary[size_t(v)] = true;
            int &n = t.boundaryCount[size_t(v)];
            if (n < 2) t.boundaryNeighbours[size_t(v)][size_t(n)] = w;
            ++n;
        }
    }
    return t;
}

float Beta(size_t valence) { return valence == 3 ? 3.f / 16 : 3.f / (8 * valence); }
float LimitGamma(size_t valence) { return 1 / (valence + 3 / (8 * Beta(valence))); }

// (1 - n w) v + w sum(ring) for interior vertices; (1 - 2 w) v + w (b0 + b1) on a boundary.
Point3f WeighRing(const Topology &t, const std::vector<Point3f> &p, size_t v, float interiorWeight, float boundaryWeight) {
    if (t.boundary[v] && t.boundaryCount[v] >= 2) {
        const auto &b = t.boundaryNeighbours[v];
        return p[v] * (1 - 2 * boundaryWeight) + (p[size_t(b[0])] + p[size_t(b[1])]) * boundaryWeight;
    }
    const size_t n = t.Valence(v);
    if (n == 0) return p[v];
    Point3f sum(0, 0, 0);
    for (int i = t.ringStart[v]; i < t.ringStart[v + 1]; ++i) sum += p[size_t(t.ring[size_t(i)])];
    return p[v] * (1 - float(n) * interiorWeight) + sum * interiorWeight;
}
}  // namespace

MeshData LoopSubdivide(int levels, const std::vector<int> &indicesIn, const std::vector<Point3f> &pIn) {
    if (indicesIn.empty() || indicesIn.size() % 3) throw std::invalid_argument("\"indices\" must hold three per triangle");
    for (int i : indicesIn)
        if (i < 0 || size_t(i) >= pIn.size())
            throw std::invalid_argument("vertex index " + std::to_string(i) + " out of range (" +
                                        std::to_string(pIn.size()) + " vertices)");
    std::vector<int> idx = indicesIn;
    std::vector<Point3f> p = pIn;
    for (int level = 0; level < levels; ++level) {
        Topology t = Analyse(idx, p.size());
        std::vector<Point3f> next(p.size());
        for (size_t v = 0; v < p.size(); ++v) next[v] = WeighRing(t, p, v, Beta(t.Valence(v)), 1.f / 8);
        // One odd vertex per edge, numbered after the even ones in edge order.
        const int firstOdd = int(next.size());
        for (size_t e = 0; e < t.edges.size(); ++e) {
            Point3f a = p[size_t(t.edges[e][0])], b = p[size_t(t.edges[e][1])];
            const auto &opp = t.opposite[e];
            next.push_back(t.faceCount[e] == 2
                               ? (a + b) * (3.f / 8) + (p[size_t(opp[0])] + p[size_t(opp[1])]) * (1.f / 8)
                               : (a + b) * 0.5f);
        }
        std::vector<int> out;
        out.reserve(idx.size() * 4);
        for (size_t f = 0; f < idx.size(); f += 3) {
            int a = idx[f], b = idx[f + 1], c = idx[f + 2];
            int ab = firstOdd + t.edgeOfCorner[f], bc = firstOdd + t.edgeOfCorner[f + 1],
                ca = firstOdd + t.edgeOfCorner[f + 2];
            out.insert(out.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
        }
        idx = std::move(out);
        p = std::move(next);
    }
    // Push every vertex to the limit surface.
    Topology t = Analyse(idx, p.size());
    MeshData m;
    m.p.resize(p.size());
    // A boundary's limit is the cubic B-spline's, (b0 + 4 v + b1) / 6 (pbrt-v4 weighs 1/5, which
    // is not the limit of its own boundary rule: its boundaries creep with the level).
    for (size_t v = 0; v < p.size(); ++v) m.p[v] = WeighRing(t, p, v, LimitGamma(t.Valence(v)), 1.f / 6);
    m.indices = std::move(idx);
    m.n.assign(m.p.size(), Normal3f());
    for (size_t f = 0; f < m.indices.size(); f += 3) {
        const size_t a = size_t(m.indices[f]), b = size_t(m.indices[f + 1]), c = size_t(m.indices[f + 2]);
        Vector3f fn = Cross(m.p[b] - m.p[a], m.p[c] - m.p[a]);  // |fn| = twice the area
        m.n[a] += fn;
        m.n[b] += fn;
        m.n[c] += fn;
    }
    for (auto &n : m.n)
        if (LengthSquared(n) > 0) n = Normalize(n);
    return m;
}

}  // namespace bendrt
