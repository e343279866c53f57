#include "studio/studio_server.h"

// The session (and Eigen, through the renderer) before cpp-httplib: httplib.h includes
// <resolv.h>, whose `_res` macro breaks Eigen's parameter names.
#include "studio/studio_session.h"

#include <httplib.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "studio/access_guard.h"
#include "studio/bounded_thread_pool.h"
#include "studio/studio_page.h"
#include "studio/studio_session.h"

namespace bendrt {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::atomic<bool> gStop{false};
extern "C" void OnStopSignal(int) { gStop = true; }

constexpr size_t kWorkerThreads = 8;  // event-stream pages hold one each (at most EventStream::kSubscriberLimit)
constexpr size_t kQueuedConnections = 64;
constexpr size_t kMaxBody = 32u << 20;  // strokes PNGs of 4K textures fit

void SendJson(httplib::Response &res, const json &j, int status = 200) {
    res.status = status;
    res.set_header("Cache-Control", "no-store");
    res.set_content(j.dump(), "application/json");
}

void SendPng(httplib::Response &res, std::string png) {
    res.set_header("Cache-Control", "no-store");
    res.set_content(std::move(png), "image/png");
}

std::string Param(const httplib::Request &req, const char *name) {
    if (!req.has_param(name)) throw StudioError(400, std::string("missing query parameter \"") + name + "\"", name);
    return req.get_param_value(name);
}

json Body(const httplib::Request &req) {
    try {
        return json::parse(req.body);
    } catch (const json::exception &e) {
        throw StudioError(400, std::string("the request body is not JSON: ") + e.what());
    }
}

// Every handler's errors as the page reads them: {"error", "parameter", "edit"} with the status.
httplib::Server::Handler Guard(std::function<void(const httplib::Request &, httplib::Response &)> f) {
    return [f = std::move(f)](const httplib::Request &req, httplib::Response &res) {
        try {
            f(req, res);
        } catch (const StudioError &e) {
            SendJson(res, {{"error", e.what()}, {"parameter", e.Parameter()}, {"edit", e.Edit()}}, e.Status());
        } catch (const UserError &e) {
            std::string text;
            for (const auto &m : e.Messages()) text += (text.empty() ? "" : "\n") + m;
            SendJson(res, {{"error", text}, {"parameter", ""}, {"edit", -1}}, 400);
        } catch (const std::exception &e) {
            SendJson(res, {{"error", std::string("internal error: ") + e.what()}, {"parameter", ""}, {"edit", -1}}, 500);
        }
    };
}

std::string ReadWhole(const fs::path &p) {
    std::ifstream f(p, std::ios::binary);
    std::ostringstream s;
    s << f.rdbuf();
    return s.str();
}

void Routes(httplib::Server &svr, StudioSession &session, const std::string &token, std::atomic<bool> &stopping) {
    svr.set_pre_routing_handler([token](const httplib::Request &req, httplib::Response &res) {
        const std::string given = req.has_header("X-Bendrt-Token") ? req.get_header_value("X-Bendrt-Token")
                                  : req.has_param("token")          ? req.get_param_value("token")
                                                                    : std::string();
        if (TokensEqual(given, token)) return httplib::Server::HandlerResponse::Unhandled;
        res.status = 403;
        res.set_content("403: this studio needs its token: open the URL `bendrt studio` printed\n", "text/plain");
        return httplib::Server::HandlerResponse::Handled;
    });
    for (const StudioPageFile &file : StudioPageFiles()) {
        const std::string route = std::string(file.name) == "index.html" ? "/" : "/" + std::string(file.name);
        // The page's own references carry the token ({{token}}: hex digits, nothing to escape).
        std::string content(file.content, file.size);
        for (size_t at; (at = content.find("{{token}}")) != std::string::npos;) content.replace(at, 9, token);
        svr.Get(route, [file, content](const httplib::Request &, httplib::Response &res) {
            res.set_header("Content-Security-Policy",
                           "default-src 'self'; img-src 'self' blob: data:; style-src 'self'; script-src 'self'; connect-src 'self'");
            res.set_header("Cache-Control", "no-store");
            res.set_content(content, file.mime);
        });
    }
    svr.Get("/api/state", Guard([&](const auto &, auto &res) { SendJson(res, session.State()); }));
    svr.Put("/api/edits", Guard([&](const auto &req, auto &res) {
                json body = Body(req);
                SendJson(res, session.SetStack(Param(req, "texture"), body.value("edits", json::array())));
            }));
    svr.Put("/api/unedited", Guard([&](const auto &req, auto &res) {
                SendJson(res, {{"generation", session.SetUnedited(Param(req, "texture"), Body(req).value("unedited", false))}});
            }));
    svr.Get("/api/frame.png", Guard([&](const auto &, auto &res) {
                StudioFrame f = session.LatestFrame();
                if (!f.png) throw StudioError(404, "no preview yet");
                res.set_header("X-Bendrt-Frame", std::to_string(f.id));
                res.set_header("X-Bendrt-Spp", std::to_string(f.spp));
                SendPng(res, *f.png);
            }));
    svr.Get("/api/texture.png", Guard([&](const auto &req, auto &res) { SendPng(res, session.TexturePng(Param(req, "texture"))); }));
    svr.Get("/api/mask.png", Guard([&](const auto &req, auto &res) { SendPng(res, session.MaskPng(Param(req, "name"))); }));
    svr.Post("/api/render", Guard([&](const auto &, auto &res) { SendJson(res, {{"job", session.StartFullRender()}}); }));
    svr.Post("/api/mask", Guard([&](const auto &req, auto &res) {
                 const std::string fallback = req.has_param("fallback") ? req.get_param_value("fallback") : "";
                 SendJson(res, {{"job", session.StartMask(Param(req, "texture"), Param(req, "method"), Param(req, "name"), req.body, fallback)}});
             }));
    svr.Post("/api/judge", Guard([&](const auto &req, auto &res) { SendJson(res, {{"job", session.StartJudge(Body(req))}}); }));
    svr.Get("/api/jobs", Guard([&](const auto &, auto &res) { SendJson(res, session.Jobs()); }));
    svr.Post("/api/save", Guard([&](const auto &req, auto &res) { SendJson(res, session.Save(Body(req).value("path", ""))); }));
    svr.Get("/api/file", Guard([&](const auto &req, auto &res) {
                fs::path p;
                try {
                    p = ConfinedPath(session.Config().outputDir, Param(req, "path"));
                } catch (const UserError &e) {
                    throw StudioError(400, e.what(), "path");
                }
                if (p.extension() != ".png") throw StudioError(400, p.filename().string() + ": only the output's PNG images are served", "path");
                std::error_code ec;
                if (!fs::is_regular_file(p, ec)) throw StudioError(404, p.filename().string() + ": no such file in the output directory", "path");
                SendPng(res, ReadWhole(p));
            }));
    svr.Get("/api/events", [&](const httplib::Request &, httplib::Response &res) {
        auto sub = session.Events().Subscribe(session.LatestFrameEvent());
        if (!sub) {
            SendJson(res, {{"error", "too many open pages"}}, 503);
            return;
        }
        res.set_header("Cache-Control", "no-store");
        res.set_chunked_content_provider(
            "text/event-stream",
            [sub, &stopping](size_t, httplib::DataSink &sink) {
                if (stopping) return false;
                std::optional<std::string> e = sub->Next(500);
                const std::string text = e ? *e : std::string(": keep-alive\n\n");
                if (!sink.is_writable() || !sink.write(text.data(), text.size())) return false;
                return !stopping.load();
            },
            [sub, &session](bool) { session.Events().Unsubscribe(sub); });
    });
}

}  // namespace

int RunStudio(const StudioServerOptions &o) {
    std::unique_ptr<LiveScene> live = LiveScene::Load(o.scene, RenderOptions{});
    StudioConfig config;
    config.scenePath = o.scene;
    config.outputDir = o.outputDir.empty() ? fs::absolute(o.scene).parent_path() / "studio-output" : fs::path(o.outputDir);
    config.outputDir = fs::absolute(config.outputDir);
    config.previewWidth = o.previewWidth;
    config.previewSpp = o.previewSpp;
    config.threads = o.threads;
    if (o.previewWidth < 16 || o.previewWidth > 4096) throw UserError("--preview-width: give 16 to 4096 pixels");

    httplib::Server svr;
    svr.new_task_queue = [] { return new BoundedThreadPool(kWorkerThreads, kQueuedConnections); };
    // SO_REUSEADDR only: httplib's default adds SO_REUSEPORT, with which a second studio on the
    // same port would bind too and the kernel would share the connections between the two.
    svr.set_socket_options([](socket_t sock) {
        int yes = 1;
        setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    });
    svr.set_payload_max_length(kMaxBody);
    svr.set_read_timeout(5, 0);
    svr.set_write_timeout(5, 0);
    svr.set_keep_alive_timeout(5);
    const int port = o.port == 0 ? svr.bind_to_any_port(o.host) : (svr.bind_to_port(o.host, o.port) ? o.port : -1);
    if (port < 0) throw UserError("studio: cannot listen on " + o.host + ":" + std::to_string(o.port) + " (in use? --port 0 picks a free one)");
    if (o.host != "127.0.0.1" && o.host != "localhost" && o.host != "::1")
        Warning("studio: listening on " + o.host + ", not only this machine: anyone who can reach it and has the token can edit and write files in " +
                fs::absolute(o.scene).parent_path().string());

    const std::string token = NewStudioToken();
    StudioSession session(std::move(live), config);
    std::atomic<bool> stopping{false};
    Routes(svr, session, token, stopping);

    const std::string host = o.host.find(':') != std::string::npos ? "[" + o.host + "]" : o.host;
    const std::string url = "http://" + host + ":" + std::to_string(port) + "/?token=" + token;
    std::printf("bendrt studio: %s\n", url.c_str());
    std::printf("  scene %s, preview %dx%d, output %s; Ctrl-C stops\n", o.scene.c_str(), session.PreviewResolution().x,
                session.PreviewResolution().y, config.outputDir.string().c_str());
    std::fflush(stdout);
    if (o.open && std::system(("xdg-open '" + url + "' >/dev/null 2>&1 &").c_str()) != 0)
        Warning("studio: could not open a browser (xdg-open); open the URL above");

    gStop = false;
    auto previousInt = std::signal(SIGINT, OnStopSignal);
    auto previousTerm = std::signal(SIGTERM, OnStopSignal);
    std::thread watcher([&] {
        while (!gStop && !stopping) std::this_thread::sleep_for(std::chrono::milliseconds(50));
        stopping = true;
        svr.stop();
    });
    const bool ok = svr.listen_after_bind();  // returns once stopped; in-flight requests finish first
    stopping = true;
    watcher.join();
    session.Stop();
    std::signal(SIGINT, previousInt);
    std::signal(SIGTERM, previousTerm);
    std::fprintf(stderr, "bendrt studio: stopped\n");
    return ok || gStop ? 0 : 1;
}

}  // namespace bendrt
