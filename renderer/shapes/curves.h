// pbrt-v4's "curve": cubic Bézier segments of a given width, intersected by Embree's native
// curve primitives — ray-facing flat ribbons for "flat" and "cylinder" (the latter with its
// shading normal swept across the width, as pbrt-v4 fakes a round fibre), normal-oriented
// ribbons for "ribbon". uv = (position along the curve, position across it), which `hair` reads.
#pragma once
#include <array>
#include <vector>

#include "renderer/shapes/shape.h"

namespace bendrt {

enum class CurveType { Flat, Cylinder, Ribbon };

struct CurveSegment {
    std::array<Point3f, 4> cp;  // render space
    float width0, width1;       // full widths at the ends (render-space units)
    float u0, u1;               // the segment's range of the curve's u
    Normal3f n0{}, n1{};        // ribbon normals at the ends
};

class Curves final : public Shape {
  public:
    Curves(CurveType type, std::vector<CurveSegment> segments);
    unsigned AddToEmbree(RTCDevice device, RTCScene scene) const override;
    SurfaceInteraction Interaction(const Ray &ray, float t, unsigned primID, float u, float v) const override;
    float Area() const override;
    // Curves cannot be area lights (as in pbrt-v4); creation rejects that, so this is never called.
    ShapeSample SampleArea(float u0, const Point2f &u) const override;
    Bounds3f Bounds() const override;
    std::string ToString() const override;

  private:
    CurveType type_;
    std::vector<CurveSegment> segments_;
};

// The cubic Bézier control points of segment `seg` of a curve given in pbrt-v4's "bezier" or
// "bspline" basis of degree 2 or 3.
std::array<Point3f, 4> CubicBezierSegment(const std::vector<Point3f> &cp, int degree, bool bspline, int seg);

}  // namespace bendrt
