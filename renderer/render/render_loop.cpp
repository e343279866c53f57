#include "renderer/render/render_loop.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "renderer/integrators/path_integrator.h"
#include "renderer/render/progress.h"

namespace bendrt {

namespace {
struct ThreadState {
    std::unique_ptr<Sampler> sampler;
    std::unique_ptr<ScratchBuffer> scratch = std::make_unique<ScratchBuffer>();
    RayCounter rays;
    uint64_t samples = 0, nonFinite = 0;
};
}  // namespace

RenderStats RenderImage(const RenderScene &scene, Film &film, int threads, bool quiet, const std::atomic<bool> *cancel) {
    const PixelBounds &b = film.Bounds();
    const int tile = 16;
    int tilesX = (b.Width() + tile - 1) / tile, tilesY = (b.Height() + tile - 1) / tile;
    int nTiles = tilesX * tilesY;
    const int spp = scene.GetSampler().SamplesPerPixel();
    const float maxComponent = scene.Integrator().maxComponentValue;
    const PixelSensor &sensor = scene.Integrator().sensor;
    const bool footprints = scene.ReadsPixelFootprints();
    ProgressReporter progress(nTiles, "Rendering", quiet);
    tbb::enumerable_thread_specific<ThreadState> states([&] {
        ThreadState s;
        s.sampler = scene.GetSampler().Clone();
        return s;
    });
    std::atomic<bool> stopped{false};

    auto renderTile = [&](int t) {
        if (cancel && cancel->load()) {
            stopped = true;
            return;
        }
        ThreadState &ts = states.local();
        Sampler &sampler = *ts.sampler;
        int x0 = b.x0 + (t % tilesX) * tile, y0 = b.y0 + (t / tilesX) * tile;
        int x1 = std::min(x0 + tile, b.x1), y1 = std::min(y0 + tile, b.y1);
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x)
                for (int i = 0; i < spp; ++i) {
                    sampler.StartPixelSample({x, y}, i);
                    // The path's wavelengths first, as pbrt-v4 draws them.
                    const float lu = sampler.Get1D();
                    SampledWavelengths lambda =
                        scene.RgbBasis() ? SampledWavelengths::RGB() : SampledWavelengths::SampleVisibleHero(lu);
                    FilterSample fs = scene.GetFilter().Sample(sampler.GetPixel2D());
                    // pbrt-v4's order: the film position, the time, the lens.
                    const float time = scene.SampleTime(sampler.Get1D());
                    CameraSample cs{Point2f(x + 0.5f + fs.p.x, y + 0.5f + fs.p.y), sampler.Get2D()};
                    ++ts.samples;
                    auto ray = scene.GetCamera().GenerateRay(cs);
                    if (!ray) {  // vignetted: a black sample, as pbrt-v4
                        film.AddSample(x, y, RGB(0.f), fs.weight);
                        continue;
                    }
                    auto differentials = footprints ? scene.GetCamera().GenerateDifferentials(cs, ray->ray, spp)
                                                    : std::nullopt;
                    ray->ray.medium = scene.CameraMedium();
                    ray->ray.time = time;
                    scene.MoveCameraRay(&ray->ray, differentials ? &*differentials : nullptr);
                    SampledSpectrum Ls = scene.Integrator().li(scene, ray->ray, lambda, sampler, *ts.scratch, ts.rays,
                                                               differentials ? &*differentials : nullptr) *
                                         ray->weight;
                    ts.scratch->Reset();
                    if (!Ls.IsFinite()) {
                        ++ts.nonFinite;
                        continue;
                    }
                    RGB L = sensor.ToRGB(Ls, lambda);
                    float m = L.MaxComponent();
                    if (m > maxComponent) L *= maxComponent / m;
                    film.AddSample(x, y, L, fs.weight);
                }
        progress.Update();
    };

    tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
    arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<int>(0, nTiles, 1), [&](const tbb::blocked_range<int> &r) {
            for (int t = r.begin(); t != r.end(); ++t) renderTile(t);
        });
    });
    progress.Done();

    RenderStats stats;
    stats.seconds = progress.ElapsedSeconds();
    stats.interrupted = stopped;
    for (const auto &s : states) {
        stats.cameraSamples += s.samples;
        stats.closestRays += s.rays.closest;
        stats.shadowRays += s.rays.shadow;
        stats.nonFiniteSamples += s.nonFinite;
    }
    return stats;
}

}  // namespace bendrt
