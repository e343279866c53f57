// The live scene (issue: live scenes and a Python module): on scenes/demo-edit.pbrt at 256x144,
// 4 spp, one bend gain of the leather BTF's Y group changed per iteration. Reported: the edit
// (SetEdits: the bend of the eigen-textures, the material re-created, the shapes rebound), the
// time from the edit to the first pixels (a render of one 16x16 tile: sampler and film set-up
// plus that tile), the whole re-render, and for comparison what a change cost before: loading
// the scene again (parse, textures, edits, BVH) and rendering.
#include <chrono>

#include "bench/bench_scenes.h"
#include "renderer/render/live_scene.h"

namespace bendrt::bench {
namespace {

double Seconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
}

SceneDescription DemoAt256x144() {
    SceneDescription desc = ParseSceneFile(std::string(BENDRT_SOURCE_DIR) + "/scenes/demo-edit.pbrt");
    std::vector<ParsedParameter> film = desc.film.params.Parameters();
    for (auto &p : film) {
        if (p.name == "xresolution") p.numbers = {256};
        if (p.name == "yresolution") p.numbers = {144};
    }
    desc.film.params = ParameterDictionary(film);
    return desc;
}

std::vector<EditEntity> BendWithGain(const LiveScene &live, double gain) {
    std::vector<EditEntity> edits = live.EditStack("leather-roughened").edits;
    std::vector<ParsedParameter> params = edits.at(0).params.Parameters();
    for (auto &p : params)
        if (p.name == "gain") p.numbers = {gain};
    edits[0].params = ParameterDictionary(params);
    return edits;
}

void BM_LiveSceneBendGainChange(benchmark::State &state) {
    SetDiagnosticSink([](const std::string &) {});  // the edit's clamp-count warning, every iteration
    RenderOptions o;
    o.spp = 4;
    o.seed = 0;
    o.quiet = true;
    o.threads = 2;
    LiveScene live(DemoAt256x144(), o);
    live.Render(o);
    RenderOptions tile = o;
    tile.crop = std::array<float, 4>{120 / 256.f, 136 / 256.f, 64 / 144.f, 80 / 144.f};  // one 16x16 tile
    double edit = 0, first = 0, render = 0;
    int i = 0;
    for (auto _ : state) {
        auto edits = BendWithGain(live, ++i % 2 ? 2.0 : 2.5);
        auto t0 = std::chrono::steady_clock::now();
        live.SetEdits("leather-roughened", std::move(edits));
        auto t1 = std::chrono::steady_clock::now();
        live.Render(tile);
        auto t2 = std::chrono::steady_clock::now();
        live.Render(o);
        auto t3 = std::chrono::steady_clock::now();
        edit += Seconds(t0, t1);
        first += Seconds(t1, t2);
        render += Seconds(t2, t3);
    }
    SetDiagnosticSink(nullptr);
    const double n = double(state.iterations());
    state.counters["edit_s"] = edit / n;
    state.counters["edit_to_first_pixels_s"] = first / n;
    state.counters["rerender_s"] = render / n;
}
BENCHMARK(BM_LiveSceneBendGainChange)->Iterations(10)->Unit(benchmark::kMillisecond)->UseRealTime();

// What changing the gain cost before live scenes: the whole load and the render.
void BM_LiveSceneReloadPeer(benchmark::State &state) {
    SetDiagnosticSink([](const std::string &) {});
    RenderOptions o;
    o.spp = 4;
    o.seed = 0;
    o.quiet = true;
    o.threads = 2;
    double load = 0;
    for (auto _ : state) {
        auto t0 = std::chrono::steady_clock::now();
        LiveScene live(DemoAt256x144(), o);
        load += Seconds(t0, std::chrono::steady_clock::now());
        live.Render(o);
    }
    SetDiagnosticSink(nullptr);
    state.counters["load_s"] = load / double(state.iterations());
}
BENCHMARK(BM_LiveSceneReloadPeer)->Iterations(5)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace bendrt::bench
