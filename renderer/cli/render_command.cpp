// bendrt render SCENE [-o OUT.exr] [--spp N] [--threads N] [--seed S] [--crop X0 X1 Y0 Y1] [--quiet]
#include <csignal>
#include <filesystem>
#include <iostream>

#include "embedded_scene.h"
#include "renderer/cli/commands.h"
#include "renderer/core/error.h"
#include "renderer/film/film.h"
#include "renderer/render/render_output.h"
#include "renderer/scene/parser.h"

namespace bendrt {

namespace {

std::atomic<bool> gInterrupted{false};
void OnSigint(int) { gInterrupted = true; }

struct RenderArgs {
    std::string scene;
    RenderOptions options;
    std::vector<float> crop;
    bool printScene = false;
};

int RunRender(RenderArgs &args) {
    // Ctrl-C from the start: an interrupt during loading still ends in a clean partial file.
    gInterrupted = false;
    auto previous = std::signal(SIGINT, OnSigint);
    struct Restore {
        decltype(previous) handler;
        ~Restore() { std::signal(SIGINT, handler); }
    } restore{previous};
    try {
        if (!args.crop.empty()) {
            for (float c : args.crop)
                if (!(c >= 0 && c <= 1)) throw UserError("--crop: values must lie in [0, 1] (NDC, like pbrt's --cropwindow)");
            if (args.crop[0] >= args.crop[1] || args.crop[2] >= args.crop[3])
                throw UserError("--crop: expected X0 < X1 and Y0 < Y1");
            args.options.crop = std::array<float, 4>{args.crop[0], args.crop[1], args.crop[2], args.crop[3]};
        }
        SceneDescription desc = args.scene.empty()
                                    ? ParseSceneString(kEmbeddedDemoScene, "<embedded demo scene>", ".")
                                    : ParseSceneFile(args.scene);
        if (args.scene.empty() && args.options.output.empty()) args.options.output = "out/demo.exr";
        RenderScene scene(desc, args.options);
        if (args.printScene) std::cout << scene.ToString();

        std::string out = scene.OutputFilename();
        std::filesystem::path outDir = std::filesystem::path(out).parent_path();
        if (!outDir.empty()) std::filesystem::create_directories(outDir);
        RenderedImageFiles r = RenderFilm(scene, args.options.threads, args.options.quiet, &gInterrupted);
        const Film &film = *r.film;
        const RenderStats &stats = r.stats;
        const int spp = scene.GetSampler().SamplesPerPixel();
        auto meta = RenderMetadata(args.scene.empty() ? "<embedded demo scene>" : args.scene, scene, desc, args.options, stats);
        if (stats.interrupted) {
            std::string partial = WithExtension(out, ".partial.exr");
            meta["bendrt:interrupted"] = "true";
            film.WriteEXR(partial, meta);
            std::cerr << "bendrt: interrupted; wrote what was rendered to " << partial << "\n";
            return 130;
        }
        WriteImageFiles(film, out, meta);
        if (stats.nonFiniteSamples > 0)
            Warning(std::to_string(stats.nonFiniteSamples) + " non-finite radiance samples were dropped");
        if (!args.options.quiet)
            std::cerr << "bendrt: wrote " << out << " (" << film.Bounds().Width() << "x" << film.Bounds().Height() << ", "
                      << spp << " spp, " << stats.seconds << " s, " << stats.MraysPerSecond() << " Mrays/s)\n";
        return 0;
    } catch (const std::exception &e) {
        return ReportUserError(e);
    }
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
    cmd->callback([args, exitCode] { *exitCode = RunRender(*args); });
}

}  // namespace bendrt
