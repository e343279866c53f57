// bendrt compare SCENE --texture NAME --edit 'OPERATOR PARAMS' -o DIR [--spp N] [--threads N]
//     [--seed S] [--video TURNTABLE.mp4] [--quiet]
// Material-space vs image-space edit (renderer/render/compare.h), written as DIR/index.html with
// its images and metrics.json.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/commands.h"
#include "core/error.h"
#include "renderer/edits/edit_registry.h"
#include "renderer/render/compare_report.h"
#include "renderer/scene/parser.h"

namespace bendrt {

namespace {

struct CompareArgs {
    std::string scene, dir, video;
    CompareOptions options;
};

int RunCompare(CompareArgs &a) {
    UniqueDiagnostics once;  // A and B load the same scene: its warnings once
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::create_directories(a.dir, ec);
    if (ec || !fs::is_directory(a.dir)) throw UserError(a.dir + ": cannot create the output directory" + (ec ? ": " + ec.message() : ""));
    {
        std::ofstream probe(fs::path(a.dir) / ".bendrt-write-test");
        if (!probe) throw UserError(a.dir + ": the output directory is not writable");
    }
    fs::remove(fs::path(a.dir) / ".bendrt-write-test", ec);
    if (!a.video.empty() && !fs::exists(a.video)) throw UserError("--video: " + a.video + ": no such file");
    SceneDescription desc = ParseSceneFile(a.scene);
    CompareResult r = RunComparison(desc, a.options);
    std::ifstream in(a.scene);
    std::stringstream text;
    text << in.rdbuf();
    CompareReportInfo info{a.scene, text.str(), a.options.edit, a.options.texture, a.video, r.spp};
    WriteCompareReport(r, a.dir, info);
    if (!a.options.render.quiet) {
        auto f = [](const RegionMetrics &m) {
            std::ostringstream s;
            s << "SSIM " << m.ssim << ", PSNR " << (m.psnr ? std::to_string(*m.psnr) + " dB" : "inf") << " (" << m.pixels << " px)";
            return s.str();
        };
        std::cerr << "bendrt: C vs B on the texture: " << f(r.all) << "\n  frontal: " << f(r.frontal)
                  << "\n  grazing: " << f(r.grazing) << "\nbendrt: wrote " << (fs::path(a.dir) / "index.html").string() << "\n";
    }
    return 0;
}

}  // namespace

void AddCompareCommand(CLI::App &app, int *exitCode) {
    auto a = std::make_shared<CompareArgs>();
    CLI::App *cmd = app.add_subcommand("compare", "Compare an edit in material space with the same edit in image space (HTML report)");
    cmd->add_option("scene", a->scene, "scene file")->required();
    cmd->add_option("--texture", a->options.texture, "the measured texture (Texture directive name) to edit")->required();
    cmd->add_option("--edit", a->options.edit,
                    "'OPERATOR PARAMS' in scene syntax, e.g. 'bend \"string band\" \"undulate\" \"float gain\" 2' (operators: " +
                        EditOperatorRegistry().NameList() + ")")
        ->required();
    cmd->add_option("-o,--output", a->dir, "output directory (index.html, A/B/C.exr+png, metrics.json, ...)")->required();
    cmd->add_option("--spp", a->options.render.spp, "samples per pixel")->check(CLI::PositiveNumber);
    cmd->add_option("--threads", a->options.render.threads, "worker threads (default: all cores)")->check(CLI::NonNegativeNumber);
    cmd->add_option("--seed", a->options.render.seed, "sampler seed")->check(CLI::NonNegativeNumber);
    cmd->add_option("--video", a->video, "a turntable video to show in the report");
    cmd->add_flag("--quiet", a->options.render.quiet, "no progress bars or summary");
    cmd->add_flag("--rgb-basis", a->options.render.rgbBasis,
                  "render in RGB instead of sampled wavelengths: light transport linear in the texture's RGB, so a "
                  "linear edit agrees per pixel in both spaces (renders are spectral otherwise)");
    cmd->callback(GuardedCallback(exitCode, [a] { return RunCompare(*a); }));
}

}  // namespace bendrt
