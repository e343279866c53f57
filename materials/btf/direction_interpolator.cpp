#include "materials/btf/direction_interpolator.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <map>
#include <stdexcept>

namespace bendrt {

namespace {
Point2f Parabolic(const Vector3f &w) { return {w.x / (1 + w.z), w.y / (1 + w.z)}; }
Vector3f Cartesian(const BtfDirection &d) {
    return {std::sin(d.theta) * std::cos(d.phi), std::sin(d.theta) * std::sin(d.phi), std::cos(d.theta)};
}
}  // namespace

DirectionInterpolator::DirectionInterpolator(const std::vector<BtfDirection> &dirs) {
    if (dirs.size() < 3) throw std::invalid_argument("direction interpolation needs at least 3 directions");
    AddPoints(dirs);
    Triangulate();
    InvertBarycentricMaps();
    if (triangles_.size() > 65535) throw std::invalid_argument("direction interpolation: over 65535 triangles");
    BuildCellGrid();
}

// The measured directions in parabolic coordinates, then a virtual ring just below the horizon.
void DirectionInterpolator::AddPoints(const std::vector<BtfDirection> &dirs) {
    float maxTheta = 0;
    std::map<int, int> ringCount;  // theta in 0.1 degrees -> count
    for (const auto &d : dirs) {
        directions_.push_back(Cartesian(d));
        points_.push_back(Parabolic(directions_.back()));
        maxTheta = std::max(maxTheta, d.theta);
        ringCount[int(std::lround(d.theta * 1800 / Pi))]++;
    }
    numMeasured_ = int(dirs.size());
    // The virtual ring just below the horizon (z slightly negative: parabolic radius > 1).
    int n = std::max(10, ringCount.rbegin()->second);
    const float thetaRing = Radians(91);
    for (int i = 0; i < n; ++i) {
        float phi = 2 * Pi * (i + 0.5f) / n;
        points_.push_back(Parabolic(SphericalDirection(std::sin(thetaRing), std::cos(thetaRing), phi)));
    }
}

// Delaunay triangles of the points (OpenCV's Subdiv2D), without those touching its outer vertices.
void DirectionInterpolator::Triangulate() {
    gridExtent_ = 0;
    for (const auto &p : points_) gridExtent_ = std::max({gridExtent_, std::abs(p.x), std::abs(p.y)});
    gridExtent_ *= 1.01f;
    cv::Subdiv2D subdiv(cv::Rect2f(-2 * gridExtent_, -2 * gridExtent_, 4 * gridExtent_, 4 * gridExtent_));
    std::map<std::pair<float, float>, int> indexOf;
    for (size_t i = 0; i < points_.size(); ++i) {
        subdiv.insert(cv::Point2f(points_[i].x, points_[i].y));
        indexOf[{points_[i].x, points_[i].y}] = int(i);
    }
    std::vector<cv::Vec6f> tris;
    subdiv.getTriangleList(tris);
    for (const auto &t : tris) {
        std::array<int, 3> idx;
        bool ok = true;
        for (int k = 0; k < 3; ++k) {
            auto it = indexOf.find({t[2 * k], t[2 * k + 1]});
            if (it == indexOf.end()) {
                ok = false;  // a triangle touching Subdiv2D's outer bounding vertices
                break;
            }
            idx[k] = it->second;
        }
        if (ok) triangles_.push_back(idx);
    }
}

void DirectionInterpolator::InvertBarycentricMaps() {
    for (const auto &t : triangles_) {
        const Point2f &a = points_[t[0]], &c1 = points_[t[1]], &c2 = points_[t[2]];
        const double det = double(c1.y - c2.y) * (a.x - c2.x) + double(c2.x - c1.x) * (a.y - c2.y);
        BarycentricMap m{0, 0, -1, 0, 0, -1};  // degenerate: l0 = -1 everywhere, never chosen
        if (det != 0) {
            // l0 = ((c1.y - c2.y)(x - c2.x) + (c2.x - c1.x)(y - c2.y)) / det, l1 likewise.
            const double a0 = double(c1.y - c2.y) / det, b0 = double(c2.x - c1.x) / det;
            const double a1 = double(c2.y - a.y) / det, b1 = double(a.x - c2.x) / det;
            m = {float(a0), float(b0), float(-(a0 * c2.x + b0 * c2.y)), float(a1), float(b1), float(-(a1 * c2.x + b1 * c2.y))};
        }
        maps_.push_back(m);
    }
}

void DirectionInterpolator::BuildCellGrid() {
    std::vector<std::vector<int>> cells(size_t(gridRes_) * gridRes_);
    const double cellSize = 2.0 * gridExtent_ / gridRes_, margin = 1e-3 * cellSize;
    for (int t = 0; t < int(triangles_.size()); ++t) {
        float x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
        for (int v : triangles_[t]) {
            x0 = std::min(x0, points_[v].x);
            x1 = std::max(x1, points_[v].x);
            y0 = std::min(y0, points_[v].y);
            y1 = std::max(y1, points_[v].y);
        }
        for (int gy = CellOf(y0); gy <= CellOf(y1); ++gy)
            for (int gx = CellOf(x0); gx <= CellOf(x1); ++gx) {
                // The cell (grown by a margin, so that rounding never loses a triangle) against
                // each edge's line: the triangle misses the cell when all four corners lie outside
                // one edge.
                const double cx0 = -gridExtent_ + gx * cellSize - margin, cx1 = cx0 + cellSize + 2 * margin;
                const double cy0 = -gridExtent_ + gy * cellSize - margin, cy1 = cy0 + cellSize + 2 * margin;
                bool overlaps = true;
                for (int e = 0; e < 3 && overlaps; ++e) {
                    const Point2f &p = points_[triangles_[t][e]], &q = points_[triangles_[t][(e + 1) % 3]],
                                  &r = points_[triangles_[t][(e + 2) % 3]];
                    auto side = [&](double x, double y) { return double(q.x - p.x) * (y - p.y) - double(q.y - p.y) * (x - p.x); };
                    const double inside = side(r.x, r.y);
                    bool anyInside = false;
                    for (double x : {cx0, cx1})
                        for (double y : {cy0, cy1}) anyInside |= side(x, y) * inside >= 0;
                    overlaps = anyInside;
                }
                if (overlaps) cells[size_t(gy) * gridRes_ + gx].push_back(t);
            }
    }
    cellStart_.push_back(0);
    for (const auto &c : cells) {
        cellTriangles_.insert(cellTriangles_.end(), c.begin(), c.end());
        cellStart_.push_back(int(cellTriangles_.size()));
    }
}

int DirectionInterpolator::CellOf(float v) const {
    return std::clamp(int((v + gridExtent_) / (2 * gridExtent_) * gridRes_), 0, gridRes_ - 1);
}

DirectionWeights DirectionInterpolator::WeightsOf(int tri, const float l[3]) const {
    DirectionWeights r;
    for (int k = 0; k < 3; ++k) {
        const int v = triangles_[size_t(tri)][k];
        const bool measured = v < numMeasured_;
        r.index[k] = measured ? v : 0;
        r.weight[k] = measured ? std::max(l[k], 0.f) : 0.f;  // the virtual ring contributes nothing
    }
    return r;
}

DirectionWeights DirectionInterpolator::Barycentric(const Vector3f &w, int *hint) const {
    if (w.z <= 0) return {};
    const Point2f p = Parabolic(w);
    auto coordinates = [&](int tri, float l[3]) {
        const BarycentricMap &m = maps_[size_t(tri)];
        l[0] = m.a0 * p.x + m.b0 * p.y + m.c0;
        l[1] = m.a1 * p.x + m.b1 * p.y + m.c1;
        l[2] = 1 - l[0] - l[1];
        return std::min({l[0], l[1], l[2]});
    };
    float l[3] = {0, 0, 0};
    // The hinted triangle, when p lies inside it by a margin far above rounding: then no other
    // triangle can have a larger smallest coordinate, so the grid search below would pick the
    // same one, and the weights are bit for bit the same with or without the hint.
    if (hint && *hint >= 0 && size_t(*hint) < triangles_.size() && coordinates(*hint, l) > 1e-4f) return WeightsOf(*hint, l);
    const size_t cell = size_t(CellOf(p.y)) * gridRes_ + CellOf(p.x);
    // Of the cell's candidates, the triangle whose smallest barycentric coordinate is largest:
    // the one that contains p (on a shared edge either, with the same weights). Every candidate
    // is tested, without an early exit: the branch on each test mispredicted, and a call per
    // test made half of the lookup's cost.
    int tri = -1;
    float best = -Infinity;
    for (int i = cellStart_[cell]; i < cellStart_[cell + 1]; ++i) {
        float c[3];
        const float smallest = coordinates(cellTriangles_[size_t(i)], c);
        if (smallest > best) {
            best = smallest;
            tri = cellTriangles_[size_t(i)];
            l[0] = c[0];
            l[1] = c[1];
            l[2] = c[2];
        }
    }
    if (best < -1e-5f) return {};  // outside the triangulated disk (beyond the virtual ring), or no candidate
    if (hint) *hint = tri;
    return WeightsOf(tri, l);
}

DirectionWeights DirectionInterpolator::Nearest(const Vector3f &w) const {
    DirectionWeights r;
    if (w.z <= 0) return r;
    float best = -2;
    for (int i = 0; i < numMeasured_; ++i) {
        float c = Dot(w, directions_[i]);
        if (c > best) {
            best = c;
            r.index[0] = i;
        }
    }
    r.weight[0] = 1;
    return r;
}

}  // namespace bendrt
