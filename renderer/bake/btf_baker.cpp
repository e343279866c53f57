#include "renderer/bake/btf_baker.h"

#include "materials/btf/color_model11.h"

#include <tbb/parallel_for.h>

#include <fstream>

#include "materials/btf/dfmf_compress.h"
#include "materials/btf/dome1_sampling.h"
#include "materials/bxdfs/ashikhmin_shirley_bxdf.h"
#include "renderer/accel/embree_accel.h"
#include "core/error.h"
#include "core/file_path.h"
#include "core/rng.h"
#include "renderer/shapes/triangle_mesh.h"

namespace bendrt {

namespace {


// The tile as a mesh: vertices at texel corners (x, y) mm-scaled, z = H there, with the grid
// closed periodically (the last column/row repeats the first). Texel-centre rays then meet
// quad interiors, and the seams between the 3 x 3 copies lie on texel borders.
MeshData HeightFieldTile(const SvbrdfMaps &maps, int n, float mm) {
    MeshData m;
    int hPlane = maps.Stack().FindPlane("H");
    auto heightAt = [&](int x, int y) {
        // Bilinear lookup of the map's H at the BTF texel corner (sizes may differ).
        float sx = float(x) / n * maps.Width() - 0.5f, sy = float(y) / n * maps.Height() - 0.5f;
        int x0 = int(std::floor(sx)), y0 = int(std::floor(sy));
        float fx = sx - x0, fy = sy - y0;
        auto H = [&](int xx, int yy) {
            xx = ((xx % maps.Width()) + maps.Width()) % maps.Width();
            yy = ((yy % maps.Height()) + maps.Height()) % maps.Height();
            return maps.Stack().Plane(hPlane)[size_t(yy) * maps.Width() + xx];
        };
        return (1 - fx) * (1 - fy) * H(x0, y0) + fx * (1 - fy) * H(x0 + 1, y0) + (1 - fx) * fy * H(x0, y0 + 1) +
               fx * fy * H(x0 + 1, y0 + 1);
    };
    for (int y = 0; y <= n; ++y)
        for (int x = 0; x <= n; ++x) {
            m.p.emplace_back(x * mm, y * mm, heightAt(x % n, y % n));
            // As for every texture in the renderer, t = 0 is the image's bottom row: texel row y
            // (increasing with the mesh's y) sits at t = 1 - y / n.
            m.uv.emplace_back(float(x) / n, 1 - float(y) / n);
        }
    auto idx = [&](int x, int y) { return y * (n + 1) + x; };
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            // Counter-clockwise seen from +z: normals point up.
            m.indices.insert(m.indices.end(), {idx(x, y), idx(x + 1, y), idx(x + 1, y + 1)});
            m.indices.insert(m.indices.end(), {idx(x, y), idx(x + 1, y + 1), idx(x, y + 1)});
        }
    return m;
}

void WritePly(const std::string &path, const MeshData &m) {
    WriteAtomically(path, [&](const std::string &tmp) {
        std::ofstream out(tmp);
        out << "ply\nformat ascii 1.0\ncomment height-field tile baked by bendrt btf bake (mm)\n";
        out << "element vertex " << m.p.size() << "\nproperty float x\nproperty float y\nproperty float z\n"
            << "property float u\nproperty float v\nelement face " << m.indices.size() / 3
            << "\nproperty list uchar int vertex_indices\nend_header\n";
        for (size_t i = 0; i < m.p.size(); ++i)
            out << m.p[i].x << " " << m.p[i].y << " " << m.p[i].z << " " << m.uv[i].x << " " << m.uv[i].y << "\n";
        for (size_t i = 0; i < m.indices.size(); i += 3)
            out << "3 " << m.indices[i] << " " << m.indices[i + 1] << " " << m.indices[i + 2] << "\n";
        if (!out) throw UserError(path + ": cannot write mesh");
    });
}

Vector3f Direction(const BtfDirection &d) {
    return SphericalDirection(std::sin(d.theta), std::cos(d.theta), d.phi);
}

// The tile and its eight periodic neighbours in one watertight Embree scene, so that rays and
// shadow rays see the relief across the tile's borders.
struct TiledHeightField {
    TiledHeightField(const MeshData &tile, float period) : accel(true) {
        for (const auto &p : tile.p) {
            hMin = std::min(hMin, p.z);
            hMax = std::max(hMax, p.z);
        }
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                copies.push_back(std::make_unique<TriangleMesh>(Translate(Vector3f(dx * period, dy * period, 0)), false, tile));
                copies.back()->AddToEmbree(accel.Device(), accel.TopScene());
            }
        accel.Commit();
    }
    const TriangleMesh &Centre() const { return *copies[4]; }

    EmbreeAccel accel;
    std::vector<std::unique_ptr<TriangleMesh>> copies;
    float hMin = Infinity, hMax = -Infinity;
};

// Adds to acc[l] the radiance towards view wv of texel (x, y) under unit irradiance from each
// Dome 1 light l, over o.spp jittered rays; returns the number of rays traced.
uint64_t ShadeTexel(const TiledHeightField &scene, const SvbrdfMaps &maps, const std::vector<BtfDirection> &dirs,
                    const Vector3f &wv, int x, int y, float mm, int spp, RNG &rng, std::vector<RGB> &acc) {
    uint64_t rays = 0;
    for (int s = 0; s < spp; ++s) {
        float jx = spp == 1 ? 0.5f : rng.Uniform(), jy = spp == 1 ? 0.5f : rng.Uniform();
        // Start above the texel's reference-plane point and travel along -v.
        Point3f ref((x + jx) * mm, (y + jy) * mm, 0);
        float lift = (scene.hMax - scene.hMin + mm) / std::max(wv.z, 0.05f) + (scene.hMax > 0 ? scene.hMax / wv.z : 0);
        Ray ray(ref + wv * lift, -wv);
        RayHit hit;
        ++rays;
        if (!scene.accel.Intersect(ray, Infinity, &hit)) continue;
        // Every copy shares the tile's parameterisation: shade with the centre tile.
        SurfaceInteraction si = scene.Centre().Interaction(ray, hit.t, hit.primID, hit.u, hit.v);
        Point3f p = ray(hit.t);
        // The maps' row at the hit: undo the texture convention (row = 1 - t).
        Point2f st(si.uv.x - std::floor(si.uv.x), 1 - si.uv.y);
        st.y -= std::floor(st.y);
        AsParameters a = maps.Lookup(st);
        // The BTF stores RGB: the BxDF is evaluated in the RGB basis.
        AshikhminShirleyBxDF bxdf(FromRGB(a.Rd), FromRGB(a.Rs), a.nu, a.nv, a.specularWeight);
        Frame frame = Frame::FromNormalTangent(si.n, si.dpdu);
        Vector3f wo = frame.ToLocal(wv);
        for (size_t l = 0; l < dirs.size(); ++l) {
            const Vector3f wl = Direction(dirs[l]);
            float cosL = Dot(si.n, wl);
            if (cosL <= 0 || wo.z <= 0) continue;
            ++rays;
            Ray shadow(OffsetRayOrigin(p, si.n, wl), wl);
            if (scene.accel.Occluded(shadow, Infinity)) continue;
            // Unit irradiance from l: reflected radiance f cos(theta_local).
            acc[l] += ToRGB(bxdf.f(wo, frame.ToLocal(wl))) * cosL;
        }
    }
    return rays;
}

// The file: Dome 1 directions, colour model 11, and each channel's truncated SVD of its matrix
// (rows light x view pairs, columns texels), which is released once factorised.
void FactoriseBake(std::vector<float> (&A)[3], uint32_t rows, uint32_t cols, const std::vector<BtfDirection> &dirs,
                   int n, float mm, const BakeOptions &o, BakeResult &r) {
    BtfFile &b = r.btf;
    b.views = b.lights = dirs;
    b.width = b.height = uint32_t(n);
    b.colorModel = 11;
    b.meta.ppmm = 1 / mm;
    b.meta.cosineFlag = 1;
    b.meta.measurementSetup = "bendrt btf bake";
    b.meta.imageSensor = "synthetic (Embree)";
    b.meta.lightSource = "unit irradiance, Dome 1 directions";
    for (int c = 0; c < 3; ++c) {
        uint32_t k = std::min(o.components[c], std::min(rows, cols));
        auto f = FactoriseTruncatedSvd(A[c], rows, cols, k, o.scalarSize, 17 + c);
        r.relativeError[c] = f.relativeError;
        b.channels.push_back(std::move(f.factors));
        std::vector<float>().swap(A[c]);
    }
}

}  // namespace

BakeResult BakeBtf(const SvbrdfMaps &maps, const BakeOptions &o) {
    if (!maps.HasHeight()) throw UserError("btf bake: the SVBRDF has no \"H\" (height) channel");
    if (!(maps.MmPerTexel() > 0)) throw UserError("btf bake: the SVBRDF has no mmPerTexel attribute");
    if (o.size < 2 || o.size > 1024) throw UserError("btf bake: --size must lie in [2, 1024]");
    if (o.spp < 1) throw UserError("btf bake: --spp must be positive");
    const int n = o.size;
    // The BTF covers the same physical area as the maps.
    const float mm = maps.MmPerTexel() * float(maps.Width()) / float(n);
    MeshData tile = HeightFieldTile(maps, n, mm);
    if (!o.exportMesh.empty()) WritePly(o.exportMesh, tile);
    const TiledHeightField scene(tile, n * mm);

    const auto dirs = Dome1Directions();
    const int nD = int(dirs.size());
    const uint32_t rows = uint32_t(nD * nD), cols = uint32_t(n * n);
    std::vector<float> A[3];
    for (auto &a : A) a.assign(size_t(rows) * cols, 0.f);
    std::atomic<uint64_t> rays{0};
    for (int v = 0; v < nD; ++v) {
        const Vector3f wv = Direction(dirs[v]);
        tbb::parallel_for(0, n, [&](int y) {
            RNG rng(Hash(v, y), 0);
            std::vector<RGB> acc(static_cast<size_t>(nD), RGB(0.f));
            uint64_t local = 0;
            for (int x = 0; x < n; ++x) {
                std::fill(acc.begin(), acc.end(), RGB(0.f));
                local += ShadeTexel(scene, maps, dirs, wv, x, y, mm, o.spp, rng, acc);
                for (int l = 0; l < nD; ++l) {
                    RGB c = acc[l] / float(o.spp);
                    float d[3];
                    EncodeColorModel11(c, d);
                    size_t at = size_t(y * n + x) * rows + size_t(v) * nD + l;  // column-major: texel columns
                    for (int ch = 0; ch < 3; ++ch) A[ch][at] = d[ch];
                }
            }
            rays += local;
        });
        if (o.progress) o.progress(1);
    }
    BakeResult r;
    r.rays = rays;
    FactoriseBake(A, rows, cols, dirs, n, mm, o, r);
    return r;
}

}  // namespace bendrt
