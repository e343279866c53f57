// pbrt-v4's mesh displacement: refinement bounds every edge and leaves no cracks (each interior
// edge shared by exactly two triangles), vertices land on the analytic displaced surface, and a
// scene's "texture displacement" moves the mesh (uvs required, as in pbrt-v4).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "renderer/shapes/mesh_displacement.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

// The unit square in z = 0 as two triangles, uv = (x, y), normal +z.
MeshData Square() {
    MeshData m;
    m.p = {Point3f(0, 0, 0), Point3f(1, 0, 0), Point3f(1, 1, 0), Point3f(0, 1, 0)};
    m.uv = {Point2f(0, 0), Point2f(1, 0), Point2f(1, 1), Point2f(0, 1)};
    m.indices = {0, 1, 2, 0, 2, 3};
    return m;
}

TEST(MeshDisplacement, RefinementBoundsEdgesInRenderSpaceWithoutCracks) {
    // Render space stretches x by 3: edges are measured there.
    const Transform renderFromObject = Scale(3, 1, 1);
    MeshData m = DisplaceMesh(Square(), renderFromObject, 0.1f, [](const Point3f &, const Normal3f &, const Point2f &) { return 0.f; });
    ASSERT_GT(m.indices.size() / 3, 100u);
    std::map<std::pair<int, int>, int> uses;
    for (size_t t = 0; t < m.indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const int a = m.indices[t + size_t(k)], b = m.indices[t + size_t((k + 1) % 3)];
            EXPECT_LT(Distance(renderFromObject.ApplyPoint(m.p[size_t(a)]), renderFromObject.ApplyPoint(m.p[size_t(b)])), 0.1f);
            ++uses[{std::min(a, b), std::max(a, b)}];
        }
    // A crack (T-junction) leaves an interior edge used once; the square's border is used once.
    for (const auto &[edge, n] : uses) {
        const Point3f &a = m.p[size_t(edge.first)], &b = m.p[size_t(edge.second)];
        const bool border = (a.x == 0 && b.x == 0) || (a.x == 1 && b.x == 1) || (a.y == 0 && b.y == 0) || (a.y == 1 && b.y == 1);
        EXPECT_EQ(n, border ? 1 : 2) << a.x << "," << a.y << " - " << b.x << "," << b.y;
    }
    // The total area is kept (nothing displaced) and every uv still equals its position.
    double area = 0;
    for (size_t t = 0; t < m.indices.size(); t += 3)
        area += 0.5 * Length(Cross(m.p[size_t(m.indices[t + 1])] - m.p[size_t(m.indices[t])],
                                   m.p[size_t(m.indices[t + 2])] - m.p[size_t(m.indices[t])]));
    EXPECT_NEAR(area, 1.0, 1e-5);
    for (size_t i = 0; i < m.p.size(); ++i) {
        EXPECT_NEAR(m.uv[i].x, m.p[i].x, 1e-6f);
        EXPECT_NEAR(m.uv[i].y, m.p[i].y, 1e-6f);
    }
}

TEST(MeshDisplacement, VerticesLandOnTheDisplacedSurfaceWithItsNormals) {
    // z = h(u) = 0.1 sin(2 pi u): every vertex on it; the recomputed normals approach the
    // analytic (-h'(u), 0, 1) / |...| as the edges shrink.
    auto h = [](float u) { return 0.1f * std::sin(2 * Pi * u); };
    MeshData m = DisplaceMesh(Square(), Transform(), 0.02f, [&](const Point3f &, const Normal3f &n, const Point2f &uv) {
        EXPECT_NEAR(n.z, 1.f, 1e-6f);  // the computed normals of the flat square
        return h(uv.x);
    });
    float worst = 0;
    for (size_t i = 0; i < m.p.size(); ++i) {
        EXPECT_NEAR(m.p[i].z, h(m.uv[i].x), 1e-6f);
        if (m.uv[i].x <= 0 || m.uv[i].x >= 1) continue;  // the border has one-sided normals
        const float slope = 0.1f * 2 * Pi * std::cos(2 * Pi * m.uv[i].x);
        const Normal3f expected = Normalize(Normal3f(-slope, 0, 1));
        worst = std::max(worst, Length(m.n[i] - expected));
    }
    EXPECT_LT(worst, 0.02f);
    EXPECT_THROW(DisplaceMesh([] { MeshData s = Square(); s.uv.clear(); return s; }(), Transform(), 0.1f,
                              [](const Point3f &, const Normal3f &, const Point2f &) { return 0.f; }),
                 std::invalid_argument);
}

TEST(MeshDisplacement, SceneTextureDisplacementMovesTheMeshAndNeedsUvs) {
    const std::string mesh = "Shape \"trianglemesh\" \"point3 P\" [ 0 0 0  1 0 0  1 1 0  0 1 0 ] \"integer indices\" [ 0 1 2 0 2 3 ]";
    const std::string head = "Texture \"up\" \"float\" \"constant\" \"float value\" 0.5\n";
    test::CaptureDiagnostics quiet;
    auto desc = ParseSceneString("WorldBegin\n" + head + mesh + " \"point2 uv\" [ 0 0 1 0 1 1 0 1 ] \"texture displacement\" \"up\" \"float edgelength\" 0.25\n", "d.pbrt", ".");
    RenderScene scene(desc, RenderOptions{});
    EXPECT_NEAR(scene.WorldBounds().pMin.z, 0.5f, 1e-6f);
    EXPECT_NEAR(scene.WorldBounds().pMax.z, 0.5f, 1e-6f);
    auto e = test::ErrorsOf([&] {
        RenderScene s(ParseSceneString("WorldBegin\n" + head + mesh + " \"texture displacement\" \"up\"\n", "d.pbrt", "."), RenderOptions{});
    });
    ASSERT_FALSE(e.empty());
    EXPECT_NE(e[0].find("d.pbrt:3:1: trianglemesh: vertex uvs are required for displacement"), std::string::npos) << e[0];
}

}  // namespace
}  // namespace bendrt
