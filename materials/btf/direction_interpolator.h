// Barycentric interpolation over a measured direction set (a BTF's light or view list), as the
// Bonn reference library does it: directions map to parabolic coordinates (x/(1+z), y/(1+z)), a
// virtual ring of max(10, lowest ring's count) points just below the horizon closes the
// hemisphere, and OpenCV's Subdiv2D builds the Delaunay triangulation. A query gets the three
// vertices of its triangle with barycentric weights; weights on the virtual ring are dropped
// (not renormalised), so their sum fades to zero between the lowest measured ring (75 degrees
// for UBO2014) and the horizon. DfmfBtf applies that fade to the decoded value (not to stored
// log values). Below the horizon every weight is zero.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "materials/btf/ubo2014_file.h"
#include "core/vecmath.h"

namespace bendrt {

struct DirectionWeights {
    std::array<int, 3> index{0, 0, 0};  // measured direction indices
    std::array<float, 3> weight{0, 0, 0};
};

class DirectionInterpolator {
  public:
    explicit DirectionInterpolator(const std::vector<BtfDirection> &directions);
    // w: unit direction in the material's local frame (+z up). `hint`, if given, is a triangle
    // from an earlier lookup (any value; -1 for none), tried first and updated: consecutive
    // lookups of nearly the same direction (a pixel's samples, for the view) skip the grid. The
    // result does not depend on the hint.
    DirectionWeights Barycentric(const Vector3f &w, int *hint = nullptr) const;
    // The measured direction nearest to w (weight 1), for "nearest" interpolation.
    DirectionWeights Nearest(const Vector3f &w) const;
    size_t NumTriangles() const { return triangles_.size(); }

  private:
    // The constructor's steps, in order.
    void AddPoints(const std::vector<BtfDirection> &dirs);
    void Triangulate();
    void InvertBarycentricMaps();
    void BuildCellGrid();

    std::vector<Point2f> points_;        // parabolic coordinates; measured first, then the ring
    std::vector<Vector3f> directions_;   // measured, Cartesian
    int numMeasured_ = 0;
    std::vector<std::array<int, 3>> triangles_;
    // Per triangle, its first two barycentric coordinates as affine functions of the point,
    // l_i = a_i x + b_i y + c_i (inverted once here: the per-query divisions were half the cost
    // of a lookup in a render).
    // In float: a lookup's coordinates are float, and the maps of all triangles (7 KB for Dome 1)
    // stay in L1 beside a render's other data.
    struct BarycentricMap {
        float a0, b0, c0, a1, b1, c1;
    };
    std::vector<BarycentricMap> maps_;
    DirectionWeights WeightsOf(int triangle, const float l[3]) const;
    // A grid over [-R, R]^2 listing, per cell, the triangles that overlap it, exactly rather
    // than by bounding box. For Dome 1 at cosine-distributed queries that is 1.65 candidates
    // per lookup; bounding boxes on a 64^2 grid gave 3.59 (BM_DirectionLookup 64 -> 34 ns).
    // Cell c's entries are cellTriangles_[cellStart_[c] .. cellStart_[c + 1]).
    int gridRes_ = 128;
    float gridExtent_ = 1.2f;
    int CellOf(float v) const;  // the grid column (row) of parabolic coordinate x (y)
    std::vector<int> cellStart_;
    std::vector<uint16_t> cellTriangles_;
};

}  // namespace bendrt
