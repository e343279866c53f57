// The studio's background work: the full-size render, masks from strokes, the judge (bendrt
// compare's material- vs image-space comparison and a short turntable), and saving the scene.
#include <unistd.h>

#include <fstream>

#include "core/error.h"
#include "core/file_path.h"
#include "core/image_file.h"
#include "renderer/edits/mask_registry.h"
#include "renderer/edits/stroke_mask_input.h"
#include "renderer/render/compare.h"
#include "renderer/render/render_output.h"
#include "renderer/render/scene_save.h"
#include "renderer/render/turntable.h"
#include "renderer/scene/parser.h"
#include "studio/access_guard.h"
#include "studio/studio_session.h"

namespace bendrt {

using nlohmann::json;
namespace fs = std::filesystem;

namespace {

constexpr int kTurntableFrames = 8;
constexpr int kTurntableSpp = 8;
constexpr size_t kJobsKept = 16;

// A mask or file stem the page names: letters, digits, '-' and '_'.
void CheckName(const std::string &name, const std::string &what) {
    if (name.empty() || name.size() > 64) throw StudioError(400, what + ": give a name of 1 to 64 characters");
    for (char c : name)
        if (!std::isalnum((unsigned char)c) && c != '-' && c != '_')
            throw StudioError(400, what + " \"" + name + "\": use letters, digits, '-' and '_' only");
}

json Metrics(const RegionMetrics &m) {
    return {{"pixels", m.pixels}, {"ssim", m.ssim}, {"psnr", m.psnr ? json(*m.psnr) : json(nullptr)}};
}

// The edit in scene syntax, as `bendrt compare --edit` takes it.
std::string EditText(const EditEntity &e) { return e.type + ParamsText(e.params); }

}  // namespace

fs::path StudioSession::OutputDir() {
    std::error_code ec;
    fs::create_directories(config_.outputDir, ec);
    if (ec) throw UserError(config_.outputDir.string() + ": cannot create the output directory: " + ec.message());
    return config_.outputDir;
}

void StudioSession::PublishJob(const Job &job) {
    events_.Publish("job", json{{"id", job.id},
                                {"kind", job.kind},
                                {"state", job.state},
                                {"stage", job.stage},
                                {"error", job.error},
                                {"result", job.result}}
                               .dump());
}

void StudioSession::JobStage(Job &job, const std::string &stage) {
    {
        std::lock_guard<std::mutex> l(jobsMutex_);
        job.stage = stage;
    }
    PublishJob(job);
}

int StudioSession::StartJob(const std::string &kind, std::function<json(Job &)> body) {
    std::lock_guard<std::mutex> l(jobsMutex_);
    if (stopping_) throw StudioError(409, "the studio is stopping");
    for (auto &[id, j] : jobs_)
        if (j->kind == kind && j->state == "running")
            throw StudioError(409, "a " + kind + " job is running already (job " + std::to_string(id) + ")");
    // Finished jobs beyond the newest kJobsKept are forgotten.
    while (jobs_.size() >= kJobsKept) {
        auto it = std::find_if(jobs_.begin(), jobs_.end(), [](const auto &kv) { return kv.second->state != "running"; });
        if (it == jobs_.end()) break;
        if (it->second->thread.joinable()) it->second->thread.join();
        jobs_.erase(it);
    }
    auto job = std::make_unique<Job>();
    job->id = nextJob_++;
    job->kind = kind;
    job->stage = "starting";
    Job *j = job.get();
    jobs_[j->id] = std::move(job);
    j->thread = std::thread([this, j, body = std::move(body)] {
        json result;
        std::string state = "done", error;
        try {
            result = body(*j);
        } catch (const UserError &e) {
            state = "failed";
            for (const auto &m : e.Messages()) error += (error.empty() ? "" : "\n") + m;
        } catch (const std::exception &e) {
            state = "failed";
            error = e.what();
        }
        {
            std::lock_guard<std::mutex> l(jobsMutex_);
            j->state = state;
            j->error = error;
            j->result = result;
        }
        PublishJob(*j);
    });
    return j->id;
}

json StudioSession::Jobs() {
    std::lock_guard<std::mutex> l(jobsMutex_);
    json list = json::array();
    for (const auto &[id, j] : jobs_)
        list.push_back({{"id", id}, {"kind", j->kind}, {"state", j->state}, {"stage", j->stage}, {"error", j->error}, {"result", j->result}});
    return list;
}

int StudioSession::StartFullRender() {
    return StartJob("render", [this](Job &job) {
        JobStage(job, "rendering " + std::to_string(filmResolution_.x) + "x" + std::to_string(filmResolution_.y) + " at " +
                          std::to_string(sceneSpp_) + " spp");
        RenderedImageFiles r;
        std::map<std::string, std::string> meta;
        const auto start = std::chrono::steady_clock::now();
        {
            SceneChange change(*this);
            RenderOptions o;  // the scene file's own resolution, spp and seed: what `bendrt render` makes
            o.threads = config_.threads;
            o.quiet = true;
            r = live_->Render(o, &cancel_);
            meta = live_->Metadata(o, r.stats);
        }
        if (r.stats.interrupted) throw UserError("the full-size render was cancelled by a change; ask again");
        const fs::path out = OutputDir() / "full.exr";
        WriteImageFiles(*r.film, out.string(), meta);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return json{{"png", "full.png"}, {"exr", out.string()}, {"seconds", seconds}, {"spp", sceneSpp_},
                    {"width", r.film->Bounds().Width()}, {"height", r.film->Bounds().Height()}};
    });
}

int StudioSession::StartMask(const std::string &texture, const std::string &method, const std::string &name,
                             const std::string &strokesPng, const std::string &fallback) {
    CheckName(name, "mask");
    if (!fallback.empty() && fallback != "svm") throw StudioError(400, "mask: fallback \"" + fallback + "\": only \"svm\"", "fallback");
    const MaskType *type = MaskTypeRegistry().Find(method);
    if (!type || !type->strokeMethod)
        throw StudioError(400, "mask: unknown method \"" + method + "\" (methods: " + StrokeMaskTypeList() + ")", "method");
    ImageFile strokes;
    try {
        strokes = DecodePngBytes(strokesPng, "strokes");
    } catch (const UserError &e) {
        throw StudioError(400, e.what(), "strokes");
    }
    {
        std::lock_guard<std::mutex> lock(sceneMutex_);
        if (!live_->Scene().HasEditStack(texture)) throw StudioError(404, "\"" + texture + "\": no editable texture of that name");
    }
    const StrokeMaskMethod m = *type->strokeMethod;
    return StartJob("mask", [=, this](Job &job) {
        JobStage(job, "descriptors of \"" + texture + "\"");
        MaskMaterial material;
        {
            std::lock_guard<std::mutex> lock(sceneMutex_);  // reads the texture, changes nothing
            material = MaskMaterialFrom(*live_->EditStack(texture).base->EditData(), "\"" + texture + "\"");
        }
        const int w = material.features.Width(), h = material.features.Height();
        std::vector<float> bytes(strokes.pixels.size());
        for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = strokes.pixels[i] * 255.f;
        StrokeLabels labels;
        try {
            labels = LabelStrokes(bytes, strokes.width, strokes.height, strokes.channels, w, h);
        } catch (const std::invalid_argument &e) {
            throw UserError(std::string("mask: ") + e.what());
        }
        StrokeMaskOptions options;
        options.progress = [&](const std::string &stage, double seconds, const std::string &summary) {
            char t[32];
            std::snprintf(t, sizeof t, " (%.2f s)", seconds);
            JobStage(job, stage + ": " + summary + t);
        };
        bool cached = false;
        const auto start = std::chrono::steady_clock::now();
        StrokeMaskResult r = CachedStrokeMask(m, material, labels, options, &cached);
        if (cached) JobStage(job, "read from the mask cache");
        if (r.fallback && fallback != "svm")
            throw UserError("mask: pushpins could not build a tile mask: " + *r.fallback +
                            "; nothing set (tick \"fall back to svm\" to use the SVM mask instead)");
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        {
            SceneChange change(*this);
            live_->SetMask(name, MaskImage{w, h, r.alpha});
            maskOrigins_[name] = {method, texture, strokesPng};
            Restart();
        }
        events_.Publish("masks", json{{"name", name}}.dump());
        return json{{"name", name}, {"width", w}, {"height", h}, {"cached", cached}, {"seconds", seconds}, {"warnings", r.warnings}};
    });
}

int StudioSession::StartJudge(const json &request) {
    const std::string texture = request.value("texture", "");
    std::vector<EditEntity> before;
    EditEntity judged;
    std::map<std::string, std::vector<EditEntity>> stacks;
    {
        std::lock_guard<std::mutex> lock(sceneMutex_);
        auto it = stacks_.find(texture);
        if (!live_->Scene().HasEditStack(texture)) throw StudioError(404, "\"" + texture + "\": no editable texture of that name");
        const auto &rows = it == stacks_.end() ? std::vector<StackRow>{} : it->second;
        int k = request.value("edit", -1);
        if (k < 0)  // the last enabled edit
            for (int i = int(rows.size()) - 1; i >= 0 && k < 0; --i)
                if (rows[size_t(i)].enabled) k = i;
        if (k < 0 || k >= int(rows.size()) || !rows[size_t(k)].enabled)
            throw StudioError(400, "judge: \"" + texture + "\" has no enabled edit " + (k < 0 ? "" : std::to_string(k + 1)), "edit");
        for (int i = 0; i < k; ++i)
            if (rows[size_t(i)].enabled) before.push_back(rows[size_t(i)].entity);
        judged = rows[size_t(k)].entity;
        stacks = UneditedOverrides();
        stacks[texture] = before;
    }
    return StartJob("judge", [=, this](Job &job) {
        // The scene as the studio holds it, less the judged edit, in a hidden file beside the
        // scene (its names resolve there), removed when the judge is done.
        const fs::path sceneDir = fs::absolute(config_.scenePath).parent_path();
        const fs::path hidden = sceneDir / (".bendrt-studio-" + std::to_string(getpid()) + "-judge.pbrt");
        std::vector<std::string> written;
        struct Remove {
            std::vector<std::string> *files;
            ~Remove() {
                for (const auto &f : *files) std::remove(f.c_str());
            }
        } remove{&written};
        {
            std::lock_guard<std::mutex> lock(sceneMutex_);
            SaveOptions so;
            so.stacks = stacks;
            written = SaveLiveScene(*live_, hidden.string(), so);
        }
        const SceneDescription desc = ParseSceneFile(hidden.string());
        const fs::path dir = OutputDir() / ("judge-" + std::to_string(job.id));
        fs::create_directories(dir);
        JobStage(job, "compare: rendering A (unedited), B (material space) and C (image space) at " + std::to_string(sceneSpp_) + " spp");
        CompareOptions co;
        co.texture = texture;
        co.edit = EditText(judged);
        co.render.threads = config_.threads;
        co.render.quiet = true;
        CompareResult r = RunComparison(desc, co);
        const int w = r.a->Bounds().Width(), h = r.a->Bounds().Height();
        const std::string rel = "judge-" + std::to_string(job.id) + "/";
        r.a->WritePNG((dir / "a.png").string());
        r.b->WritePNG((dir / "b.png").string());
        WriteSrgbPng((dir / "c.png").string(), w, h, [&](int x, int y) { return r.c[size_t(y) * w + x]; });
        WriteSrgbPng((dir / "ssim.png").string(), w, h, [&](int x, int y) {
            const float s = r.textureMask[size_t(y) * w + x] ? std::clamp(r.ssimMap[size_t(y) * w + x], 0.f, 1.f) : 0.f;
            return RGB(s, s, s);
        });
        json result = {{"edit", co.edit},
                       {"image_edit", r.imageEdit},
                       {"mm_per_pixel", r.mmPerPixel},
                       {"spp", r.spp},
                       {"all", Metrics(r.all)},
                       {"frontal", Metrics(r.frontal)},
                       {"grazing", Metrics(r.grazing)},
                       {"a", rel + "a.png"},
                       {"b", rel + "b.png"},
                       {"c", rel + "c.png"},
                       {"ssim", rel + "ssim.png"}};
        JobStage(job, "compare done (SSIM " + std::to_string(r.all.ssim).substr(0, 6) + "); turntable");
        // A short turntable of the edited scene (the judged edit included) at the preview's size.
        SceneDescription withEdit = desc;
        EditEntity e = judged;
        withEdit.edits.push_back(e);
        RenderOptions o;
        o.resolution = previewResolution_;
        o.spp = kTurntableSpp;
        o.threads = config_.threads;
        o.quiet = true;
        TurntableSpec spec;
        spec.frames = kTurntableFrames;
        json frames = json::array();
        for (int i = 0; i < kTurntableFrames; ++i) {
            if (stopping_) throw UserError("the studio stopped");
            if (i == 0) {
                RenderScene first(withEdit, o);
                spec.center = (first.WorldBounds().pMin + first.WorldBounds().pMax) * 0.5f;
            }
            RenderScene scene(TurntableFrame(withEdit, spec, i), o);
            RenderedImageFiles f = RenderFilm(scene, o.threads, true, nullptr);
            char name[32];
            std::snprintf(name, sizeof name, "frame_%02d.png", i);
            f.film->WritePNG((dir / name).string());
            frames.push_back(rel + name);
            JobStage(job, "turntable frame " + std::to_string(i + 1) + "/" + std::to_string(kTurntableFrames));
        }
        result["frames"] = frames;
        return result;
    });
}

json StudioSession::Save(const std::string &name) {
    const fs::path sceneDir = fs::absolute(config_.scenePath).parent_path();
    fs::path target;
    try {
        target = ConfinedPath(sceneDir, name);
    } catch (const UserError &e) {
        throw StudioError(400, std::string("save: ") + e.what(), "path");
    }
    if (target.extension() != ".pbrt") throw StudioError(400, "save: " + name + ": give a .pbrt name", "path");
    if (target.parent_path() != sceneDir)
        throw StudioError(400, "save: " + name + ": the scene's file names resolve against " + sceneDir.string() + "; save it there", "path");
    std::lock_guard<std::mutex> lock(sceneMutex_);
    SaveOptions so;
    so.stacks = UneditedOverrides();
    std::vector<std::string> extra;
    for (const auto &entry : maskOrigins_) {
        const std::string &mask = entry.first;  // (not a structured binding: the lambda below reads it)
        const MaskOrigin &origin = entry.second;
        const std::string strokes = target.stem().string() + "." + mask + ".strokes.png";
        WriteAtomically((sceneDir / strokes).string(), [&](const std::string &tmp) {
            std::ofstream f(tmp, std::ios::binary);
            f << origin.strokesPng;
            if (!f.flush()) throw UserError(strokes + ": cannot write the strokes");
        });
        extra.push_back((sceneDir / strokes).string());
        so.maskNotes[mask] = "made in bendrt studio by " + origin.method + " from " + strokes + "; to compute it again: Mask \"" +
                             mask + "\" \"" + origin.method + "\" \"string texture\" \"" + origin.texture +
                             "\" \"string strokes\" \"" + strokes + "\"";
    }
    std::vector<std::string> written;
    try {
        written = SaveLiveScene(*live_, target.string(), so);
    } catch (const UserError &e) {
        throw StudioError(400, e.what(), "path");
    }
    written.insert(written.end(), extra.begin(), extra.end());
    return json{{"files", written}};
}

}  // namespace bendrt
