// bendrt turntable SCENE -o DIR [--frames N] [--degrees D] [--axis X Y Z] [--center X Y Z]
//     [--rotate objects|environment|camera] [--spp N] [--threads N] [--seed S] [--video FILE.mp4]
//     [--frame I] [--skip-existing] [--assemble] [--quiet]
//     [--slurm [--partition P] [--time T] [--cpus-per-task N] [--sbatch-prologue FILE] [--submit]]
// Frame i (DIR/frame_%04d.exr + .png) shows the scene turned by i * D / N degrees; then a contact
// sheet (DIR/contact_sheet.png) and, with --video, an H.264 MP4 of the frames.
#include <cstdio>
#include <filesystem>
#include <iostream>


#include "cli/commands.h"
#include "cli/interrupt_scope.h"
#include "core/error.h"
#include "core/image_file.h"
#include "renderer/render/frame_sequence.h"
#include "renderer/render/progress.h"
#include "renderer/render/render_output.h"
#include "platform/executable_path.h"
#include "renderer/render/slurm_jobs.h"
#include "renderer/render/turntable.h"
#include "renderer/scene/parser.h"

namespace bendrt {

namespace {

struct TurntableArgs {
    std::string scene, dir, video, rotate = "objects";
    int frames = 36, frame = -1;
    float degrees = 360;
    std::vector<float> axis{0, 1, 0}, center;
    RenderOptions options;
    bool skipExisting = false, assemble = false;
    SlurmOptions slurm;
};

// A frame file written completely by a render of frame i (files are renamed into place when
// finished; an interrupted render writes .partial.exr instead).
bool CompleteFrame(const std::string &path, int i) {
    try {
        const ImageFile img = ReadImageFile(path);
        return img.String("bendrt:frame") == std::to_string(i) && img.String("bendrt:interrupted").empty();
    } catch (const UserError &) {
        return false;
    }
}

std::string Num(float v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);  // round-trips a float exactly
    return buf;
}

// Writes DIR/turntable.sbatch (a job array, one task per frame) and DIR/assemble.sbatch
// (contact sheet and video once every frame is there); submits both with --submit.
int WriteTurntableJobs(const TurntableArgs &a, const TurntableSpec &spec) {
    namespace fs = std::filesystem;
    const std::string dir = fs::absolute(a.dir).string(), scene = fs::absolute(a.scene).string();
    const std::string bin = ShellQuote(ExecutablePath().string());
    std::string common = "turntable " + ShellQuote(scene) + " -o " + ShellQuote(dir) + " --frames " + std::to_string(a.frames) +
                         " --degrees " + Num(a.degrees) + " --axis " + Num(spec.axis.x) + " " + Num(spec.axis.y) + " " +
                         Num(spec.axis.z) + " --center " + Num(spec.center.x) + " " + Num(spec.center.y) + " " +
                         Num(spec.center.z) + " --rotate " + a.rotate;
    if (a.options.spp > 0) common += " --spp " + std::to_string(a.options.spp);
    if (a.options.seed >= 0) common += " --seed " + std::to_string(a.options.seed);
    const std::string logs = (fs::path(dir) / "logs").string();
    const std::string frames = (fs::path(dir) / "turntable.sbatch").string(), assemble = (fs::path(dir) / "assemble.sbatch").string();
    WriteScript(frames, SbatchScript("bendrt-turntable", "0-" + std::to_string(a.frames - 1), logs, a.slurm,
                                     bin + " " + common + " --threads \"${SLURM_CPUS_PER_TASK:-" +
                                         std::to_string(a.slurm.cpusPerTask) +
                                         "}\" --frame \"$SLURM_ARRAY_TASK_ID\" --skip-existing --quiet"));
    SlurmOptions one = a.slurm;
    one.cpusPerTask = 1;
    WriteScript(assemble, SbatchScript("bendrt-assemble", "", logs, one,
                                       bin + " " + common + " --assemble" +
                                           (a.video.empty() ? "" : " --video " + ShellQuote(fs::absolute(a.video).string())) +
                                           " --quiet"));
    SubmitOrShowJobs(frames, assemble, a.slurm.submit, "turntable", a.frames);
    return 0;
}

std::string FrameName(const std::string &dir, int i, const char *ext) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "frame_%04d%s", i, ext);
    return (std::filesystem::path(dir) / buf).string();
}

int RunTurntable(TurntableArgs &a) {
    InterruptScope interrupt;
    UniqueDiagnostics once;  // every frame loads the scene again: its warnings once
    if (a.frames < 1) throw UserError("--frames: must be at least 1");
    if (a.frame >= a.frames) throw UserError("--frame: " + std::to_string(a.frame) + " is not a frame of 0.." + std::to_string(a.frames - 1));
    if (!std::isfinite(a.degrees)) throw UserError("--degrees: must be finite");
    if (a.frame >= 0 && !a.video.empty()) throw UserError("--video: needs the whole sequence (not --frame)");
    TurntableSpec spec;
    spec.frames = a.frames;
    spec.degrees = a.degrees;
    spec.rotate = ParseTurntableRotate(a.rotate);
    spec.axis = Vector3f(a.axis[0], a.axis[1], a.axis[2]);
    if (!(Length(spec.axis) > 0)) throw UserError("--axis: must not be the zero vector");
    spec.axis = Normalize(spec.axis);
    SceneDescription desc = ParseSceneFile(a.scene);
    RenderOptions options = a.options;
    options.output.clear();
    // Frame 0's scene gives the default centre (and is frame 0 when it is rendered).
    std::unique_ptr<RenderScene> first;
    if (!a.center.empty()) {
        spec.center = Point3f(a.center[0], a.center[1], a.center[2]);
    } else {
        first = std::make_unique<RenderScene>(desc, options);
        const Bounds3f &b = first->WorldBounds();
        spec.center = (b.pMin + b.pMax) * 0.5f;
    }
    std::filesystem::create_directories(a.dir);
    if (a.slurm.enabled) return WriteTurntableJobs(a, spec);
    std::vector<int> toRender;
    if (a.assemble) {
        std::string missing;
        for (int i = 0; i < a.frames; ++i)
            if (!CompleteFrame(FrameName(a.dir, i, ".exr"), i)) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
        if (!missing.empty()) throw UserError(a.dir + ": frames missing or incomplete: " + missing);
    } else if (a.frame >= 0) {
        toRender.push_back(a.frame);
    } else {
        for (int i = 0; i < a.frames; ++i) toRender.push_back(i);
    }
    if (a.skipExisting)
        std::erase_if(toRender, [&](int i) { return CompleteFrame(FrameName(a.dir, i, ".exr"), i); });
    ProgressReporter progress(int64_t(toRender.size()), "Turntable", options.quiet);
    for (int i : toRender) {
        std::unique_ptr<RenderScene> scene;
        SceneDescription frameDesc = TurntableFrame(desc, spec, i);
        if (i == 0 && first) scene = std::move(first);
        else scene = std::make_unique<RenderScene>(frameDesc, options);
        RenderedImageFiles r = RenderFilm(*scene, options.threads, /*quiet=*/true, InterruptScope::Flag());
        auto meta = RenderMetadata(a.scene, *scene, frameDesc, options, r.stats);
        meta["bendrt:frame"] = std::to_string(i);
        meta["bendrt:angleDegrees"] = std::to_string(TurntableAngle(spec, i));
        if (r.stats.interrupted) {
            meta["bendrt:interrupted"] = "true";
            r.film->WriteEXR(FrameName(a.dir, i, ".partial.exr"), meta);
            std::cerr << "bendrt: interrupted; wrote what was rendered of frame " << i << " to "
                      << FrameName(a.dir, i, ".partial.exr") << "\n";
            return kExitInterrupted;
        }
        WriteImageFiles(*r.film, FrameName(a.dir, i, ".exr"), meta);
        progress.Update();
    }
    progress.Done();
    if (a.frame < 0 || a.assemble) {
        std::vector<std::string> pngs;
        for (int i = 0; i < a.frames; ++i) pngs.push_back(FrameName(a.dir, i, ".png"));
        WriteContactSheet(pngs, (std::filesystem::path(a.dir) / "contact_sheet.png").string());
        if (!a.video.empty()) {
            std::filesystem::path vdir = std::filesystem::path(a.video).parent_path();
            if (!vdir.empty()) std::filesystem::create_directories(vdir);
            WriteVideo(pngs, a.video);
        }
    }
    if (!options.quiet)
        std::cerr << "bendrt: wrote " << toRender.size() << " frame(s) to " << a.dir << " in " << progress.ElapsedSeconds()
                  << " s" << (a.video.empty() || a.frame >= 0 ? "" : " and " + a.video) << "\n";
    return 0;
}

}  // namespace

void AddTurntableCommand(CLI::App &app, int *exitCode) {
    auto a = std::make_shared<TurntableArgs>();
    CLI::App *cmd = app.add_subcommand("turntable", "Render a turntable: the scene turned frame by frame, plus a contact sheet and video");
    cmd->add_option("scene", a->scene, "scene file")->required();
    cmd->add_option("-o,--output", a->dir, "output directory (frame_0000.exr/.png ..., contact_sheet.png)")->required();
    cmd->add_option("--frames", a->frames, "number of frames N (default 36)");
    cmd->add_option("--degrees", a->degrees, "total rotation D over the N frames (default 360; frame i at i*D/N)");
    cmd->add_option("--axis", a->axis, "rotation axis X Y Z (default 0 1 0)")->expected(3);
    cmd->add_option("--center", a->center, "a point on the axis (default: the centre of the shapes' bounds)")->expected(3);
    cmd->add_option("--rotate", a->rotate, "objects (shapes and their area lights), environment (infinite lights) or camera (orbit)");
    cmd->add_option("--spp", a->options.spp, "samples per pixel")->check(CLI::PositiveNumber);
    cmd->add_option("--threads", a->options.threads, "worker threads (default: all cores)")->check(CLI::NonNegativeNumber);
    cmd->add_option("--seed", a->options.seed, "sampler seed")->check(CLI::NonNegativeNumber);
    cmd->add_option("--video", a->video, "also write an H.264 MP4 of the frames");
    cmd->add_option("--frame", a->frame, "render frame I only (for job arrays); bit-identical to frame I of the sequence")
        ->check(CLI::NonNegativeNumber);
    cmd->add_flag("--skip-existing", a->skipExisting, "do not render frames whose EXR is already complete");
    cmd->add_flag("--assemble", a->assemble, "render nothing: check every frame is there, write contact sheet (and --video)");
    cmd->add_flag("--quiet", a->options.quiet, "no progress bar or summary");
    AddSlurmOptions(cmd, a->slurm);
    cmd->callback(GuardedCallback(exitCode, [a] { return RunTurntable(*a); }));
}

}  // namespace bendrt
