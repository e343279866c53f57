// bendrt render SCENE [-o OUT.exr] [--spp N] [--threads N] [--seed S] [--crop X0 X1 Y0 Y1] [--quiet]
// bendrt render --coverage DIR
//     [--tiles NxM [--tile K] [--skip-existing] [--slurm ...]]
// bendrt assemble DIR -o OUT.exr
#include <filesystem>
#include <iostream>

#include "embedded_scene.h"
#include "cli/commands.h"
#include "cli/interrupt_scope.h"
#include "core/error.h"
#include "renderer/film/film.h"
#include "renderer/render/coverage_survey.h"
#include "renderer/render/live_scene.h"
#include "renderer/render/render_output.h"
#include "platform/executable_path.h"
#include "renderer/render/slurm_jobs.h"
#include "renderer/render/tiles.h"
#include "renderer/scene/parser.h"

namespace bendrt {

namespace {

struct RenderArgs {
    std::string scene;
    RenderOptions options;
    std::vector<float> crop;
    bool printScene = false;
    std::string tiles;
    std::string coverage;
    int tile = -1;
    bool skipExisting = false;
    SlurmOptions slurm;
};

// Writes OUTDIR/STEM.tiles.sbatch (one task per tile) and OUTDIR/STEM.assemble.sbatch.
int WriteTileJobs(const RenderArgs &a, const std::string &out, const TileGrid &g) {
    namespace fs = std::filesystem;
    const std::string absOut = fs::absolute(out).string(), dir = fs::path(absOut).parent_path().string();
    const std::string stem = fs::path(absOut).stem().string(), bin = ShellQuote(ExecutablePath().string());
    std::string cmd = bin + " render " + ShellQuote(fs::absolute(a.scene).string()) + " -o " + ShellQuote(absOut) +
                      " --tiles " + a.tiles;
    if (a.options.spp > 0) cmd += " --spp " + std::to_string(a.options.spp);
    if (a.options.seed >= 0) cmd += " --seed " + std::to_string(a.options.seed);
    const std::string logs = (fs::path(dir) / "logs").string();
    const std::string tilesScript = (fs::path(dir) / (stem + ".tiles.sbatch")).string();
    const std::string assembleScript = (fs::path(dir) / (stem + ".assemble.sbatch")).string();
    WriteScript(tilesScript, SbatchScript("bendrt-tiles", "0-" + std::to_string(g.Count() - 1), logs, a.slurm,
                                          cmd + " --threads \"${SLURM_CPUS_PER_TASK:-" + std::to_string(a.slurm.cpusPerTask) +
                                              "}\" --tile \"$SLURM_ARRAY_TASK_ID\" --skip-existing --quiet"));
    SlurmOptions one = a.slurm;
    one.cpusPerTask = 1;
    WriteScript(assembleScript, SbatchScript("bendrt-assemble", "", logs, one,
                                             bin + " assemble " + ShellQuote(dir) + " -o " + ShellQuote(absOut)));
    SubmitOrShowJobs(tilesScript, assembleScript, a.slurm.submit, "tiles", g.Count());
    return 0;
}

// --tiles: every tile (or --tile K) rendered as a crop into its own EXR, then assembled.
int RunTiles(RenderArgs &args, const SceneDescription &desc) {
    if (!args.crop.empty()) throw UserError("--tiles: not together with --crop");
    if (desc.film.params.Find("cropwindow")) throw UserError("--tiles: the scene's Film has a cropwindow; tiles cover the whole image");
    const TileGrid g = ParseTileGrid(args.tiles);
    if (args.tile >= g.Count())
        throw UserError("--tile: " + std::to_string(args.tile) + " is not a tile of 0.." + std::to_string(g.Count() - 1));
    const std::string out = RenderScene::OutputFilenameOf(desc, args.options);
    if (args.slurm.enabled) return WriteTileJobs(args, out, g);
    // One load; each tile is the live scene rendered with its crop.
    std::unique_ptr<LiveScene> live;
    for (int k = 0; k < g.Count(); ++k) {
        if (args.tile >= 0 && k != args.tile) continue;
        const std::string file = TileFileName(out, k);
        if (args.skipExisting && CompleteTile(file, g, k)) continue;
        RenderOptions o = args.options;
        o.crop = TileCrop(g, k);
        if (!live) live = std::make_unique<LiveScene>(desc, o);
        RenderedImageFiles r = live->Render(o, InterruptScope::Flag());
        auto meta = RenderMetadata(args.scene, live->Scene(), desc, o, r.stats);
        if (r.stats.interrupted) {
            meta["bendrt:interrupted"] = "true";
            r.film->WriteEXR(WithExtension(file, ".partial.exr"), meta);
            std::cerr << "bendrt: interrupted; wrote what was rendered of tile " << k << " to "
                      << WithExtension(file, ".partial.exr") << "\n";
            return kExitInterrupted;
        }
        meta["bendrt:tiles"] = args.tiles;
        meta["bendrt:tile"] = std::to_string(k);
        std::filesystem::path dir = std::filesystem::path(file).parent_path();
        if (!dir.empty()) std::filesystem::create_directories(dir);
        r.film->WriteEXR(file, meta);
    }
    if (args.tile < 0) {
        std::filesystem::path dir = std::filesystem::path(out).parent_path();
        AssembleTiles(dir.empty() ? "." : dir.string(), out);
        if (!args.options.quiet) std::cerr << "bendrt: wrote " << out << " from " << g.Count() << " tiles\n";
    }
    return 0;
}

int RunRender(RenderArgs &args) {
    // Ctrl-C from the start: an interrupt during loading still ends in a clean partial file.
    InterruptScope interrupt;
    if (!args.coverage.empty()) {
        if (!args.scene.empty()) throw UserError("--coverage DIR surveys a directory; give no scene file");
        std::cout << SurveyScenes(args.coverage, args.options.threads).ToString();
        return 0;
    }
    if (!args.crop.empty()) {
        args.options.crop = std::array<float, 4>{args.crop[0], args.crop[1], args.crop[2], args.crop[3]};
        CheckCropWindow(*args.options.crop, "--crop");
    }
    SceneDescription desc = args.scene.empty()
                                ? ParseSceneString(kEmbeddedDemoScene, "<embedded demo scene>", ".")
                                : ParseSceneFile(args.scene);
    if (args.scene.empty() && args.options.output.empty()) args.options.output = "out/demo.exr";
    if (!args.tiles.empty()) return RunTiles(args, desc);
    if (args.tile >= 0 || args.slurm.enabled) throw UserError("--tile and --slurm need --tiles NxM");
    LiveScene live(std::move(desc), args.options);
    const RenderScene &scene = live.Scene();
    if (args.printScene) std::cout << scene.ToString();

    std::string out = scene.OutputFilename();
    std::filesystem::path outDir = std::filesystem::path(out).parent_path();
    if (!outDir.empty()) std::filesystem::create_directories(outDir);
    RenderedImageFiles r = live.Render(args.options, InterruptScope::Flag());
    const Film &film = *r.film;
    const RenderStats &stats = r.stats;
    const int spp = scene.GetSampler().SamplesPerPixel();
    auto meta = RenderMetadata(args.scene.empty() ? "<embedded demo scene>" : args.scene, scene, live.Description(),
                               args.options, stats);
    if (stats.interrupted) {
        std::string partial = WithExtension(out, ".partial.exr");
        meta["bendrt:interrupted"] = "true";
        film.WriteEXR(partial, meta);
        std::cerr << "bendrt: interrupted; wrote what was rendered to " << partial << "\n";
        return kExitInterrupted;
    }
    WriteImageFiles(film, out, meta);
    if (stats.nonFiniteSamples > 0)
        Warning(std::to_string(stats.nonFiniteSamples) + " non-finite radiance samples were dropped");
    if (!args.options.quiet)
        std::cerr << "bendrt: wrote " << out << " (" << film.Bounds().Width() << "x" << film.Bounds().Height() << ", "
                  << spp << " spp, " << stats.seconds << " s, " << stats.MraysPerSecond() << " Mrays/s)\n";
    return 0;
}

}  // namespace

void AddRenderCommand(CLI::App &app, int *exitCode) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App *cmd = app.add_subcommand("render", "Render a pbrt-v4 scene to EXR (and a PNG preview)");
    cmd->add_option("scene", args->scene, "scene file (default: the embedded demo scene, written to out/demo.exr)");
    cmd->add_option("-o,--output", args->options.output, "output image (overrides Film \"filename\")");
    cmd->add_option("--spp", args->options.spp, "samples per pixel (overrides pixelsamples)")->check(CLI::PositiveNumber);
    cmd->add_option("--threads", args->options.threads, "worker threads (default: all cores)")->check(CLI::NonNegativeNumber);
    cmd->add_option("--seed", args->options.seed, "sampler seed (overrides the Sampler's seed)")->check(CLI::NonNegativeNumber);
    cmd->add_option("--crop", args->crop, "crop window X0 X1 Y0 Y1 in [0,1] (NDC)")->expected(4)->allow_extra_args(false);
    cmd->add_flag("--quiet", args->options.quiet, "no progress bar or summary");
    cmd->add_flag("--print-scene", args->printScene, "print the created scene objects");
    cmd->add_option("--coverage", args->coverage,
                    "survey: load and render (1 spp, central crop) every scene under DIR; print what blocks each");
    cmd->add_option("--tiles", args->tiles, "split the frame into NxM crops, each its own EXR (OUT.tile_K.exr), then assemble OUT");
    cmd->add_option("--tile", args->tile, "with --tiles: render tile K only (for job arrays)")->check(CLI::NonNegativeNumber);
    cmd->add_flag("--skip-existing", args->skipExisting, "with --tiles: keep tiles whose EXR is already complete");
    AddSlurmOptions(cmd, args->slurm);
    cmd->callback(GuardedCallback(exitCode, [args] { return RunRender(*args); }));

    auto assembleDir = std::make_shared<std::string>(), assembleOut = std::make_shared<std::string>();
    CLI::App *as = app.add_subcommand("assemble", "Join the tiles of `render --tiles` (DIR/STEM.tile_K.exr) into OUT");
    as->add_option("dir", *assembleDir, "directory holding the tiles")->required();
    as->add_option("-o,--output", *assembleOut, "the assembled image (its stem names the tiles)")->required();
    as->callback(GuardedCallback(exitCode, [assembleDir, assembleOut] {
        AssembleTiles(*assembleDir, *assembleOut);
        return int(kExitOk);
    }));
}

}  // namespace bendrt
