// bendrt studio SCENE [--port N] [--host H] [--open] [--output DIR] [--preview-width W]
//                     [--preview-spp N] [--threads N]
// Serves the studio (studio/): a page where the scene's edits are made by hand and watched as a
// progressive render, masks painted from strokes, edits judged and the scene saved.
#include "cli/commands.h"
#include "studio/studio_server.h"

namespace bendrt {

void AddStudioCommand(CLI::App &app, int *exitCode) {
    auto a = std::make_shared<StudioServerOptions>();
    CLI::App *cmd = app.add_subcommand("studio", "Edit a scene by hand in the browser (a local web server)");
    cmd->add_option("scene", a->scene, "scene file (.pbrt)")->required();
    cmd->add_option("--port", a->port, "TCP port (default 8642; 0 picks a free one, which the printed URL names)");
    cmd->add_option("--host", a->host, "address to listen on (default 127.0.0.1: this machine only; others warn)");
    cmd->add_flag("--open", a->open, "open the page in the default browser (xdg-open)");
    cmd->add_option("--output", a->outputDir, "where full renders and judge results go (default: studio-output beside the scene)");
    cmd->add_option("--preview-width", a->previewWidth, "width of the progressive preview in pixels (default 320)");
    cmd->add_option("--preview-spp", a->previewSpp, "samples per pixel the preview refines to (default: the scene's)");
    cmd->add_option("--threads", a->threads, "render threads (default: all cores)");
    cmd->callback(GuardedCallback(exitCode, [a] { return RunStudio(*a); }));
}

}  // namespace bendrt
