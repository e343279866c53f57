// `bendrt studio SCENE`: the studio's HTTP server (cpp-httplib, Debian's libcpp-httplib-dev) over
// one StudioSession. Every request needs the token the start-up line prints (403 otherwise);
// the page (studio/page, embedded in the binary) calls the JSON API and listens to its
// server-sent events. Routes are listed in docs/architecture.md ("The studio").
#pragma once
#include <string>

namespace bendrt {

struct StudioServerOptions {
    std::string scene;
    std::string host = "127.0.0.1";
    int port = 8642;  // 0: a free port (the printed URL says which)
    bool open = false;  // open the URL with xdg-open
    std::string outputDir;  // default: studio-output beside the scene
    int previewWidth = 320;
    int previewSpp = 0;
    int threads = 0;
};

// Serves until SIGINT or SIGTERM; returns the exit status (0 after a clean stop). Throws
// UserError for a scene that does not load or a port that cannot be bound.
int RunStudio(const StudioServerOptions &options);

}  // namespace bendrt
