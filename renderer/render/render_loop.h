// The render loop: 16x16 tiles over TBB, each pixel's samples taken in order by one task,
// so the image is bit-identical for any thread count.
#pragma once
#include <atomic>
#include <cstdint>

#include "renderer/film/film.h"
#include "renderer/render/render_scene.h"

namespace bendrt {

struct RenderStats {
    double seconds = 0;
    uint64_t cameraSamples = 0, closestRays = 0, shadowRays = 0, nonFiniteSamples = 0;
    bool interrupted = false;
    double MraysPerSecond() const { return seconds > 0 ? (closestRays + shadowRays) / seconds * 1e-6 : 0; }
};

// Renders into `film`. Stops early (stats.interrupted) when *cancel becomes true.
RenderStats RenderImage(const RenderScene &scene, Film &film, int threads, bool quiet,
                        const std::atomic<bool> *cancel = nullptr);

}  // namespace bendrt
