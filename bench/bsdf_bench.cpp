// BSDF throughput and the svbrdf-vs-diffuse render-time ratio:
//   BM_BsdfEval/material:K/threads     M evaluations of f + pdf per second (K: see BenchMaterial)
//   BM_BsdfSample/material:K/threads   M Sample_f calls per second
//   BM_SvbrdfSphereRender/<0|1>        scenes/svbrdf-sphere.pbrt at 16 spp with its svbrdf
//                                      material (1) or the same scene with diffuse (0)
#include <benchmark/benchmark.h>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>


#include "materials/bxdfs/ashikhmin_shirley_bxdf.h"
#include "materials/bxdfs/diffuse_bxdf.h"
#include "materials/material_registry.h"
#include "materials/svbrdf_exr.h"
#include "materials/textures/svbrdf_texture.h"
#include "bench/bench_scenes.h"
#include "core/rng.h"
#include "core/sampling.h"
#include "renderer/film/film.h"
#include "renderer/render/render_loop.h"
#include "renderer/scene/parser.h"

namespace bendrt {
namespace {

const std::string kScenes = std::string(BENDRT_SOURCE_DIR) + "/scenes";

// The benchmarked materials: 0 diffuse, 1 svbrdf (mesh.exr), 2 coateddiffuse (rough coat),
// 3 coatedconductor (rough coat over rough gold), 4 hair, 5 measured (the RGL-format GGX test
// file, tests/golden/measured_ggx.bsdf) — as the integrator gets them.
std::shared_ptr<Material> BenchMaterial(int kind, NamedTextures *textures) {
    static FileLoc loc;
    static std::string dir = ".";
    if (kind == 1) {
        textures->spectra["m"] = std::make_shared<SvbrdfTexture>(
            TextureMapping2D(), ReadSvbrdfExrCached(std::string(BENDRT_ASSET_DIR) + "/mesh.exr"), "mesh.exr");
        std::vector<ParsedParameter> pp(1);
        pp[0].type = "texture";
        pp[0].name = "svbrdf";
        pp[0].strings = {"m"};
        ParameterDictionary params(pp);
        return CreateMaterial("svbrdf", MaterialCreateContext{params, loc, *textures, dir});
    }
    static const std::string measured =
        "\"string filename\" \"" + std::string(BENDRT_SOURCE_DIR) + "/tests/golden/measured_ggx.bsdf\"";
    const char *types[] = {"diffuse", "", "coateddiffuse", "coatedconductor", "hair", "measured"};
    const char *params[] = {"\"rgb reflectance\" [0.5 0.5 0.5]", "",
                            "\"rgb reflectance\" [0.5 0.5 0.5] \"float roughness\" 0.1",
                            "\"float interface.roughness\" 0.1 \"spectrum conductor.eta\" \"metal-Au-eta\" "
                            "\"spectrum conductor.k\" \"metal-Au-k\" \"float conductor.roughness\" 0.2",
                            "\"float eumelanin\" 1.3",
                            measured.c_str()};
    ParameterDictionary pd = ParseParameterList(params[kind], "bench");
    return CreateMaterial(types[kind], MaterialCreateContext{pd, loc, *textures, dir});
}

template <typename F> void RunParallel(benchmark::State &state, int64_t perIteration, F &&work) {
    tbb::task_arena arena(int(state.range(1)));
    for (auto _ : state) {
        arena.execute([&] {
            tbb::parallel_for(tbb::blocked_range<int64_t>(0, perIteration, 8192), [&](const auto &r) {
                RNG rng(uint64_t(r.begin()));
                ScratchBuffer scratch;
                float sink = 0;
                for (int64_t i = r.begin(); i != r.end(); ++i) sink += work(rng, scratch);
                benchmark::DoNotOptimize(sink);
            });
        });
    }
    state.counters["M/s"] = benchmark::Counter(double(perIteration) * state.iterations() * 1e-6,
                                               benchmark::Counter::kIsRate);
}

// Runs `use(bxdf, wo, rng)` on the material's BxDF at a random texture position and outgoing
// direction, as the integrator meets them (texture lookup included).
template <typename F> void RunOnBxdfs(benchmark::State &state, F &&use) {
    NamedTextures textures;
    auto mat = BenchMaterial(int(state.range(0)), &textures);
    RunParallel(state, 1 << 20, [&](RNG &rng, ScratchBuffer &scratch) {
        MaterialEvalContext ctx{TextureEvalContext{Point3f(), Point2f(rng.Uniform(), rng.Uniform())}, Vector3f(0, 0, 1),
                                Frame()};
        const BxDF *b = mat->GetBxDF(ctx, scratch);
        Vector3f wo = SampleCosineHemisphere({rng.Uniform(), rng.Uniform()});
        float v = use(*b, wo, rng);
        scratch.Reset();
        return v;
    });
}

void BM_BsdfEval(benchmark::State &state) {
    RunOnBxdfs(state, [](const BxDF &b, const Vector3f &wo, RNG &rng) {
        Vector3f wi = SampleCosineHemisphere({rng.Uniform(), rng.Uniform()});
        return b.f(wo, wi)[1] + b.PDF(wo, wi);
    });
}

void BM_BsdfSample(benchmark::State &state) {
    RunOnBxdfs(state, [](const BxDF &b, const Vector3f &wo, RNG &rng) {
        auto s = b.Sample_f(wo, rng.Uniform(), {rng.Uniform(), rng.Uniform()});
        return s ? s->pdf : 0.f;
    });
}

void BM_SvbrdfSphereRender(benchmark::State &state) {
    std::string text = bench::ReadText(kScenes + "/svbrdf-sphere.pbrt");
    if (state.range(0) == 0)
        text = bench::ReplaceAll(text, "Material \"svbrdf\" \"texture svbrdf\" \"mesh\"",
                                 "Material \"diffuse\" \"texture reflectance\" \"mesh\"");
    bench::RenderTimed(state, ParseSceneString(text, "svbrdf-sphere.pbrt", kScenes), 16);
}

BENCHMARK(BM_BsdfEval)->ArgsProduct({{0, 1, 2, 3, 4, 5}, {1, 2}})->ArgNames({"material", "threads"})->UseRealTime();
BENCHMARK(BM_BsdfSample)->ArgsProduct({{0, 1, 2, 3, 4, 5}, {1, 2}})->ArgNames({"material", "threads"})->UseRealTime();
BENCHMARK(BM_SvbrdfSphereRender)->Arg(0)->Arg(1)->ArgName("svbrdf")->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace bendrt
