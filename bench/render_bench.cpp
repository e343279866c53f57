// Benchmarks (figures for the closing notes; nothing here is asserted):
//   BM_EmbreeRaw/*         incoherent closest-hit rays straight into rtcIntersect1
//   BM_SceneIntersect/*    the same rays through our wrapper, building the SurfaceInteraction
//   BM_Occluded/*          shadow rays (occlusion queries) through our wrapper
//   BM_RenderCornell       scenes/cornell.pbrt, 512x512, 64 spp, maxdepth 5, 2 threads
// Run: build/bendrt_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "bench/bench_scenes.h"
#include "core/rng.h"
#include "core/sampling.h"
#include "renderer/film/film.h"
#include "renderer/render/render_loop.h"
#include "renderer/scene/parser.h"

namespace bendrt {
namespace {

const std::string kCornell = std::string(BENDRT_SOURCE_DIR) + "/scenes/cornell.pbrt";

struct CornellRays {
    std::unique_ptr<RenderScene> scene;
    std::vector<Ray> rays;
    CornellRays() {
        auto desc = ParseSceneFile(kCornell);
        RenderOptions opt;
        opt.quiet = true;
        scene = std::make_unique<RenderScene>(desc, opt);
        // Incoherent rays: origins uniform in the box, directions uniform on the sphere.
        RNG rng(1);
        for (int i = 0; i < 1 << 20; ++i) {
            Point3f o(556 * rng.Uniform(), 548 * rng.Uniform(), 559 * rng.Uniform());
            rays.emplace_back(o, SampleUniformSphere({rng.Uniform(), rng.Uniform()}));
        }
    }
};

CornellRays &Rays() {
    static CornellRays r;
    return r;
}

template <typename F> void TraceAll(benchmark::State &state, F &&trace) {
    auto &r = Rays();
    int threads = int(state.range(0));
    tbb::task_arena arena(threads);
    for (auto _ : state) {
        std::atomic<int64_t> hits{0};
        arena.execute([&] {
            tbb::parallel_for(tbb::blocked_range<size_t>(0, r.rays.size(), 4096), [&](const auto &range) {
                int64_t h = 0;
                for (size_t i = range.begin(); i != range.end(); ++i) h += trace(r.rays[i]);
                hits += h;
            });
        });
        benchmark::DoNotOptimize(hits.load());
    }
    state.counters["Mrays/s"] = benchmark::Counter(double(r.rays.size()) * state.iterations() * 1e-6,
                                                   benchmark::Counter::kIsRate);
}

void BM_EmbreeRaw(benchmark::State &state) {
    RTCScene top = Rays().scene->Accel().TopScene();
    TraceAll(state, [&](const Ray &ray) {
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        RTCRayHit rh;
        rh.ray.org_x = ray.o.x; rh.ray.org_y = ray.o.y; rh.ray.org_z = ray.o.z;
        rh.ray.dir_x = ray.d.x; rh.ray.dir_y = ray.d.y; rh.ray.dir_z = ray.d.z;
        rh.ray.tnear = 0; rh.ray.tfar = Infinity; rh.ray.mask = ~0u; rh.ray.flags = 0; rh.ray.time = 0;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(top, &ctx, &rh);
        return int(rh.hit.geomID != RTC_INVALID_GEOMETRY_ID);
    });
}

void BM_SceneIntersect(benchmark::State &state) {
    auto &r = Rays();
    TraceAll(state, [&](const Ray &ray) { return int(bool(r.scene->Intersect(ray))); });
}

void BM_Occluded(benchmark::State &state) {
    auto &r = Rays();
    TraceAll(state, [&](const Ray &ray) { return int(r.scene->Occluded(Ray(ray.o, ray.d * 100), 1)); });
}

void BM_RenderCornell(benchmark::State &state) {
    RenderStats stats = bench::RenderTimed(state, ParseSceneFile(kCornell));
    state.counters["Mrays/s"] = stats.MraysPerSecond();
    state.counters["Mrays"] = double(stats.closestRays + stats.shadowRays) * 1e-6;
    state.counters["ratio_vs_pbrt_40s"] = stats.seconds / 40.0;
}

BENCHMARK(BM_EmbreeRaw)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SceneIntersect)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Occluded)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderCornell)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace bendrt


