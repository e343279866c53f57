// Shared by the render benchmarks: scene text with a material swapped, and one timed render.
#pragma once
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <string>

#include "renderer/film/film.h"
#include "renderer/render/render_loop.h"
#include "renderer/scene/parser.h"

namespace bendrt::bench {

inline std::string ReadText(const std::string &path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// Replaces every occurrence of `from` (the baseline variants swap a material for diffuse).
inline std::string ReplaceAll(std::string text, const std::string &from, const std::string &to) {
    for (size_t p = text.find(from); p != std::string::npos; p = text.find(from, p + to.size()))
        text.replace(p, from.size(), to);
    return text;
}

// Renders the scene on 2 threads once per benchmark iteration; reports "seconds".
inline RenderStats RenderTimed(benchmark::State &state, const SceneDescription &desc, int spp = 0) {
    RenderOptions opt;
    opt.spp = spp;
    opt.quiet = true;
    RenderScene scene(desc, opt);
    RenderStats stats;
    for (auto _ : state) {
        const float crop[4] = {0, 1, 0, 1};
        Film film(scene.Resolution(), crop);
        stats = RenderImage(scene, film, 2, true);
    }
    state.counters["seconds"] = stats.seconds;
    state.counters["Mrays"] = double(stats.closestRays + stats.shadowRays) * 1e-6;
    return stats;
}

}  // namespace bendrt::bench
