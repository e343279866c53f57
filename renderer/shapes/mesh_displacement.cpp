#include "renderer/shapes/mesh_displacement.h"

#include <tbb/parallel_for.h>

#include <stdexcept>
#include <string>
#include <unordered_map>

namespace bendrt {

std::vector<Normal3f> VertexNormals(const std::vector<Point3f> &p, const std::vector<int> &indices) {
    std::vector<Normal3f> n(p.size(), Normal3f(0, 0, 0));
    for (size_t i = 0; i + 2 < indices.size(); i += 3) {
        const int a = indices[i], b = indices[i + 1], c = indices[i + 2];
        Normal3f fn = Cross(p[size_t(b)] - p[size_t(a)], p[size_t(c)] - p[size_t(b)]);
        if (LengthSquared(fn) > 0) {
            fn = Normalize(fn);
            n[size_t(a)] += fn, n[size_t(b)] += fn, n[size_t(c)] += fn;
        }
    }
    for (auto &v : n)
        if (LengthSquared(v) > 0) v = Normalize(v);
    return n;
}

namespace {

constexpr size_t kMaxTriangles = size_t(1) << 26;

struct Refiner {
    MeshData &mesh;
    const Transform &renderFromObject;
    float maxDistance;
    std::unordered_map<uint64_t, int> splits;  // edge (lo, hi) -> its midpoint vertex
    std::vector<int> out;

    float Distance(int a, int b) const {
        return bendrt::Distance(renderFromObject.ApplyPoint(mesh.p[size_t(a)]), renderFromObject.ApplyPoint(mesh.p[size_t(b)]));
    }
    int Midpoint(int a, int b) {
        const uint64_t key = (uint64_t(uint32_t(std::min(a, b))) << 32) | uint32_t(std::max(a, b));
        if (auto it = splits.find(key); it != splits.end()) return it->second;
        const int m = int(mesh.p.size());
        splits.emplace(key, m);
        mesh.p.push_back((mesh.p[size_t(a)] + mesh.p[size_t(b)]) * 0.5f);
        Normal3f n = mesh.n[size_t(a)] + mesh.n[size_t(b)];
        if (LengthSquared(n) > 0) n = Normalize(n);
        mesh.n.push_back(n);
        const Point2f &ua = mesh.uv[size_t(a)], &ub = mesh.uv[size_t(b)];
        mesh.uv.push_back(Point2f((ua.x + ub.x) / 2, (ua.y + ub.y) / 2));
        return m;
    }
    void Refine(int v0, int v1, int v2, int depth) {
        const float d01 = Distance(v0, v1), d12 = Distance(v1, v2), d20 = Distance(v2, v0);
        // Depth 48 halves an edge 2^24 times: float positions stop changing long before.
        if ((d01 < maxDistance && d12 < maxDistance && d20 < maxDistance) || depth > 48) {
            // A clear error instead of exhausting memory on a tiny edge length.
            if (out.size() >= 3 * kMaxTriangles)
                throw std::invalid_argument("displacement would refine the mesh past " + std::to_string(kMaxTriangles) +
                                            " triangles; raise \"edgelength\"");
            out.insert(out.end(), {v0, v1, v2});
            return;
        }
        // The longest edge first (pbrt-v4's order, so that shared edges split the same way).
        int v[3];
        if (d01 > d12) {
            if (d01 > d20) v[0] = v0, v[1] = v1, v[2] = v2;
            else v[0] = v2, v[1] = v0, v[2] = v1;
        } else {
            if (d12 > d20) v[0] = v1, v[1] = v2, v[2] = v0;
            else v[0] = v2, v[1] = v0, v[2] = v1;
        }
        const int mid = Midpoint(v[0], v[1]);
        Refine(v[0], mid, v[2], depth + 1);
        Refine(mid, v[1], v[2], depth + 1);
    }
};

}  // namespace

MeshData DisplaceMesh(MeshData mesh, const Transform &renderFromObject, float edgeLength,
                      const DisplacementFunction &displacement) {
    if (mesh.uv.empty()) throw std::invalid_argument("vertex uvs are required for displacement (as in pbrt-v4)");
    if (!(edgeLength > 0)) throw std::invalid_argument("\"edgelength\" must be positive");
    if (mesh.n.empty()) mesh.n = VertexNormals(mesh.p, mesh.indices);
    mesh.s.clear();
    const std::vector<int> triangles = std::move(mesh.indices);
    Refiner r{mesh, renderFromObject, edgeLength, {}, {}};
    for (size_t i = 0; i + 2 < triangles.size(); i += 3) r.Refine(triangles[i], triangles[i + 1], triangles[i + 2], 0);
    mesh.indices = std::move(r.out);
    tbb::parallel_for(size_t(0), mesh.p.size(), [&](size_t i) {
        mesh.p[i] += mesh.n[i] * displacement(mesh.p[i], mesh.n[i], mesh.uv[i]);
    });
    mesh.n = VertexNormals(mesh.p, mesh.indices);
    return mesh;
}

}  // namespace bendrt
