#include "renderer/shapes/triangle_mesh.h"

#include <sstream>
#include <stdexcept>

#include "core/sampling.h"

namespace bendrt {

void ValidateMeshData(const MeshData &m) {
    if (m.p.empty()) throw std::invalid_argument("mesh has no vertices (\"P\")");
    if (m.indices.empty() || m.indices.size() % 3)
        throw std::invalid_argument("number of vertex indices (" + std::to_string(m.indices.size()) +
                                    ") is not a positive multiple of 3");
    for (size_t i = 0; i < m.indices.size(); ++i)
        if (m.indices[i] < 0 || size_t(m.indices[i]) >= m.p.size())
            throw std::invalid_argument("vertex index " + std::to_string(m.indices[i]) + " at position " +
                                        std::to_string(i) + " is out of range [0, " + std::to_string(m.p.size()) + ")");
    auto checkCount = [&](size_t n, const char *what) {
        if (n && n != m.p.size())
            throw std::invalid_argument(std::string("number of ") + what + " (" + std::to_string(n) +
                                        ") differs from the number of vertices (" + std::to_string(m.p.size()) + ")");
    };
    checkCount(m.n.size(), "normals \"N\"");
    checkCount(m.uv.size(), "uvs \"uv\"");
    checkCount(m.s.size(), "tangents \"S\"");
    for (size_t i = 0; i < m.p.size(); ++i)
        if (!IsFinite(m.p[i])) throw std::invalid_argument("vertex " + std::to_string(i) + " is not finite");
    for (size_t i = 0; i < m.n.size(); ++i)
        if (!IsFinite(m.n[i])) throw std::invalid_argument("normal " + std::to_string(i) + " is not finite");
    for (size_t i = 0; i < m.uv.size(); ++i)
        if (!std::isfinite(m.uv[i].x) || !std::isfinite(m.uv[i].y))
            throw std::invalid_argument("uv " + std::to_string(i) + " is not finite");
}

TriangleMesh::TriangleMesh(const Transform &renderFromObject, bool reverseOrientation, MeshData data) {
    ValidateMeshData(data);
    flipNormal_ = reverseOrientation ^ renderFromObject.SwapsHandedness();
    p_.reserve(data.p.size());
    for (const auto &p : data.p) p_.push_back(renderFromObject.ApplyPoint(p));
    for (const auto &n : data.n) {
        Normal3f nr = renderFromObject.ApplyNormal(n);
        if (reverseOrientation) nr = -nr;
        n_.push_back(nr);
    }
    for (const auto &s : data.s) s_.push_back(renderFromObject.ApplyVector(s));
    uv_ = std::move(data.uv);
    indices_ = std::move(data.indices);
    std::vector<float> areas(NumTriangles());
    for (size_t t = 0; t < NumTriangles(); ++t) {
        const Point3f &a = p_[indices_[3 * t]], &b = p_[indices_[3 * t + 1]], &c = p_[indices_[3 * t + 2]];
        areas[t] = 0.5f * Length(Cross(b - a, c - a));
        area_ += areas[t];
    }
    triangleDistribution_ = PiecewiseConstant1D(areas);
}

unsigned TriangleMesh::AddToEmbree(RTCDevice device, RTCScene scene) const {
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto *vb = static_cast<float *>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), p_.size()));
    for (size_t i = 0; i < p_.size(); ++i) {
        vb[3 * i] = p_[i].x;
        vb[3 * i + 1] = p_[i].y;
        vb[3 * i + 2] = p_[i].z;
    }
    auto *ib = static_cast<unsigned *>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                               3 * sizeof(unsigned), NumTriangles()));
    for (size_t i = 0; i < indices_.size(); ++i) ib[i] = unsigned(indices_[i]);
    InstallAlphaFilter(geom);
    return CommitAndAttach(geom, scene);
}

Normal3f TriangleMesh::OrientedNormal(int tri, float b0, float b1, float b2, Normal3f *ns) const {
    int v0 = indices_[3 * tri], v1 = indices_[3 * tri + 1], v2 = indices_[3 * tri + 2];
    Normal3f n = Normalize(Cross(p_[v0] - p_[v2], p_[v1] - p_[v2]));
    if (!n_.empty()) {
        Normal3f s = n_[v0] * b0 + n_[v1] * b1 + n_[v2] * b2;
        s = LengthSquared(s) > 0 ? Normalize(s) : n;
        if (ns) *ns = s;
        return FaceForward(n, s);
    }
    if (flipNormal_) n = -n;
    if (ns) *ns = n;
    return n;
}

Point2f TriangleMesh::UV(int tri, float b0, float b1, float b2) const {
    if (uv_.empty()) return Point2f(b1 + b2, b2);  // default uvs (0,0) (1,0) (1,1)
    return uv_[indices_[3 * tri]] * b0 + uv_[indices_[3 * tri + 1]] * b1 + uv_[indices_[3 * tri + 2]] * b2;
}

void TriangleMesh::TriangleFrame(int tri, float b0, float b1, float b2, SurfaceInteraction *si) const {
    int v0 = indices_[3 * tri], v1 = indices_[3 * tri + 1], v2 = indices_[3 * tri + 2];
    const Point3f &p0 = p_[v0], &p1 = p_[v1], &p2 = p_[v2];
    si->n = OrientedNormal(tri, b0, b1, b2, &si->ns);
    si->uv = UV(tri, b0, b1, b2);
    // dP/du from the uv parameterisation (pbrt-v4), or any tangent when it is degenerate.
    Point2f uv0(0, 0), uv1(1, 0), uv2(1, 1);
    if (!uv_.empty()) {
        uv0 = uv_[v0];
        uv1 = uv_[v1];
        uv2 = uv_[v2];
    }
    Vector2f duv02 = uv0 - uv2, duv12 = uv1 - uv2;
    Vector3f dp02 = p0 - p2, dp12 = p1 - p2;
    float det = duv02.x * duv12.y - duv02.y * duv12.x;
    Vector3f dpdu, dpdv;
    bool degenerate = std::abs(det) < 1e-9f;
    if (!degenerate) {
        dpdu = (dp02 * duv12.y - dp12 * duv02.y) * (1 / det);
        dpdv = (dp12 * duv02.x - dp02 * duv12.x) * (1 / det);
        degenerate = !(LengthSquared(Cross(dpdu, dpdv)) > 0) || !IsFinite(dpdu) || !IsFinite(dpdv);
    }
    if (degenerate) CoordinateSystem(si->n, &dpdu, &dpdv);
    si->dpdv = dpdv;
    // The change of the interpolated vertex normal across the triangle (pbrt-v4), for bump
    // mapping's displaced-normal term; zero without vertex normals.
    si->dndu = si->dndv = Normal3f();
    if (!n_.empty()) {
        Normal3f dn02 = n_[v0] - n_[v2], dn12 = n_[v1] - n_[v2];
        if (!degenerate) {
            si->dndu = (dn02 * duv12.y - dn12 * duv02.y) * (1 / det);
            si->dndv = (dn12 * duv02.x - dn02 * duv12.x) * (1 / det);
        } else if (Vector3f dn = Cross(n_[v2] - n_[v0], n_[v1] - n_[v0]); LengthSquared(dn) > 0) {
            CoordinateSystem(Normalize(dn), &si->dndu, &si->dndv);
        }
    }
    if (!s_.empty()) {
        Vector3f s = s_[v0] * b0 + s_[v1] * b1 + s_[v2] * b2;
        if (LengthSquared(s) > 0) dpdu = s;
    }
    si->dpdu = dpdu;
}

SurfaceInteraction TriangleMesh::Interaction(const Ray &ray, float t, unsigned primID, float u, float v) const {
    SurfaceInteraction si;
    float b0 = 1 - u - v;
    int tri = int(primID);
    si.p = p_[indices_[3 * tri]] * b0 + p_[indices_[3 * tri + 1]] * u + p_[indices_[3 * tri + 2]] * v;
    TriangleFrame(tri, b0, u, v, &si);
    si.wo = -Normalize(ray.d);
    si.material = material;
    si.areaLight = areaLight;
    return si;
}

ShapeSample TriangleMesh::SampleArea(float u0, const Point2f &u) const {
    int tri = triangleDistribution_.SampleDiscrete(u0);
    float b[3];
    SampleUniformTriangle(u, b);
    Point3f p = p_[indices_[3 * tri]] * b[0] + p_[indices_[3 * tri + 1]] * b[1] + p_[indices_[3 * tri + 2]] * b[2];
    return ShapeSample{p, OrientedNormal(tri, b[0], b[1], b[2], nullptr), area_ > 0 ? 1 / area_ : 0.f};
}

Bounds3f TriangleMesh::Bounds() const {
    Bounds3f b;
    for (const auto &p : p_) b.Extend(p);
    return b;
}

DirectionCone TriangleMesh::NormalBounds() const {
    DirectionCone cone;
    for (size_t t = 0; t < NumTriangles() && cone.cosTheta > -1; ++t) {
        Normal3f n = OrientedNormal(int(t), 1.f / 3, 1.f / 3, 1.f / 3, nullptr);
        if (IsFinite(n)) cone = Union(cone, DirectionCone(n));
    }
    return cone.IsEmpty() ? DirectionCone::EntireSphere() : cone;
}

std::string TriangleMesh::ToString() const {
    std::ostringstream s;
    s << "trianglemesh triangles=" << NumTriangles() << " vertices=" << p_.size() << " N=" << !n_.empty()
      << " uv=" << !uv_.empty() << " S=" << !s_.empty();
    return s.str();
}

}  // namespace bendrt
