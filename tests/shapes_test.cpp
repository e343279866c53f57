// Geometry: PLY (ASCII, binary LE/BE), glTF import, triangle shading frames and normal
// orientation, exact spheres, Embree hits and occlusion.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <filesystem>

#include "renderer/accel/embree_accel.h"
#include "renderer/shapes/cylinder.h"
#include "renderer/shapes/gltf_reader.h"
#include "renderer/render/shape_factory.h"
#include "renderer/shapes/loop_subdivision.h"
#include "renderer/shapes/ply_reader.h"
#include "core/rng.h"
#include "renderer/shapes/disk.h"
#include "renderer/shapes/sphere.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

std::string PlyHeader(const std::string &format) {
    return "ply\nformat " + format + " 1.0\ncomment test\nelement vertex 4\nproperty float x\nproperty float y\n"
           "property float z\nproperty float nx\nproperty float ny\nproperty float nz\nproperty float u\nproperty float v\n"
           "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
}

const float kVerts[4][8] = {{0, 0, 0, 0, 0, 1, 0, 0}, {1, 0, 0, 0, 0, 1, 1, 0}, {1, 1, 0, 0, 0, 1, 1, 1}, {0, 1, 0, 0, 0, 1, 0, 1}};

void CheckQuad(const MeshData &m) {
    ASSERT_EQ(m.p.size(), 4u);
    ASSERT_EQ(m.n.size(), 4u);
    ASSERT_EQ(m.uv.size(), 4u);
    EXPECT_EQ(m.indices, (std::vector<int>{0, 1, 2, 0, 2, 3}));  // quad -> fan of two triangles
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(m.p[i].x, kVerts[i][0]);
        EXPECT_EQ(m.p[i].y, kVerts[i][1]);
        EXPECT_EQ(m.uv[i].y, kVerts[i][7]);
    }
}

template <typename T> void Put(std::string &s, T v, bool bigEndian) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (bigEndian == (std::endian::native == std::endian::little)) std::reverse(b, b + sizeof(T));
    s.append(b, sizeof(T));
}

TEST(Ply, AsciiAndBinaryBothEndiannesses) {
    std::string dir = test::TempDir("ply");
    std::string ascii = PlyHeader("ascii");
    for (auto &v : kVerts) {
        for (float f : v) ascii += std::to_string(f) + " ";
        ascii += "\n";
    }
    ascii += "4 0 1 2 3\n";
    test::WriteFile(dir + "/a.ply", ascii);
    CheckQuad(ReadPlyMesh(dir + "/a.ply"));
    for (bool be : {false, true}) {
        std::string bin = PlyHeader(be ? "binary_big_endian" : "binary_little_endian");
        for (auto &v : kVerts)
            for (float f : v) Put(bin, f, be);
        Put(bin, uint8_t(4), be);
        for (int i : {0, 1, 2, 3}) Put(bin, int32_t(i), be);
        test::WriteFile(dir + "/b.ply", bin);
        CheckQuad(ReadPlyMesh(dir + "/b.ply"));
    }
}

TEST(Ply, MalformedFilesAreCleanErrors) {
    std::string dir = test::TempDir("plybad");
    auto err = [&](const std::string &contents) {
        test::WriteFile(dir + "/x.ply", contents);
        auto e = test::ErrorsOf([&] { ReadPlyMesh(dir + "/x.ply"); });
        return e.empty() ? std::string() : e[0];
    };
    EXPECT_NE(err("not a ply").find("missing \"ply\" magic"), std::string::npos);
    EXPECT_NE(err(PlyHeader("ascii") + "0 0 0").find("more than the file can hold"), std::string::npos);
    std::string truncated = PlyHeader("binary_little_endian");
    for (auto &v : kVerts)
        for (float f : v) Put(truncated, f, false);
    Put(truncated, uint8_t(4), false);
    Put(truncated, int32_t(0), false);  // three of the four face indices are missing
    EXPECT_NE(err(truncated).find("unexpected end of file"), std::string::npos) << err(truncated);
    // A corrupt count must not allocate: rejected against the file size.
    EXPECT_NE(err("ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\nend_header\n")
                  .find("more than the file can hold"), std::string::npos);
    std::string oob = PlyHeader("ascii");
    for (int i = 0; i < 4; ++i) oob += "0 0 0 0 0 1 0 0\n";
    oob += "3 0 1 9\n";
    EXPECT_NE(err(oob).find("vertex index 9"), std::string::npos);
    // Fuzz finding (UBSan, float-cast-overflow): an index or a list length that no int holds is an
    // error, not an undefined conversion; and a fractional or negative count is rejected as well.
    std::string huge = PlyHeader("ascii");
    for (int i = 0; i < 4; ++i) huge += "0 0 0 0 0 1 0 0\n";
    EXPECT_NE(err(huge + "3 0 1 1e300\n").find("face 0: index"), std::string::npos) << err(huge + "3 0 1 1e300\n");
    EXPECT_NE(err(huge + "3 0 1 nan\n").find("out of range"), std::string::npos);
    EXPECT_NE(err(huge + "-3 0 1 2\n").find("vertex count"), std::string::npos);
    std::string listVertex = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                             "property float z\nproperty list uchar float extra\nend_header\n0 0 0 1e20 1\n";
    EXPECT_NE(err(listVertex).find("list length"), std::string::npos) << err(listVertex);
}

TEST(Gltf, LoadsMeshesTransformsAndBaseColour) {
    std::string dir = std::string(BENDRT_TESTDATA_DIR) + "/assimp-testmodels/usr/share/assimp/models/glTF2";
    ASSERT_TRUE(std::filesystem::exists(dir)) << "run scripts/setup.sh";
    auto box = ReadGltf(dir + "/BoxTextured-glTF/BoxTextured.gltf");
    ASSERT_EQ(box.size(), 1u);
    EXPECT_EQ(box[0].mesh.p.size(), 24u);
    EXPECT_EQ(box[0].mesh.indices.size(), 36u);
    EXPECT_EQ(box[0].mesh.n.size(), 24u);
    EXPECT_EQ(box[0].mesh.uv.size(), 24u);
    // The file's root node rotates the box by -90 degrees about x (a matrix in the file).
    Vector3f y = box[0].sceneFromNode.ApplyVector(Vector3f(0, 1, 0));
    EXPECT_NEAR(std::abs(y.z), 1, 1e-5);
    auto glb = ReadGltf(dir + "/BoxTextured-glTF-Binary/BoxTextured.glb");
    EXPECT_EQ(glb[0].mesh.indices, box[0].mesh.indices);
    auto engine = ReadGltf(dir + "/2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
    EXPECT_GT(engine.size(), 20u);
}

// By default a glTF mesh takes the current material (a measured material can go on it); with
// "usematerials" each primitive gets a diffuse material of its baseColorFactor.
TEST(Gltf, SceneShapeUsesTheCurrentMaterialUnlessAskedForTheFiles) {
    std::string file = std::string(BENDRT_TESTDATA_DIR) +
                       "/assimp-testmodels/usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured.gltf";
    auto scene = [&](const std::string &extra) {
        return ParseSceneString("WorldBegin\nMaterial \"conductor\"\nTranslate 0 0 5\nShape \"gltf\" \"string filename\" \"" +
                                    file + "\"" + extra + "\n",
                                "g.pbrt");
    };
    RenderScene current(scene(""), RenderOptions{});
    auto hit = current.Intersect(Ray({0, 0, 0}, {0, 0, 1}));
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->p.z, 4.5, 1e-4);  // a unit cube centred at z = 5
    ASSERT_NE(hit->material, nullptr);
    EXPECT_NE(hit->material->ToString().find("conductor"), std::string::npos) << hit->material->ToString();
    RenderScene own(scene(" \"bool usematerials\" true"), RenderOptions{});
    auto hit2 = own.Intersect(Ray({0, 0, 0}, {0, 0, 1}));
    ASSERT_TRUE(hit2);
    ASSERT_NE(hit2->material, nullptr);
    EXPECT_NE(hit2->material->ToString().find("diffuse"), std::string::npos) << hit2->material->ToString();
}

TEST(TriangleMesh, ShadingFrameFollowsUvAndNormalsDecideOrientation) {
    MeshData m;
    m.p = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}};
    m.uv = {{0, 0}, {1, 0}, {1, 1}};
    m.indices = {0, 1, 2};
    TriangleMesh plain(Transform(), false, m);
    SurfaceInteraction si = plain.Interaction(Ray({1.5f, 0.5f, 1}, {0, 0, -1}), 1, 0, 0.5f, 0.25f);
    EXPECT_NEAR(si.n.z, 1, 1e-6);  // cross(p0-p2, p1-p2) points +z for counter-clockwise winding
    EXPECT_NEAR(Normalize(si.dpdu).x, 1, 1e-6);  // dP/du along +x: u grows with x
    EXPECT_NEAR(si.uv.x, 0.75f, 1e-6);
    TriangleMesh reversed(Transform(), true, m);
    EXPECT_NEAR(reversed.Interaction(Ray({1.5f, 0.5f, 1}, {0, 0, -1}), 1, 0, 0.5f, 0.25f).n.z, -1, 1e-6);
    m.n = {{0, 0, -1}, {0, 0, -1}, {0, 0, -1}};
    TriangleMesh withN(Transform(), false, m);
    auto sn = withN.Interaction(Ray({1.5f, 0.5f, 1}, {0, 0, -1}), 1, 0, 0.5f, 0.25f);
    EXPECT_NEAR(sn.n.z, -1, 1e-6);  // flipped to agree with N
    EXPECT_NEAR(sn.ns.z, -1, 1e-6);
    TriangleMesh mirrored(Scale(-1, 1, 1), false, MeshData{m.p, {}, m.uv, {}, m.indices});
    // A mirroring transform keeps the object-space orientation (+z here), as in pbrt-v4.
    EXPECT_NEAR(mirrored.Interaction(Ray({-1.5f, 0.5f, 1}, {0, 0, -1}), 1, 0, 0.5f, 0.25f).n.z, 1, 1e-6);
    EXPECT_NEAR(plain.Area(), 2, 1e-6);
}

TEST(Sphere, ExactIntersectionThroughEmbree) {
    EmbreeAccel accel;
    Sphere s(Translate({0, 0, 5}) * Scale(2, 2, 2), false, 1, -1, 1, 360);
    Sphere cut(Translate({10, 0, 0}), false, 1, -1, 0, 360);  // lower hemisphere only
    s.AddToEmbree(accel.Device(), accel.TopScene());
    cut.AddToEmbree(accel.Device(), accel.TopScene());
    accel.Commit();
    RayHit hit;
    ASSERT_TRUE(accel.Intersect(Ray({0, 0, 0}, {0, 0, 1}), Infinity, &hit));
    EXPECT_NEAR(hit.t, 3, 1e-6);  // exact: centre 5, radius 2
    SurfaceInteraction si = s.Interaction(Ray({0, 0, 0}, {0, 0, 1}), hit.t, hit.primID, 0, 0);
    EXPECT_NEAR(si.n.z, -1, 1e-5);
    EXPECT_NEAR(si.p.z, 3, 1e-5);
    EXPECT_NEAR(s.Area(), 4 * Pi * 4, 1e-3);
    // Grazing offsets of the exact sphere: a ray at distance 1.999 hits, 2.001 misses.
    EXPECT_TRUE(accel.Intersect(Ray({1.999f, 0, 0}, {0, 0, 1}), Infinity, &hit));
    EXPECT_FALSE(accel.Intersect(Ray({2.001f, 0, 0}, {0, 0, 1}), Infinity, &hit));
    // The cut sphere: from above, the ray passes the missing top and hits the inside of the bottom.
    ASSERT_TRUE(accel.Intersect(Ray({10, 0, 5}, {0, 0, -1}), Infinity, &hit));
    EXPECT_NEAR(hit.t, 6, 1e-5);
    EXPECT_TRUE(accel.Occluded(Ray({0, 0, 0}, {0, 0, 10}), 1));
    EXPECT_FALSE(accel.Occluded(Ray({0, 0, 0}, {0, 0, 10}), 0.2f));
}

// The cylinder against its closed forms: hits at the radius, the z range and phimax clipping
// (a ray through the missing half hits the far wall), outward normals, uv, area, and area
// samples that lie on the surface, uniformly in z and phi.
TEST(Cylinder, ExactIntersectionClippingAreaAndSamples) {
    EmbreeAccel accel;
    Cylinder full(Translate({0, 0, 0}), false, 2, -1, 3, 360);
    Cylinder half(Translate({20, 0, 0}), false, 2, -1, 1, 180);  // phi in [0, 180]: the y >= 0 half
    full.AddToEmbree(accel.Device(), accel.TopScene());
    half.AddToEmbree(accel.Device(), accel.TopScene());
    accel.Commit();
    RayHit hit;
    // From the axis outwards: the wall at x = 2, normal pointing away from the axis.
    ASSERT_TRUE(accel.Intersect(Ray({0, 0, 1}, {1, 0, 0}), Infinity, &hit));
    EXPECT_NEAR(hit.t, 2, 1e-6);
    SurfaceInteraction si = full.Interaction(Ray({0, 0, 1}, {1, 0, 0}), hit.t, hit.primID, 0, 0);
    EXPECT_NEAR(si.n.x, 1, 1e-5);
    EXPECT_NEAR(si.uv.x, 0, 1e-5);
    EXPECT_NEAR(si.uv.y, 0.5, 1e-5);  // z = 1 of [-1, 3]
    // From outside at 45 degrees of azimuth, above the top (z = 3.5): a miss; below it: a hit.
    const float c = std::sqrt(0.5f);
    EXPECT_FALSE(accel.Intersect(Ray({10 * c, 10 * c, 3.5f}, {-c, -c, 0}), Infinity, &hit));
    ASSERT_TRUE(accel.Intersect(Ray({10 * c, 10 * c, 2.5f}, {-c, -c, 0}), Infinity, &hit));
    EXPECT_NEAR(hit.t, 8, 1e-5);
    si = full.Interaction(Ray({10 * c, 10 * c, 2.5f}, {-c, -c, 0}), hit.t, hit.primID, 0, 0);
    EXPECT_NEAR(si.uv.x, 0.125, 1e-5);  // phi = 45 of 360 degrees
    // The half cylinder: the near wall at y = -2 is cut away, the far one at y = +2 is hit.
    ASSERT_TRUE(accel.Intersect(Ray({20, -5, 0}, {0, 1, 0}), Infinity, &hit));
    EXPECT_NEAR(hit.t, 7, 1e-5);
    EXPECT_NEAR(full.Area(), 2 * Pi * 2 * 4, 1e-3);
    EXPECT_NEAR(half.Area(), Pi * 2 * 2, 1e-3);
    double meanZ = 0, meanPhi = 0;
    const int n = 4096;
    for (int i = 0; i < n; ++i) {
        ShapeSample s = half.SampleArea(0.5f, Point2f((i + 0.5f) / n, float((i * 37) % n + 0.5f) / n));
        const float x = s.p.x - 20, y = s.p.y;
        ASSERT_NEAR(x * x + y * y, 4, 1e-4);
        ASSERT_GE(y, -1e-5f);
        ASSERT_GE(s.p.z, -1 - 1e-5f);
        ASSERT_LE(s.p.z, 1 + 1e-5f);
        EXPECT_NEAR(s.pdf, 1 / half.Area(), 1e-6);
        meanZ += s.p.z / n;
        meanPhi += std::atan2(y, x) / n;
    }
    EXPECT_NEAR(meanZ, 0, 1e-3);
    EXPECT_NEAR(meanPhi, Pi / 2, 1e-3);
}

TEST(Instances, InstancedGeometryIsHitWhereTheInstanceTransformPutsIt) {
    auto desc = ParseSceneString(R"(WorldBegin
ObjectBegin "ball"
  Shape "sphere" "float radius" 1
ObjectEnd
AttributeBegin
  Translate 0 0 10
  ObjectInstance "ball"
AttributeEnd
AttributeBegin
  Translate 0 5 10
  Scale 2 2 2
  ObjectInstance "ball"
AttributeEnd
)", "inst.pbrt");
    RenderScene scene(desc, RenderOptions{});
    auto a = scene.Intersect(Ray({0, 0, 0}, {0, 0, 1}));
    ASSERT_TRUE(a);
    EXPECT_NEAR(a->p.z, 9, 1e-4);
    EXPECT_NEAR(a->n.z, -1, 1e-4);
    auto b = scene.Intersect(Ray({0, 5, 0}, {0, 0, 1}));
    ASSERT_TRUE(b);
    EXPECT_NEAR(b->p.z, 8, 1e-4);
    EXPECT_FALSE(scene.Intersect(Ray({0, 2.5f, 0}, {0, 0, 1})));
}

// pbrt-v4 accepts singular transformations: a mesh flattened by "Scale 1 0 1" is a flat sheet
// whose vertex normals come out as the sheet's normal (the cofactor transform); an instance
// placed by a singular transform is invisible; only a camera must be invertible.
TEST(Transforms, SingularMatricesAreAcceptedAsPbrtV4AcceptsThem) {
    test::CaptureDiagnostics diagnostics;
    auto desc = ParseSceneString(R"(WorldBegin
ObjectBegin "ball"
  Shape "sphere" "float radius" 1
ObjectEnd
AttributeBegin
  Translate 0 0 10
  Scale 1 0 1
  Shape "trianglemesh" "point3 P" [-1 -1 -1  1 -1 -1  1 1 1  -1 1 1] "integer indices" [0 1 2 0 2 3]
    "normal N" [0 -0.7071 0.7071  0 -0.7071 0.7071  0 -0.7071 0.7071  0 -0.7071 0.7071]
AttributeEnd
AttributeBegin
  Translate 0 5 10
  Scale 0 0 0
  ObjectInstance "ball"
AttributeEnd
)", "sing.pbrt");
    RenderScene scene(desc, RenderOptions{});
    // The sheet: y = 0, z in [9, 11] — after flattening the quad spans x in [-1, 1], z in [9, 11].
    auto a = scene.Intersect(Ray({0.2f, 3, 10.3f}, {0, -1, 0}));
    ASSERT_TRUE(a);
    EXPECT_NEAR(a->p.y, 0, 1e-5);
    EXPECT_NEAR(std::abs(a->ns.y), 1, 1e-5);  // the flattened normals: along the sheet's normal
    EXPECT_TRUE(IsFinite(a->ns));
    EXPECT_FALSE(scene.Intersect(Ray({0, 5, 0}, {0, 0, 1})));
    bool warned = false;
    for (const auto &l : diagnostics.lines) warned |= l.find("sing.pbrt:14:3: ObjectInstance \"ball\": singular") != std::string::npos;
    EXPECT_TRUE(warned) << (diagnostics.lines.empty() ? "" : diagnostics.lines[0]);
    auto e = test::ErrorsOf([] {
        RenderScene s(ParseSceneString("Scale 1 1 0\nCamera \"perspective\"\nWorldBegin\n", "cam.pbrt"), RenderOptions{});
    });
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0], "cam.pbrt:2:1: the camera's transformation (the CTM at \"Camera\") is singular");
}

// Alpha cut-outs (pbrt-v4's "alpha" on shapes): alpha 0 removes a shape for every ray, a
// checkerboard alpha texture removes half a quad (the ray passes on to what lies behind), a
// sphere cut by a texture is hit on its far side, and a constant alpha a lets through a
// fraction 1 - a of the rays, the same ray always deciding the same way.
TEST(AlphaCutouts, TexturesAndConstantsRemoveHitsForBothRayKinds) {
    test::CaptureDiagnostics quiet;
    auto desc = ParseSceneString(R"(WorldBegin
Texture "checks" "float" "checkerboard" "float uscale" 2 "float vscale" 2 "float tex1" 1 "float tex2" 0
AttributeBegin
  Translate 0 0 5
  Shape "trianglemesh" "point3 P" [-1 -1 0 1 -1 0 1 1 0 -1 1 0] "point2 uv" [0 0 1 0 1 1 0 1]
    "integer indices" [0 1 2 0 2 3] "texture alpha" "checks"
AttributeEnd
AttributeBegin
  Translate 0 0 8
  Shape "trianglemesh" "point3 P" [-9 -9 0 9 -9 0 9 9 0 -9 9 0] "integer indices" [0 1 2 0 2 3] "float alpha" 0
AttributeEnd
AttributeBegin
  Translate 0 0 12
  Shape "trianglemesh" "point3 P" [-9 -9 0 9 -9 0 9 9 0 -9 9 0] "integer indices" [0 1 2 0 2 3]
AttributeEnd
AttributeBegin
  Translate 5 0 5
  Shape "sphere" "float radius" 1 "texture alpha" "checks"
AttributeEnd
AttributeBegin
  Translate -5 0 5
  Shape "trianglemesh" "point3 P" [-1 -1 0 1 -1 0 1 1 0 -1 1 0] "integer indices" [0 1 2 0 2 3] "float alpha" 0.25
AttributeEnd
)", "alpha.pbrt");
    RenderScene scene(desc, RenderOptions{});
    // Quad at z = 5: uv (0.25, 0.25) is a tex1 check (alpha 1), (0.75, 0.25) a tex2 one (alpha 0).
    auto kept = scene.Intersect(Ray({-0.5f, -0.5f, 0}, {0, 0, 1}));
    ASSERT_TRUE(kept);
    EXPECT_NEAR(kept->p.z, 5, 1e-4);
    auto cut = scene.Intersect(Ray({0.5f, -0.5f, 0}, {0, 0, 1}));
    ASSERT_TRUE(cut);
    EXPECT_NEAR(cut->p.z, 12, 1e-4);  // through the cut check and the alpha-0 plane at z = 8
    EXPECT_TRUE(scene.Occluded(Ray({-0.5f, -0.5f, 0}, {0, 0, 6}), 1));
    EXPECT_FALSE(scene.Occluded(Ray({0.5f, -0.5f, 0}, {0, 0, 10}), 1));
    // The sphere at (5, 0, 5) seen from z = 0: the checks cut parts of its near hemisphere.
    int nearHits = 0, farHits = 0;
    for (int i = 0; i < 64; ++i) {
        float x = 5 - 0.6f + 1.2f * (i % 8) / 7, y = -0.6f + 1.2f * (i / 8) / 7;
        auto h = scene.Intersect(Ray({x, y, 0}, {0, 0, 1}));
        ASSERT_TRUE(h);
        if (h->p.z < 5) ++nearHits;
        else if (h->p.z < 7) ++farHits;
    }
    EXPECT_GT(nearHits, 8);
    EXPECT_GT(farHits, 8);  // cut on the near side, hit on the far side
    // Constant alpha 0.25 at z = 5 around x = -5: about a quarter of 4000 shadow rays are blocked.
    int blocked = 0;
    RNG rng(3);
    for (int i = 0; i < 4000; ++i) {
        Point3f o(-5.5f + rng.Uniform(), -0.5f + rng.Uniform(), 0);
        Ray r(o, Vector3f(0, 0, 6));
        bool a = scene.Occluded(r, 1);
        ASSERT_EQ(a, scene.Occluded(r, 1));  // the same ray decides the same way
        blocked += a;
    }
    EXPECT_NEAR(blocked / 4000.0, 0.25, 0.03);
}

// Curves (pbrt-v4's "curve" through Embree's curve primitives): a straight Bézier along x at
// z = 5 is hit where its ray-facing ribbon is, v runs across the width and u along the curve,
// widths taper linearly, B-splines and quadratics convert to the same geometry, a ribbon
// follows its normals, and bad control-point counts are errors at "P".
TEST(Curves, FlatCylinderAndRibbonIntersections) {
    test::CaptureDiagnostics quiet;
    auto desc = ParseSceneString(R"(WorldBegin
Shape "curve" "point3 P" [-1 0 5  -0.3333 0 5  0.3333 0 5  1 0 5] "float width0" 0.2 "float width1" 0.1
AttributeBegin
  Translate 0 2 0
  Shape "curve" "point3 P" [-1.6667 0 5  -1 0 5  0 0 5  1 0 5  1.6667 0 5] "string basis" "bspline" "float width" 0.2
AttributeEnd
AttributeBegin
  Translate 0 -2 0
  Shape "curve" "point3 P" [-1 0 5  0 0 5  1 0 5] "integer degree" 2 "float width" 0.2 "string type" "cylinder"
AttributeEnd
AttributeBegin
  Translate 0 4 0
  Shape "curve" "point3 P" [-1 0 5  -0.3333 0 5  0.3333 0 5  1 0 5] "float width" 0.2 "string type" "ribbon"
    "normal N" [0 1 0  0 1 0]
AttributeEnd
)", "curves.pbrt");
    RenderScene scene(desc, RenderOptions{});
    auto hit = scene.Intersect(Ray({0.5f, 0.02f, 0}, {0, 0, 1}));
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->p.z, 5, 1e-3);
    EXPECT_NEAR(hit->uv.x, 0.75f, 2e-3);
    const float w = 0.2f + (0.1f - 0.2f) * 0.75f;  // the taper at u = 0.75
    EXPECT_NEAR(std::abs(hit->uv.y - 0.5f), 0.02f / w, 2e-3);
    EXPECT_NEAR(hit->n.z, -1, 1e-3);  // facing the ray
    EXPECT_FALSE(scene.Intersect(Ray({0.5f, 0.5f * w + 0.01f, 0}, {0, 0, 1})));
    EXPECT_TRUE(scene.Intersect(Ray({0.5f, 0.5f * w - 0.01f, 0}, {0, 0, 1})));
    EXPECT_TRUE(scene.Intersect(Ray({-0.9f, 0.095f, 0}, {0, 0, 1})));  // near the wide end
    // The B-spline's control polygon gives the Bézier from -1 to 1: hit at x = 0.9, not at 1.1.
    EXPECT_TRUE(scene.Intersect(Ray({0.9f, 2, 0}, {0, 0, 1})));
    EXPECT_FALSE(scene.Intersect(Ray({1.1f, 2, 0}, {0, 0, 1})));
    // The quadratic "cylinder": its shading normal leans across the width, the geometric one faces the ray.
    auto cyl = scene.Intersect(Ray({0.2f, -2 + 0.08f, 0}, {0, 0, 1}));
    ASSERT_TRUE(cyl);
    EXPECT_NEAR(cyl->n.z, -1, 1e-3);
    EXPECT_GT(std::abs(cyl->ns.y), 0.7f);
    // The ribbon lies in the plane z = 5 with normal +y... edge-on to rays along z, hit from above.
    EXPECT_FALSE(scene.Intersect(Ray({0.3f, 4.05f, 0}, {0, 0, 1})));
    auto top = scene.Intersect(Ray({0.3f, 6, 5.05f}, {0, -1, 0}));
    ASSERT_TRUE(top);
    EXPECT_NEAR(top->p.y, 4, 1e-3);
    EXPECT_NEAR(std::abs(top->n.y), 1, 1e-3);
    // Area: length times the mean width (a straight segment of length 2 tapering from 0.2 to 0.1),
    // scaled with the transform (Scale 2 2 2: lengths and widths double).
    NamedTextures none;
    auto area = [&](const std::string &text) {
        auto d = ParseSceneString(text, "area.pbrt");
        return bendrt::CreateShapes(d.shapes.at(0), ".", none).at(0).shape->Area();
    };
    const std::string straight = "Shape \"curve\" \"point3 P\" [-1 0 0  -0.3333 0 0  0.3333 0 0  1 0 0] "
                                 "\"float width0\" 0.2 \"float width1\" 0.1\n";
    EXPECT_NEAR(area("WorldBegin\n" + straight), 2 * 0.15, 1e-3);
    EXPECT_NEAR(area("WorldBegin\nScale 2 2 2\n" + straight), 4 * 2 * 0.15, 4e-3);
    // Errors.
    auto errors = [](const std::string &shape) {
        return test::ErrorsOf([&] { RenderScene s(ParseSceneString("WorldBegin\n" + shape + "\n", "c.pbrt"), RenderOptions{}); });
    };
    auto e = errors("Shape \"curve\" \"point3 P\" [0 0 0 1 0 0 2 0 0 3 0 0 4 0 0]");
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0], "c.pbrt:2:15: curve: 5 control points; a degree-3 Bézier curve needs 4 + n × 3");
    e = errors("Shape \"curve\" \"point3 P\" [0 0 0 1 0 0 2 0 0 3 0 0] \"string type\" \"ribbon\"");
    ASSERT_EQ(e.size(), 1u);
    EXPECT_NE(e[0].find("a ribbon needs 2 normals"), std::string::npos) << e[0];
    e = errors("AttributeBegin\nAreaLightSource \"diffuse\"\nShape \"curve\" \"point3 P\" [0 0 0 1 0 0 2 0 0 3 0 0]\nAttributeEnd");
    ASSERT_EQ(e.size(), 1u);
    EXPECT_NE(e[0].find("a curve cannot be an area light"), std::string::npos) << e[0];
}

// Loop subdivision (pbrt-v4's "loopsubdiv"): 4^levels triangles; the limit position of a
// control vertex does not depend on how many levels precede the push to the limit (the even-
// vertex rule and the limit mask agree); affine maps commute with subdivision; a planar control
// mesh stays planar; boundary vertices follow the B-spline rule.
TEST(LoopSubdivision, LimitPointsAreIndependentOfTheLevelAndAffineInvariant) {
    // An octahedron (valence 4 everywhere) and, open, its upper half (a boundary).
    const std::vector<Point3f> P = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const std::vector<int> closed = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
    const std::vector<int> open(closed.begin(), closed.begin() + 12);
    for (const auto *idx : {&closed, &open}) {
        MeshData l0 = LoopSubdivide(0, *idx, P);
        for (int levels : {1, 2, 3}) {
            MeshData m = LoopSubdivide(levels, *idx, P);
            ASSERT_EQ(m.indices.size(), idx->size() << (2 * levels));
            // Control vertices keep their indices through subdivision.
            for (size_t v = 0; v < P.size(); ++v) {
                bool used = std::find(idx->begin(), idx->end(), int(v)) != idx->end();
                if (!used) continue;
                EXPECT_NEAR(Length(m.p[v] - l0.p[v]), 0, 1e-5) << "vertex " << v << " levels " << levels;
            }
        }
    }
    // The octahedron's apex: valence 4, gamma = 1/8: (1 - 4/8) (0,0,1) + 1/8 (sum of 4 equator points = 0).
    EXPECT_NEAR(LoopSubdivide(2, closed, P).p[4].z, 0.5f, 1e-5);
    // Affine invariance.
    Transform x = Translate(Vector3f(1, 2, 3)) * Rotate(30, Vector3f(1, 1, 0)) * Scale(2, 1, 0.5f);
    std::vector<Point3f> Px;
    for (const auto &q : P) Px.push_back(x.ApplyPoint(q));
    MeshData a = LoopSubdivide(2, closed, Px), b = LoopSubdivide(2, closed, P);
    for (size_t v = 0; v < a.p.size(); ++v) EXPECT_NEAR(Length(a.p[v] - x.ApplyPoint(b.p[v])), 0, 1e-4);
    // A planar open mesh stays planar, normals along z.
    MeshData flat = LoopSubdivide(3, {0, 1, 2, 0, 2, 3}, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
    for (size_t v = 0; v < flat.p.size(); ++v) {
        EXPECT_NEAR(flat.p[v].z, 0, 1e-7);
        EXPECT_NEAR(flat.n[v].z, 1, 1e-5);
    }
    // A boundary corner's limit: the cubic B-spline's, 4/6 of it and 1/6 of each boundary neighbour.
    MeshData l0 = LoopSubdivide(0, {0, 1, 2, 0, 2, 3}, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
    EXPECT_NEAR(l0.p[0].x, 1 / 6.f, 1e-6);
    EXPECT_NEAR(l0.p[0].y, 1 / 6.f, 1e-6);
    // Through the scene file.
    test::CaptureDiagnostics quiet;
    auto desc = ParseSceneString("WorldBegin\nShape \"loopsubdiv\" \"integer levels\" 2 \"point3 P\" [1 0 0 -1 0 0 0 1 0 0 -1 0 0 0 1 0 0 -1] "
                                 "\"integer indices\" [0 2 4 2 1 4 1 3 4 3 0 4 2 0 5 1 2 5 3 1 5 0 3 5]\n",
                                 "loop.pbrt");
    RenderScene scene(desc, RenderOptions{});
    auto hit = scene.Intersect(Ray({0, 0, 5}, {0, 0, -1}));
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->p.z, 0.5f, 1e-4);
    EXPECT_NEAR(hit->ns.z, 1, 1e-3);
    auto e = test::ErrorsOf([] {
        RenderScene s(ParseSceneString("WorldBegin\nShape \"loopsubdiv\" \"point3 P\" [0 0 0 1 0 0 0 1 0] \"integer indices\" [0 1 3]\n",
                                       "bad.pbrt"),
                      RenderOptions{});
    });
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0], "bad.pbrt:2:1: loopsubdiv: vertex index 3 out of range (3 vertices)");
}

}  // namespace
}  // namespace bendrt
