#include "renderer/shapes/loop_subdivision.h"

#include <map>
#include <stdexcept>

namespace bendrt {

namespace {
using Edge = std::pair<int, int>;  // (smaller, larger) vertex index
Edge MakeEdge(int a, int b) { return a < b ? Edge{a, b} : Edge{b, a}; }

struct Topology {
    std::map<Edge, std::vector<int>> opposite;  // an edge's opposite vertex in each adjacent face
    std::vector<std::vector<int>> neighbours;   // one-ring, each once
    std::vector<bool> boundary;
    std::vector<std::vector<int>> boundaryNeighbours;  // along boundary edges
};

Topology Analyse(const std::vector<int> &idx, size_t nVerts) {
    Topology t;
    t.neighbours.resize(nVerts);
    t.boundary.assign(nVerts, false);
    t.boundaryNeighbours.resize(nVerts);
    for (size_t f = 0; f < idx.size(); f += 3)
        for (int k = 0; k < 3; ++k) {
            int a = idx[f + size_t(k)], b = idx[f + size_t((k + 1) % 3)], c = idx[f + size_t((k + 2) % 3)];
            t.opposite[MakeEdge(a, b)].push_back(c);
        }
    for (const auto &[e, opp] : t.opposite) {
        auto add = [&](int v, int w) {
            auto &n = t.neighbours[size_t(v)];
            if (std::find(n.begin(), n.end(), w) == n.end()) n.push_back(w);
        };
        add(e.first, e.second);
        add(e.second, e.first);
        if (opp.size() == 1) {
            t.boundary[size_t(e.first)] = t.boundary[size_t(e.second)] = true;
            t.boundaryNeighbours[size_t(e.first)].push_back(e.second);
            t.boundaryNeighbours[size_t(e.second)].push_back(e.first);
        }
    }
    return t;
}

float Beta(size_t valence) { return valence == 3 ? 3.f / 16 : 3.f / (8 * valence); }
float LimitGamma(size_t valence) { return 1 / (valence + 3 / (8 * Beta(valence))); }

// (1 - n w) v + w sum(ring) for interior vertices; (1 - 2 w) v + w (b0 + b1) on a boundary.
Point3f WeighRing(const Topology &t, const std::vector<Point3f> &p, size_t v, float interiorWeight, float boundaryWeight) {
    if (t.boundary[v] && t.boundaryNeighbours[v].size() >= 2) {
        const auto &b = t.boundaryNeighbours[v];
        return p[v] * (1 - 2 * boundaryWeight) + (p[size_t(b[0])] + p[size_t(b[1])]) * boundaryWeight;
    }
    const auto &ring = t.neighbours[v];
    if (ring.empty()) return p[v];
    Point3f sum(0, 0, 0);
    for (int w : ring) sum += p[size_t(w)];
    float weight = interiorWeight;
    return p[v] * (1 - ring.size() * weight) + sum * weight;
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
        for (size_t v = 0; v < p.size(); ++v)
            next[v] = WeighRing(t, p, v, Beta(t.neighbours[v].size()), 1.f / 8);
        // One odd vertex per edge.
        std::map<Edge, int> odd;
        for (const auto &[e, opp] : t.opposite) {
            Point3f a = p[size_t(e.first)], b = p[size_t(e.second)];
            Point3f q = opp.size() == 2 ? (a + b) * (3.f / 8) + (p[size_t(opp[0])] + p[size_t(opp[1])]) * (1.f / 8)
                                        : (a + b) * 0.5f;
            odd[e] = int(next.size());
            next.push_back(q);
        }
        std::vector<int> out;
        out.reserve(idx.size() * 4);
        for (size_t f = 0; f < idx.size(); f += 3) {
            int a = idx[f], b = idx[f + 1], c = idx[f + 2];
            int ab = odd[MakeEdge(a, b)], bc = odd[MakeEdge(b, c)], ca = odd[MakeEdge(c, a)];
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
    for (size_t v = 0; v < p.size(); ++v) m.p[v] = WeighRing(t, p, v, LimitGamma(t.neighbours[v].size()), 1.f / 6);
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
