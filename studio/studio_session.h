// The studio's engine: one LiveScene behind one lock, the studio's edit stacks (edits can be
// disabled, and a texture shown unedited for A/B), a progressive preview that restarts whenever
// anything changes, and background jobs (full-size render, masks from strokes, the judge) whose
// stages are published as events. Requests arrive on the HTTP server's threads; every change of
// the scene is serialised by the lock, and a change cancels the render that holds it.
#pragma once
#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "renderer/render/live_scene.h"
#include "studio/event_stream.h"

namespace bendrt {

// A request the studio refuses: an HTTP status (400 bad parameters, 404 unknown name, 409 busy)
// and the text the page shows (for 400: the CLI's error text), with the parameter it is about.
class StudioError : public std::runtime_error {
  public:
    StudioError(int status, const std::string &message, std::string parameter = "", int edit = -1)
        : std::runtime_error(message), status_(status), parameter_(std::move(parameter)), edit_(edit) {}
    int Status() const { return status_; }
    const std::string &Parameter() const { return parameter_; }
    int Edit() const { return edit_; }

  private:
    int status_;
    std::string parameter_;
    int edit_;
};

struct StudioConfig {
    std::string scenePath;
    std::filesystem::path outputDir;  // full renders, judge results (created when needed)
    int previewWidth = 320;
    int previewSpp = 0;  // the preview stops refining here (0: the scene's pixelsamples)
    int threads = 0;
};

// One preview image: the mean of `spp` samples per pixel, as PNG.
struct StudioFrame {
    uint64_t id = 0, generation = 0;
    int spp = 0, width = 0, height = 0;
    double seconds = 0;  // since the change that started it
    std::shared_ptr<const std::string> png;
};

class StudioSession {
  public:
    StudioSession(std::unique_ptr<LiveScene> live, StudioConfig config);
    ~StudioSession();  // cancels and joins the preview and the jobs

    // Everything the page shows: scene, textures with their stacks, masks, operators' rows.
    nlohmann::json State();
    // Replaces a texture's studio stack ({"op", "enabled", "params": [{"type", "name",
    // "values"}]} each) and applies its enabled edits; on an error nothing changes.
    nlohmann::json SetStack(const std::string &texture, const nlohmann::json &edits);
    // A/B: shows the texture unedited (true) or with its enabled edits. Returns the preview's
    // generation that shows it (frames carry theirs; SetStack's answer too).
    uint64_t SetUnedited(const std::string &texture, bool unedited);

    StudioFrame LatestFrame();
    std::string LatestFrameEvent();  // its "frame" event as SSE text ("" before the first)
    std::string TexturePng(const std::string &texture);  // what strokes are painted on
    std::string MaskPng(const std::string &name);

    // Jobs: each returns its id at once; "job" events report stages, the end, files and results.
    int StartFullRender();
    // Strokes (red foreground, blue background, as `bendrt mask`) on `texture` as a PNG; the
    // mask is set live as `name` when done. Where pushpins finds no lattice the job fails with
    // the reason, unless `fallback` is "svm" (then the SVM mask, with the reason as a warning).
    int StartMask(const std::string &texture, const std::string &method, const std::string &name,
                  const std::string &strokesPng, const std::string &fallback = "");
    int StartJudge(const nlohmann::json &request);  // {texture, edit: index}
    nlohmann::json Jobs();
    // Writes the scene (`name` in the scene's directory) as SaveLiveScene does; returns the files.
    nlohmann::json Save(const std::string &name);

    const StudioConfig &Config() const { return config_; }
    Point2i PreviewResolution() const { return previewResolution_; }  // fixed at start
    EventStream &Events() { return events_; }
    // Stops the preview and every job (Ctrl-C), then waits for them.
    void Stop();

  private:
    struct StackRow {
        EditEntity entity;
        bool enabled = true;
    };
    struct Job {
        int id = 0;
        std::string kind, state = "running", stage, error;
        nlohmann::json result;
        std::thread thread;
    };
    // Takes the scene lock, cancelling the render that holds it (and, while it waits, any render
    // that would start before it).
    class SceneChange {
      public:
        explicit SceneChange(StudioSession &s);

      private:
        StudioSession &s_;
        std::unique_lock<std::mutex> lock_;
    };

    std::vector<EditEntity> EnabledEdits(const std::string &texture) const;  // under the scene lock
    std::vector<EditEntity> Applied(const std::string &texture) const;       // none while shown unedited
    std::map<std::string, std::vector<EditEntity>> UneditedOverrides() const;
    nlohmann::json StackJson(const std::string &texture) const;
    nlohmann::json TextureJson(const std::string &texture) const;
    void PreviewLoop();
    void Restart();  // under the scene lock: the preview starts again from the new scene
    int StartJob(const std::string &kind, std::function<nlohmann::json(Job &)> body);
    void JobStage(Job &job, const std::string &stage);
    void PublishJob(const Job &job);
    std::filesystem::path OutputDir();

    StudioConfig config_;
    std::unique_ptr<LiveScene> live_;
    std::mutex sceneMutex_;  // the live scene, the stacks, the masks' notes
    std::map<std::string, std::vector<StackRow>> stacks_;
    std::set<std::string> unedited_;
    struct MaskOrigin {
        std::string method, texture, strokesPng;
    };
    std::map<std::string, MaskOrigin> maskOrigins_;  // the masks computed here from strokes
    int sceneSpp_ = 1, sceneSeed_ = 0;
    Point2i filmResolution_, previewResolution_;

    // Cancelling: a change sets cancel_ while it waits for the lock and clears it when no other
    // change is waiting.
    std::mutex pendingMutex_;
    int pending_ = 0;
    std::atomic<bool> cancel_{false}, stopping_{false};

    std::mutex frameMutex_;
    std::condition_variable frameCv_;
    uint64_t generation_ = 1, frameId_ = 0;
    std::chrono::steady_clock::time_point changedAt_;
    StudioFrame frame_;
    std::string frameEvent_;
    std::thread preview_;

    std::mutex jobsMutex_;
    std::map<int, std::unique_ptr<Job>> jobs_;
    int nextJob_ = 1;
    EventStream events_;
};

}  // namespace bendrt
