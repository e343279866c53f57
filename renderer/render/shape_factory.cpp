#include "renderer/render/shape_factory.h"

#include "core/file_path.h"
#include "renderer/shapes/curves.h"
#include "renderer/shapes/cylinder.h"
#include "renderer/shapes/gltf_reader.h"
#include "renderer/shapes/loop_subdivision.h"
#include "renderer/shapes/mesh_displacement.h"
#include "renderer/shapes/ply_reader.h"
#include "renderer/shapes/disk.h"
#include "renderer/shapes/sphere.h"
#include "renderer/shapes/triangle_mesh.h"

namespace bendrt {

namespace {

std::unique_ptr<Shape> MakeMesh(const ShapeEntity &e, MeshData data, const Transform &xf) {
    try {
        return std::make_unique<TriangleMesh>(xf, e.reverseOrientation, std::move(data));
    } catch (const std::invalid_argument &err) {
        throw UserError(e.loc, e.type + ": " + err.what());
    }
}

// pbrt's bilinear patches (vertex order p00 p10 p01 p11): two triangles when planar,
// otherwise a 16x16 grid approximating the doubly ruled surface.
MeshData BilinearToTriangles(const std::vector<Point3f> &P, const std::vector<int> &idx, const std::vector<Point2f> &uv,
                             const std::vector<Normal3f> &N) {
    MeshData m;
    for (size_t q = 0; q + 3 < idx.size(); q += 4) {
        Point3f p[4];
        Point2f t[4] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
        Normal3f n[4];
        for (int k = 0; k < 4; ++k) {
            p[k] = P.at(idx[q + k]);
            if (!uv.empty()) t[k] = uv.at(idx[q + k]);
            if (!N.empty()) n[k] = N.at(idx[q + k]);
        }
        Normal3f pn = Cross(p[1] - p[0], p[2] - p[0]);
        bool planar = std::abs(Dot(p[3] - p[0], Normalize(pn))) < 1e-6f * (Length(p[1] - p[0]) + Length(p[2] - p[0]));
        int g = planar ? 1 : 16;
        int base = int(m.p.size());
        for (int j = 0; j <= g; ++j)
            for (int i = 0; i <= g; ++i) {
                float u = float(i) / g, v = float(j) / g;
                auto bl = [&](auto a, auto b, auto c, auto d) {
                    return a * ((1 - u) * (1 - v)) + b * (u * (1 - v)) + c * ((1 - u) * v) + d * (u * v);
                };
                m.p.push_back(bl(p[0], p[1], p[2], p[3]));
                m.uv.push_back(bl(t[0], t[1], t[2], t[3]));
                if (!N.empty()) m.n.push_back(bl(n[0], n[1], n[2], n[3]));
            }
        for (int j = 0; j < g; ++j)
            for (int i = 0; i < g; ++i) {
                int a = base + j * (g + 1) + i, b = a + 1, c = a + (g + 1), d = c + 1;
                m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
            }
    }
    return m;
}
using Created = std::vector<CreatedShape>;

// pbrt-v4's "texture displacement" with "edgelength" on a mesh: refined and displaced at load.
MeshData Displaced(const ShapeEntity &e, MeshData m, const NamedTextures &textures) {
    const auto &p = e.params;
    if (!p.Find("displacement")) return m;
    std::shared_ptr<const Texture> d = GetFloatTexture(p, "displacement", std::nullopt, textures);
    const float edgeLength = p.GetOneFloat("edgelength", 1);
    try {
        return DisplaceMesh(std::move(m), e.renderFromObject, edgeLength, [&](const Point3f &pos, const Normal3f &n, const Point2f &uv) {
            return d->EvaluateFloat(TextureEvalContext{pos, uv, n});
        });
    } catch (const std::invalid_argument &err) {
        throw UserError(e.loc, e.type + ": " + err.what());
    }
}

const char kTriangleMeshDoc[] = R"(### shape `trianglemesh`

Triangles given inline, as pbrt-v4.

| parameter | type | default | meaning |
|---|---|---|---|
| `P` | point3[] | — (required) | vertex positions |
| `indices` | integer[] | 0 1 2 for exactly 3 vertices | three per triangle |
| `N` | normal[] | — | per-vertex shading normals |
| `uv` | point2[] | — | per-vertex texture coordinates |
| `S` | vector3[] | — | per-vertex tangents (the shading frame's x axis) |
| `faceIndices` | integer[] | — | accepted with a warning (only Ptex uses them) |
| `displacement` | float texture | — | pbrt-v4's displacement: the mesh is refined until every edge is shorter than `edgelength` (render space), each vertex moved along its normal by the texture at its uv (uvs required), and the normals recomputed |
| `edgelength` | float | 1 | with `displacement` |
)";

const char kPlyMeshDoc[] = R"(### shape `plymesh`

A PLY file (ASCII or binary; triangles and quads; `x y z`, optional `nx ny nz`, `u v`/`s t`).

| parameter | type | default | meaning |
|---|---|---|---|
| `filename` | string | — (required) | the PLY file, relative to the scene |
| `displacement`, `edgelength` | float texture, float | —, 1 | as for `trianglemesh` |
)";

const char kSphereDoc[] = R"(### shape `sphere`

An exact sphere (Embree user geometry) about the object-space origin, optionally cut by z and φ.

| parameter | type | default | meaning |
|---|---|---|---|
| `radius` | float | 1 | radius |
| `zmin`, `zmax` | float | −radius, radius | z range kept |
| `phimax` | float | 360 | azimuth range kept (degrees) |
)";

const char kDiskDoc[] = R"(### shape `disk`

An exact disk or annulus in the plane z = `height`, facing +z.

| parameter | type | default | meaning |
|---|---|---|---|
| `radius` | float | 1 | outer radius |
| `innerradius` | float | 0 | inner radius (an annulus when > 0) |
| `height` | float | 0 | z of the plane |
| `phimax` | float | 360 | azimuth range kept (degrees) |
)";

const char kCylinderDoc[] = R"(### shape `cylinder`

pbrt-v4's cylinder about the object-space z axis, exact (Embree user geometry), open at both
ends, its normals pointing away from the axis; uv = (φ/φmax, (z − zmin)/(zmax − zmin)).

| parameter | type | default | meaning |
|---|---|---|---|
| `radius` | float | 1 | radius |
| `zmin`, `zmax` | float | −1, 1 | z range |
| `phimax` | float | 360 | azimuth range kept (degrees) |
)";

const char kCurvesDoc[] = R"(### shape `curve`

pbrt-v4's curves (hair, fur, grass): cubic Bézier segments intersected by Embree's curve
primitives. `flat` and `cylinder` face the ray (a `cylinder`'s shading normal sweeps across its
width as pbrt-v4 fakes a round fibre); `ribbon` follows the normals given at the segment ends.
uv = (u along the whole curve, v across it from 0 to 1): the `hair` material reads v. Widths are
in object units (scaled by the transform's mean scale). Curves cannot be area lights.

| parameter | type | default | meaning |
|---|---|---|---|
| `P` | point3[] | — (required) | control points: bezier degree d, 1 + n·d of them; bspline, at least d + 1 |
| `basis` | string | `bezier` | `bezier` or `bspline` |
| `degree` | integer | 3 | 2 or 3 |
| `type` | string | `flat` | `flat`, `cylinder` or `ribbon` |
| `width` | float | 1 | sets `width0` and `width1` |
| `width0`, `width1` | float | `width` | full width at the curve's two ends (linear in between) |
| `N` | normal[] | — | `ribbon` only: one normal per segment end (segments + 1) |
| `splitdepth` | integer | 3 | pbrt-v4's own refinement depth; Embree needs none (accepted) |
)";

const char kLoopSubdivDoc[] = R"(### shape `loopsubdiv`

pbrt-v4's Loop subdivision surface: the control mesh split `levels` times (Warren's weights;
boundaries follow the cubic B-spline of the boundary polygon, no creases), every vertex moved to
its limit position, then rendered as a triangle mesh with area-weighted vertex normals.

| parameter | type | default | meaning |
|---|---|---|---|
| `P` | point3[] | — (required) | control vertices |
| `indices` | integer[] | — (required) | three per control triangle |
| `levels` | integer | 3 | subdivision rounds, 0 to 8 (each multiplies the triangles by 4) |
)";

const char kBilinearMeshDoc[] = R"(### shape `bilinearmesh`

pbrt-v4's bilinear patches (vertex order p00 p10 p01 p11): two triangles when planar, otherwise a
16×16 grid approximating the doubly ruled surface.

| parameter | type | default | meaning |
|---|---|---|---|
| `P` | point3[] | — (required) | vertex positions |
| `indices` | integer[] | 0 1 2 3 for exactly 4 vertices | four per patch |
| `uv` | point2[] | — | per-vertex texture coordinates |
| `N` | normal[] | — | per-vertex shading normals |
)";

const char kGltfDoc[] = R"(### shape `gltf`

Every triangle primitive of a glTF 2.0 file's default scene (`.gltf` + buffers, or `.glb`),
with node transforms, normals, uvs and tangents, read by tinygltf after a type check of the JSON
against the glTF schema. The primitives take the **current material** — so a measured or edited
material can go on a glTF mesh; with `usematerials` each primitive gets instead a `diffuse`
material of its `baseColorFactor` (textures and the rest of PBR metallic-roughness are not read).
Malformed files are one-line errors naming the file.

| parameter | type | default | meaning |
|---|---|---|---|
| `filename` | string | — (required) | the glTF file, relative to the scene |
| `usematerials` | bool | false | use the file's base colours instead of the current material |
)";

Created CreateTriangleMesh(const ShapeEntity &e, const std::string &, const NamedTextures &textures) {
    const auto &p = e.params;
    MeshData m;
    m.p = p.GetPoint3fArray("P");
    m.indices = p.GetIntArray("indices");
    if (m.indices.empty() && m.p.size() == 3) m.indices = {0, 1, 2};
    if (m.indices.empty()) throw UserError(e.loc, "trianglemesh: vertex indices \"indices\" must be provided");
    m.n = p.GetNormal3fArray("N");
    m.uv = p.GetPoint2fArray("uv");
    m.s = p.GetVector3fArray("S");
    p.Ignore("faceIndices", "per-face indices only select Ptex faces, and bendrt has no Ptex textures");
    Created out;
    out.push_back({MakeMesh(e, Displaced(e, std::move(m), textures), e.renderFromObject), std::nullopt});
    return out;
}

Created CreatePlyMesh(const ShapeEntity &e, const std::string &searchDir, const NamedTextures &textures) {
    std::string filename = e.params.GetOneString("filename", "");
    if (filename.empty()) throw UserError(e.loc, "plymesh: \"filename\" must be provided");
    MeshData m;
    try {
        m = ReadPlyMesh(ResolveFilePath(searchDir, filename));
    } catch (const UserError &err) {
        throw err.At(e.loc);
    }
    Created out;
    out.push_back({MakeMesh(e, Displaced(e, std::move(m), textures), e.renderFromObject), std::nullopt});
    return out;
}

Created CreateSphere(const ShapeEntity &e, const std::string &, const NamedTextures &) {
    const auto &p = e.params;
    float r = p.GetOneFloat("radius", 1);
    if (!(r > 0)) throw UserError(p.Find("radius") ? p.Find("radius")->loc : e.loc, "\"radius\": must be positive");
    float zmin = p.GetOneFloat("zmin", -r), zmax = p.GetOneFloat("zmax", r), phimax = p.GetOneFloat("phimax", 360);
    Created out;
    out.push_back({std::make_unique<Sphere>(e.renderFromObject, e.reverseOrientation, r, zmin, zmax, phimax), std::nullopt});
    return out;
}

Created CreateDisk(const ShapeEntity &e, const std::string &, const NamedTextures &) {
    const auto &p = e.params;
    float r = p.GetOneFloat("radius", 1), ri = p.GetOneFloat("innerradius", 0);
    if (!(r > 0) || ri < 0 || ri >= r) throw UserError(e.loc, "disk: need 0 <= innerradius < radius");
    Created out;
    out.push_back({std::make_unique<Disk>(e.renderFromObject, e.reverseOrientation, p.GetOneFloat("height", 0), r, ri,
                                          p.GetOneFloat("phimax", 360)),
                   std::nullopt});
    return out;
}

Created CreateCylinder(const ShapeEntity &e, const std::string &, const NamedTextures &) {
    const auto &p = e.params;
    float r = p.GetOneFloat("radius", 1);
    if (!(r > 0)) throw UserError(p.Find("radius") ? p.Find("radius")->loc : e.loc, "\"radius\": must be positive");
    float zmin = p.GetOneFloat("zmin", -1), zmax = p.GetOneFloat("zmax", 1);
    if (!(zmin != zmax)) throw UserError(e.loc, "cylinder: \"zmin\" and \"zmax\" must differ");
    Created out;
    out.push_back({std::make_unique<Cylinder>(e.renderFromObject, e.reverseOrientation, r, zmin, zmax,
                                              p.GetOneFloat("phimax", 360)),
                   std::nullopt});
    return out;
}

Created CreateBilinearMesh(const ShapeEntity &e, const std::string &, const NamedTextures &) {
    const auto &p = e.params;
    auto P = p.GetPoint3fArray("P");
    auto idx = p.GetIntArray("indices");
    if (idx.empty() && P.size() == 4) idx = {0, 1, 2, 3};
    if (idx.empty() || idx.size() % 4) throw UserError(e.loc, "bilinearmesh: \"indices\" must hold 4 per patch");
    for (int i : idx)
        if (i < 0 || size_t(i) >= P.size())
            throw UserError(e.loc, "bilinearmesh: vertex index " + std::to_string(i) + " out of range");
    auto uv = p.GetPoint2fArray("uv");
    auto N = p.GetNormal3fArray("N");
    if ((!uv.empty() && uv.size() != P.size()) || (!N.empty() && N.size() != P.size()))
        throw UserError(e.loc, "bilinearmesh: \"uv\"/\"N\" need one value per vertex");
    Created out;
    out.push_back({MakeMesh(e, BilinearToTriangles(P, idx, uv, N), e.renderFromObject), std::nullopt});
    return out;
}

Created CreateGltf(const ShapeEntity &e, const std::string &searchDir, const NamedTextures &) {
    const auto &p = e.params;
    std::string filename = p.GetOneString("filename", "");
    if (filename.empty()) throw UserError(e.loc, "gltf: \"filename\" must be provided");
    const bool useMaterials = p.GetOneBool("usematerials", false);
    std::vector<GltfPrimitive> prims;
    try {
        prims = ReadGltf(ResolveFilePath(searchDir, filename));
    } catch (const UserError &err) {
        throw err.At(e.loc);
    }
    Created out;
    for (auto &g : prims)
        out.push_back({MakeMesh(e, std::move(g.mesh), e.renderFromObject * g.sceneFromNode),
                       useMaterials ? std::optional<RGB>(g.baseColor) : std::nullopt});
    return out;
}

Created CreateCurves(const ShapeEntity &e, const std::string &, const NamedTextures &) {
    const auto &p = e.params;
    auto at = [&](const char *name) { return p.Find(name) ? p.Find(name)->loc : e.loc; };
    if (e.areaLight >= 0) throw UserError(e.loc, "a curve cannot be an area light (as in pbrt-v4)");
    const int degree = p.GetOneInt("degree", 3);
    if (degree != 2 && degree != 3) throw UserError(at("degree"), "\"degree\": curves have degree 2 or 3");
    const std::string basis = p.GetOneString("basis", "bezier");
    if (basis != "bezier" && basis != "bspline")
        throw UserError(at("basis"), "\"" + basis + "\": curve basis unknown (bezier, bspline)");
    const bool bspline = basis == "bspline";
    std::vector<Point3f> cp = p.GetPoint3fArray("P");
    int nSegments;
    if (!bspline) {
        if (cp.size() < size_t(degree + 1) || (cp.size() - 1 - size_t(degree)) % size_t(degree) != 0)
            throw UserError(at("P"), "curve: " + std::to_string(cp.size()) + " control points; a degree-" +
                                         std::to_string(degree) + " Bézier curve needs " + std::to_string(degree + 1) +
                                         " + n × " + std::to_string(degree));
        nSegments = int((cp.size() - 1) / size_t(degree));
    } else {
        if (cp.size() < size_t(degree + 1))
            throw UserError(at("P"), "curve: a degree-" + std::to_string(degree) + " B-spline needs at least " +
                                         std::to_string(degree + 1) + " control points");
        nSegments = int(cp.size()) - degree;
    }
    const std::string typeName = p.GetOneString("type", "flat");
    CurveType type = typeName == "flat" ? CurveType::Flat : typeName == "cylinder" ? CurveType::Cylinder : CurveType::Ribbon;
    if (typeName != "flat" && typeName != "cylinder" && typeName != "ribbon")
        throw UserError(at("type"), "\"" + typeName + "\": curve type unknown (flat, cylinder, ribbon)");
    const float width = p.GetOneFloat("width", 1);
    const float width0 = p.GetOneFloat("width0", width), width1 = p.GetOneFloat("width1", width);
    if (!(width0 >= 0 && width1 >= 0 && width0 + width1 > 0))
        throw UserError(at("width"), "curve: widths must not be negative, and not both zero");
    std::vector<Normal3f> normals = p.GetNormal3fArray("N");
    if (type == CurveType::Ribbon && normals.size() != size_t(nSegments + 1))
        throw UserError(at("N"), "curve: a ribbon needs " + std::to_string(nSegments + 1) +
                                     " normals \"N\" (one per segment end), got " + std::to_string(normals.size()));
    if (type != CurveType::Ribbon && !normals.empty()) {
        Warning(&p.Find("N")->loc, "curve: \"N\" is only used by \"ribbon\" curves; ignored");
        normals.clear();
    }
    p.GetOneInt("splitdepth", 3);  // pbrt-v4's own subdivision; Embree's intersector needs none
    const Transform &x = e.renderFromObject;
    const auto &m = x.Matrix().m;
    const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                       m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    const float scale = float(std::cbrt(std::abs(det)));
    std::vector<CurveSegment> segments;
    for (int i = 0; i < nSegments; ++i) {
        CurveSegment seg;
        auto bez = CubicBezierSegment(cp, degree, bspline, i);
        for (int k = 0; k < 4; ++k) seg.cp[size_t(k)] = x.ApplyPoint(bez[size_t(k)]);
        seg.u0 = float(i) / nSegments;
        seg.u1 = float(i + 1) / nSegments;
        seg.width0 = scale * Lerp(seg.u0, width0, width1);
        seg.width1 = scale * Lerp(seg.u1, width0, width1);
        if (type == CurveType::Ribbon) {
            seg.n0 = Normalize(x.ApplyNormal(normals[size_t(i)]));
            seg.n1 = Normalize(x.ApplyNormal(normals[size_t(i + 1)]));
        }
        segments.push_back(seg);
    }
    Created out;
    out.push_back({std::make_unique<Curves>(type, std::move(segments)), std::nullopt});
    return out;
}

Created CreateLoopSubdiv(const ShapeEntity &e, const std::string &, const NamedTextures &) {
    const auto &p = e.params;
    const int levels = p.GetOneInt("levels", 3);
    if (levels < 0 || levels > 8)
        throw UserError(p.Find("levels")->loc, "\"levels\": must lie in [0, 8] (each level quadruples the triangles)");
    MeshData m;
    try {
        m = LoopSubdivide(levels, p.GetIntArray("indices"), p.GetPoint3fArray("P"));
    } catch (const std::invalid_argument &err) {
        throw UserError(e.loc, std::string("loopsubdiv: ") + err.what());
    }
    Created out;
    out.push_back({MakeMesh(e, std::move(m), e.renderFromObject), std::nullopt});
    return out;
}

const ShapeType kShapes[] = {
    {"trianglemesh", CreateTriangleMesh, kTriangleMeshDoc},
    {"plymesh", CreatePlyMesh, kPlyMeshDoc},
    {"sphere", CreateSphere, kSphereDoc},
    {"disk", CreateDisk, kDiskDoc},
    {"cylinder", CreateCylinder, kCylinderDoc},
    {"curve", CreateCurves, kCurvesDoc},
    {"loopsubdiv", CreateLoopSubdiv, kLoopSubdivDoc},
    {"bilinearmesh", CreateBilinearMesh, kBilinearMeshDoc},
    {"gltf", CreateGltf, kGltfDoc},
};

}  // namespace

const Registry<ShapeType> &ShapeRegistry() {
    static const Registry<ShapeType> r(kShapes, "shape type");
    return r;
}

std::vector<CreatedShape> CreateShapes(const ShapeEntity &e, const std::string &searchDir,
                                       const NamedTextures &textures) {
    const ShapeType &t = ShapeRegistry().Get(e.type, e.loc);
    const auto &p = e.params;
    std::shared_ptr<const Texture> alpha;
    if (const ParsedParameter *a = p.Find("alpha")) {
        if (a->type == "float" && p.GetOneFloat("alpha", 1) >= 1) a->lookedUp = true;  // opaque: no test
        else alpha = GetFloatTexture(p, "alpha", std::nullopt, textures);
    }
    auto out = t.create(e, searchDir, textures);
    for (auto &c : out) c.shape->alpha = alpha;
    p.ReportUnused();
    return out;
}

}  // namespace bendrt
