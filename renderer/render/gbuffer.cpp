#include "renderer/render/gbuffer.h"

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <stdexcept>

#include "materials/material.h"
#include "core/scratch_buffer.h"

namespace bendrt {

namespace {

const char *const kChannels[] = {"P.X",      "P.Y",      "P.Z",  "Ng.X",    "Ng.Y",       "Ng.Z",           "Ns.X",
                                 "Ns.Y",     "Ns.Z",     "u",    "v",       "albedo.R",   "albedo.G",       "albedo.B",
                                 "Z",        "cosView",  "materialId", "footprint.world", "footprint.uv", "footprint.mm"};
enum Ch { PX, PY, PZ, NgX, NgY, NgZ, NsX, NsY, NsZ, U, V, AR, AG, AB, Zc, CosV, Mat, FpW, FpUV, FpMM, kNum };

struct Hit {
    bool valid = false;
    SurfaceInteraction si;
    Ray ray;
};

Hit Trace(const RenderScene &scene, float x, float y) {
    Hit h;
    auto ray = scene.GetCamera().GenerateRay(CameraSample{Point2f(x, y), Point2f(0.5f, 0.5f)});
    if (!ray) return h;
    h.ray = ray->ray;
    if (auto si = scene.Intersect(ray->ray)) {
        h.si = *si;
        h.valid = true;
    }
    return h;
}

// Where a neighbouring pixel's ray meets the tangent plane at the hit.
std::optional<Vector3f> PlaneOffset(const Hit &c, const Hit &n) {
    const Vector3f N(c.si.n.x, c.si.n.y, c.si.n.z);
    float denom = Dot(N, n.ray.d);
    if (std::abs(denom) < 1e-8f) return std::nullopt;
    float t = Dot(N, c.si.p - n.ray.o) / denom;
    if (!(t > 0) || !std::isfinite(t)) return std::nullopt;
    return (n.ray.o + n.ray.d * t) - c.si.p;
}

// d(uv) towards a neighbour that hit the same material without crossing a uv seam.
std::optional<Vector2f> UvStep(const Hit &c, const Hit &n) {
    if (!n.valid || n.si.material != c.si.material) return std::nullopt;
    Vector2f d(n.si.uv.x - c.si.uv.x, n.si.uv.y - c.si.uv.y);
    if (std::abs(d.x) > 0.25f || std::abs(d.y) > 0.25f) return std::nullopt;
    return d;
}

}  // namespace

const std::vector<float> &GBuffer::Plane(const std::string &name) const {
    for (size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return planes[i];
    throw std::invalid_argument("G-buffer has no channel \"" + name + "\"");
}

GBuffer ComputeGBuffer(const RenderScene &scene, const PixelBounds &b, int threads) {
    GBuffer g;
    g.bounds = b;
    g.names.assign(std::begin(kChannels), std::end(kChannels));
    g.planes.assign(kNum, std::vector<float>(b.Area(), 0.f));
    const Transform cameraFromWorld = Inverse(scene.GetCamera().WorldFromCamera());
    auto pixel = [&](int x, int y) {
        const size_t i = size_t(y - b.y0) * b.Width() + (x - b.x0);
        auto set = [&](int ch, float v) { g.planes[ch][i] = v; };
        Hit c = Trace(scene, x + 0.5f, y + 0.5f);
        if (!c.valid) return;
        const SurfaceInteraction &si = c.si;
        set(PX, si.p.x), set(PY, si.p.y), set(PZ, si.p.z);
        set(NgX, si.n.x), set(NgY, si.n.y), set(NgZ, si.n.z);
        set(U, si.uv.x), set(V, si.uv.y);
        set(Zc, cameraFromWorld.ApplyPoint(si.p).z);
        set(Mat, float(scene.MaterialId(si.material)));
        Vector3f ns(si.ns.x, si.ns.y, si.ns.z);
        if (si.material) {
            ScratchBuffer scratch;
            MaterialEvalContext ctx = MaterialContextAt(si, ns);
            if (const BxDF *bxdf = si.material->GetBxDF(ctx, scratch)) {
                ns = ctx.shading.z;
                const Vector3f wo = ctx.shading.ToLocal(si.wo);
                RGB sum(0.f);
                const int n = 8;  // 8 x 8 stratified
                for (int a = 0; a < n; ++a)
                    for (int k = 0; k < n; ++k) {
                        Point2f u((a + 0.5f) / n, (k + 0.5f) / n);
                        if (auto s = bxdf->Sample_f(wo, (a * n + k + 0.5f) / (n * n), u); s && s->pdf > 0)
                            sum += ToRGB(s->f) * (std::abs(s->wi.z) / s->pdf);  // the RGB basis
                    }
                RGB albedo = sum / float(n * n);
                set(AR, albedo.r), set(AG, albedo.g), set(AB, albedo.b);
            }
        }
        set(NsX, ns.x), set(NsY, ns.y), set(NsZ, ns.z);
        set(CosV, std::abs(Dot(ns, si.wo)));
        // Footprints from the neighbouring pixel centres.
        Hit hx[2] = {Trace(scene, x + 1.5f, y + 0.5f), Trace(scene, x - 0.5f, y + 0.5f)};
        Hit hy[2] = {Trace(scene, x + 0.5f, y + 1.5f), Trace(scene, x + 0.5f, y - 0.5f)};
        auto dp = [&](Hit *h) -> std::optional<Vector3f> {
            if (auto d = PlaneOffset(c, h[0])) return d;
            if (auto d = PlaneOffset(c, h[1])) return -*d;
            return std::nullopt;
        };
        auto duv = [&](Hit *h) -> std::optional<Vector2f> {
            auto f = UvStep(c, h[0]), r = UvStep(c, h[1]);
            if (f && r) return Vector2f((f->x - r->x) / 2, (f->y - r->y) / 2);
            if (f) return f;
            if (r) return Vector2f(-r->x, -r->y);
            return std::nullopt;
        };
        if (auto dx = dp(hx), dy = dp(hy); dx && dy) set(FpW, std::sqrt(Length(Cross(*dx, *dy))));
        auto ux = duv(hx), uy = duv(hy);
        if (!ux || !uy) return;
        const float uvArea = std::abs(ux->x * uy->y - ux->y * uy->x);
        set(FpUV, std::sqrt(uvArea));
        const Texture *t = si.material ? si.material->MeasuredTexture() : nullptr;
        if (!t || !t->Mapping() || !t->EditData()) return;
        auto scale = t->Mapping()->UvScale();
        auto data = t->EditData();
        if (!scale || !(data->MmPerTexel() > 0)) return;
        const float texelArea = uvArea * std::abs(scale->x * scale->y) * data->Width() * data->Height();
        set(FpMM, std::sqrt(texelArea) * data->MmPerTexel());
    };
    tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
    arena.execute([&] {
        tbb::parallel_for(b.y0, b.y1, [&](int y) {
            for (int x = b.x0; x < b.x1; ++x) pixel(x, y);
        });
    });
    return g;
}

}  // namespace bendrt
