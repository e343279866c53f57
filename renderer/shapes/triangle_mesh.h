// Triangle meshes in render space (or in an object-instance's space), pbrt-v4 semantics:
// optional per-vertex normals N (they decide the geometric normal's side), uvs and tangents S.
#pragma once
#include <vector>

#include "core/distribution.h"
#include "renderer/shapes/shape.h"

namespace bendrt {

// Object-space mesh data as loaders produce it.
struct MeshData {
    std::vector<Point3f> p;
    std::vector<Normal3f> n;   // empty or one per vertex
    std::vector<Point2f> uv;   // empty or one per vertex
    std::vector<Vector3f> s;   // empty or one per vertex (tangents)
    std::vector<int> indices;  // 3 per triangle
};

class TriangleMesh final : public Shape {
  public:
    // Transforms the data to render space. Throws std::invalid_argument with a precise
    // message for out-of-range indices, mismatched attribute counts or non-finite data.
    TriangleMesh(const Transform &renderFromObject, bool reverseOrientation, MeshData data);

    unsigned AddToEmbree(RTCDevice device, RTCScene scene) const override;
    SurfaceInteraction Interaction(const Ray &ray, float t, unsigned primID, float u, float v) const override;
    float Area() const override { return area_; }
    ShapeSample SampleArea(float u0, const Point2f &u) const override;
    Bounds3f Bounds() const override;
    // The union of every triangle's oriented normal (at its centroid).
    DirectionCone NormalBounds() const override;
    std::string ToString() const override;
    size_t NumTriangles() const { return indices_.size() / 3; }

  private:
    void TriangleFrame(int tri, float b0, float b1, float b2, SurfaceInteraction *si) const;
    // The geometric normal oriented by pbrt-v4's rules; *ns gets the shading normal.
    Normal3f OrientedNormal(int tri, float b0, float b1, float b2, Normal3f *ns) const;
    Point2f UV(int tri, float b0, float b1, float b2) const;
    std::vector<Point3f> p_;
    std::vector<Normal3f> n_;
    std::vector<Point2f> uv_;
    std::vector<Vector3f> s_;
    std::vector<int> indices_;
    bool flipNormal_;  // reverseOrientation ^ transformSwapsHandedness
    float area_ = 0;
    PiecewiseConstant1D triangleDistribution_;
};

// Checks a MeshData for consistency; throws std::invalid_argument naming the problem.
void ValidateMeshData(const MeshData &m);

}  // namespace bendrt
