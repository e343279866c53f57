#include "studio/studio_session.h"

#include <cmath>

#include "core/image_file.h"
#include "editops/edit_operator.h"
#include "renderer/edits/edit_locations.h"
#include "renderer/edits/edit_registry.h"
#include "renderer/edits/mask_registry.h"
#include "renderer/edits/stroke_mask_input.h"

namespace bendrt {

using nlohmann::json;

namespace {

json SpecJson(const EditParamSpec &p) {
    json j = {{"type", p.type}, {"name", p.name}, {"count", p.count}, {"value", p.value},
              {"min", p.min},   {"max", p.max},   {"meaning", p.meaning}};
    json choices = json::array();
    std::string c = p.choices;
    for (size_t b = 0; !c.empty() && b <= c.size();) {
        size_t e = c.find('|', b);
        if (e == std::string::npos) e = c.size();
        choices.push_back(c.substr(b, e - b));
        b = e + 1;
    }
    j["choices"] = choices;
    return j;
}

json ParamJson(const ParsedParameter &p) {
    json values = json::array();
    if (p.type == "string" || p.type == "texture")
        for (const auto &s : p.strings) values.push_back(s);
    else if (p.type == "bool")
        for (bool b : p.bools) values.push_back(b);
    else
        for (double d : p.numbers) values.push_back(d);
    return {{"type", p.type}, {"name", p.name}, {"values", values}};
}

// One parameter from the page: {"type", "name", "values": [...]}, typed as the scene file would be.
ParsedParameter ParamFromJson(const json &j, const FileLoc &loc) {
    ParsedParameter p;
    p.loc = loc;
    if (!j.is_object() || !j.contains("name") || !j["name"].is_string() || !j.contains("type") || !j["type"].is_string())
        throw UserError(loc, "a parameter is {\"type\", \"name\", \"values\"}");
    p.name = j["name"];
    p.type = j["type"];
    json values = j.value("values", json::array());
    if (!values.is_array()) values = json::array({values});
    if (values.empty()) throw UserError(loc, "\"" + p.name + "\": no value");
    for (const auto &v : values) {
        if (p.type == "string" || p.type == "texture") {
            if (!v.is_string()) throw UserError(loc, "\"" + p.name + "\": parameter has type \"" + p.type + "\" but the value is not text");
            p.strings.push_back(v);
        } else if (p.type == "bool") {
            if (!v.is_boolean()) throw UserError(loc, "\"" + p.name + "\": parameter has type \"bool\" but the value is not true or false");
            p.bools.push_back(v);
        } else if (p.type == "float" || p.type == "integer") {
            if (!v.is_number()) throw UserError(loc, "\"" + p.name + "\": parameter has type \"" + p.type + "\" but the value is not a number");
            const double d = v;
            if (!std::isfinite(d)) throw UserError(loc, "\"" + p.name + "\": values must be finite");
            p.numbers.push_back(d);
        } else {
            throw UserError(loc, "\"" + p.name + "\": unknown parameter type \"" + p.type + "\" (float, integer, string, bool)");
        }
    }
    return p;
}

// A UserError from the scene's code as a 400 naming the edit and parameter of the page's stack.
[[noreturn]] void Refuse(const UserError &e, const EditLocations &where) {
    std::string text, parameter;
    int edit = -1;
    for (const auto &m : e.Messages()) {
        std::string p;
        const std::string d = where.Describe(m, &p);
        if (parameter.empty()) parameter = p;
        if (edit < 0 && d.rfind("edit ", 0) == 0) edit = std::atoi(d.c_str() + 5) - 1;
        text += (text.empty() ? "" : "\n") + d;
    }
    throw StudioError(400, text, parameter, edit);
}

}  // namespace

StudioSession::SceneChange::SceneChange(StudioSession &s) : s_(s) {
    {
        std::lock_guard<std::mutex> l(s_.pendingMutex_);
        ++s_.pending_;
        s_.cancel_ = true;
    }
    lock_ = std::unique_lock<std::mutex>(s_.sceneMutex_);
    std::lock_guard<std::mutex> l(s_.pendingMutex_);
    if (--s_.pending_ == 0 && !s_.stopping_) s_.cancel_ = false;
}

StudioSession::StudioSession(std::unique_ptr<LiveScene> live, StudioConfig config)
    : config_(std::move(config)), live_(std::move(live)) {
    const RenderScene &scene = live_->Scene();
    sceneSpp_ = scene.GetSampler().SamplesPerPixel();
    const ParsedParameter *seed = live_->Description().sampler.params.Find("seed");
    sceneSeed_ = seed && !seed->numbers.empty() ? int(seed->numbers[0]) : 0;
    filmResolution_ = scene.Resolution();
    const int w = std::min(config_.previewWidth, filmResolution_.x);
    previewResolution_ = {w, std::max(1, int(std::lround(double(filmResolution_.y) * w / filmResolution_.x)))};
    for (const auto &t : live_->EditableTextures())
        for (const auto &e : live_->EditStack(t).edits) stacks_[t].push_back({e, true});
    changedAt_ = std::chrono::steady_clock::now();
    preview_ = std::thread([this] { PreviewLoop(); });
}

StudioSession::~StudioSession() { Stop(); }

void StudioSession::Stop() {
    {
        std::lock_guard<std::mutex> l(pendingMutex_);
        stopping_ = true;
        cancel_ = true;
    }
    {
        std::lock_guard<std::mutex> l(sceneMutex_);
        frameCv_.notify_all();
    }
    if (preview_.joinable()) preview_.join();
    std::vector<std::thread> threads;
    {
        std::lock_guard<std::mutex> l(jobsMutex_);
        for (auto &[id, job] : jobs_)
            if (job->thread.joinable()) threads.push_back(std::move(job->thread));
    }
    for (auto &t : threads) t.join();
    events_.Close();
}

std::vector<EditEntity> StudioSession::EnabledEdits(const std::string &texture) const {
    std::vector<EditEntity> out;
    if (auto it = stacks_.find(texture); it != stacks_.end())
        for (const auto &row : it->second)
            if (row.enabled) out.push_back(row.entity);
    return out;
}

std::vector<EditEntity> StudioSession::Applied(const std::string &texture) const {
    return unedited_.count(texture) ? std::vector<EditEntity>{} : EnabledEdits(texture);
}

std::map<std::string, std::vector<EditEntity>> StudioSession::UneditedOverrides() const {
    std::map<std::string, std::vector<EditEntity>> o;
    for (const auto &t : unedited_) o[t] = EnabledEdits(t);
    return o;
}

json StudioSession::StackJson(const std::string &texture) const {
    json edits = json::array();
    auto data = live_->EditStack(texture).base->EditData();
    if (auto it = stacks_.find(texture); it != stacks_.end())
        for (const auto &row : it->second) {
            json params = json::array();
            for (const auto &p : row.entity.params.Parameters()) params.push_back(ParamJson(p));
            // How the settings resolve on this texture (bands in cycles/texel, octaves, group,
            // range), as `bendrt edit --explain` prints it; "" for an edit the parser refuses.
            std::string explain;
            try {
                ParameterDictionary p = row.entity.params;
                const bool masked = !p.GetOneString("mask", "").empty();
                explain = ExplainEdit(*data, row.entity.type, p, row.entity.loc, masked, live_->Description().searchDirectory);
            } catch (const UserError &) {
            }
            edits.push_back({{"op", row.entity.type}, {"enabled", row.enabled}, {"params", params}, {"explain", explain}});
        }
    return edits;
}

json StudioSession::TextureJson(const std::string &texture) const {
    const TextureEditStack &st = live_->EditStack(texture);
    auto d = st.base->EditData();
    json groups = json::array();
    for (const auto &g : d->EditGroups()) groups.push_back({{"name", g.name}, {"planes", g.planes.size()}});
    return {{"name", texture},
            {"kind", d->Kind()},
            {"size", {d->Width(), d->Height()}},
            {"mm_per_texel", d->MmPerTexel()},
            {"groups", groups},
            {"edits", StackJson(texture)},
            {"unedited", unedited_.count(texture) > 0}};
}

json StudioSession::State() {
    std::lock_guard<std::mutex> lock(sceneMutex_);
    json textures = json::array();
    for (const auto &t : live_->EditableTextures()) textures.push_back(TextureJson(t));
    std::set<std::string> masks;
    for (const auto &m : live_->Description().masks) masks.insert(m.name);
    for (const auto &m : live_->Changes().masks) masks.insert(m);
    json ops = json::array();
    for (const EditOperator *op : EditOperators()) {
        json params = json::array();
        for (const auto &p : op->params) params.push_back(SpecJson(p));
        ops.push_back({{"name", op->name}, {"linear", op->linear}, {"doc", op->doc}, {"params", params}});
    }
    json common = json::array();
    for (const auto &p : EditCommonParams()) common.push_back(SpecJson(p));
    json methods = json::array();
    for (const MaskType *t : StrokeMaskTypes()) methods.push_back(t->name);
    return {{"scene", config_.scenePath},
            {"resolution", {filmResolution_.x, filmResolution_.y}},
            {"preview", {previewResolution_.x, previewResolution_.y}},
            {"spp", sceneSpp_},
            {"seed", sceneSeed_},
            {"preview_spp", config_.previewSpp > 0 ? config_.previewSpp : sceneSpp_},
            {"textures", textures},
            {"masks", masks},
            {"operators", ops},
            {"common_params", common},
            {"mask_methods", methods}};
}

json StudioSession::SetStack(const std::string &texture, const json &edits) {
    if (!edits.is_array()) throw StudioError(400, "\"edits\" must be a list");
    EditLocations where("<studio>", texture);
    std::vector<StackRow> rows;
    try {
        for (size_t i = 0; i < edits.size(); ++i) {
            const json &e = edits[i];
            StackRow row;
            row.entity.loc = where.Directive(i);
            row.entity.texture = texture;
            if (!e.is_object() || !e.contains("op") || !e["op"].is_string())
                throw UserError(row.entity.loc, "an edit is {\"op\", \"enabled\", \"params\"}");
            row.entity.type = e["op"];
            row.enabled = e.value("enabled", true);
            std::vector<ParsedParameter> params;
            const json ps = e.value("params", json::array());
            for (size_t k = 0; k < ps.size(); ++k) {
                const std::string name = ps[k].is_object() ? ps[k].value("name", "") : "";
                params.push_back(ParamFromJson(ps[k], where.Parameter(i, k, name)));
            }
            row.entity.params = ParameterDictionary(std::move(params));
            rows.push_back(std::move(row));
        }
    } catch (const UserError &e) {
        Refuse(e, where);
    }
    SceneChange change(*this);
    if (!stacks_.count(texture) && !live_->Scene().HasEditStack(texture))
        throw StudioError(404, "\"" + texture + "\": no editable texture of that name");
    std::vector<EditEntity> applied;
    if (!unedited_.count(texture))
        for (const auto &r : rows)
            if (r.enabled) applied.push_back(r.entity);
    try {
        live_->SetEdits(texture, std::move(applied));
    } catch (const UserError &e) {
        Refuse(e, where);
    }
    stacks_[texture] = std::move(rows);
    Restart();
    json t = TextureJson(texture);
    t["generation"] = generation_;
    events_.Publish("stack", json{{"texture", texture}}.dump());
    return t;
}

uint64_t StudioSession::SetUnedited(const std::string &texture, bool unedited) {
    SceneChange change(*this);
    if (!live_->Scene().HasEditStack(texture)) throw StudioError(404, "\"" + texture + "\": no editable texture of that name");
    if (unedited) unedited_.insert(texture);
    else unedited_.erase(texture);
    live_->SetEdits(texture, Applied(texture));
    Restart();
    return generation_;
}

void StudioSession::Restart() {
    ++generation_;
    changedAt_ = std::chrono::steady_clock::now();
    frameCv_.notify_all();
}

StudioFrame StudioSession::LatestFrame() {
    std::lock_guard<std::mutex> l(frameMutex_);
    return frame_;
}

std::string StudioSession::LatestFrameEvent() {
    std::lock_guard<std::mutex> l(frameMutex_);
    return frameEvent_;
}

void StudioSession::PreviewLoop() {
    const int target = config_.previewSpp > 0 ? config_.previewSpp : sceneSpp_;
    std::vector<RGB> sum;
    int spp = 0, pass = 0;
    uint64_t generation = 0;
    while (true) {
        std::unique_lock<std::mutex> lock(sceneMutex_);
        frameCv_.wait(lock, [&] { return stopping_ || generation != generation_ || spp < target; });
        if (stopping_) return;
        if (generation != generation_) {
            generation = generation_;
            sum.assign(size_t(previewResolution_.x) * previewResolution_.y, RGB(0.f));
            spp = pass = 0;
        }
        RenderOptions o;
        o.resolution = previewResolution_;
        o.spp = spp == 0 ? 1 : std::min(spp, target - spp);  // 1, 1, 2, 4, ...: frames at 1, 2, 4, 8 spp
        o.seed = sceneSeed_ + 7919 * pass;  // independent passes
        o.threads = config_.threads;
        o.quiet = true;
        RenderedImageFiles r;
        try {
            r = live_->Render(o, &cancel_);
        } catch (const std::exception &e) {
            events_.Publish("error", json{{"message", e.what()}}.dump());
            spp = target;
            continue;
        }
        const auto startedAt = changedAt_;
        lock.unlock();
        if (r.stats.interrupted) continue;
        const std::vector<RGB> px = r.film->Pixels();
        for (size_t i = 0; i < px.size() && i < sum.size(); ++i) sum[i] += px[i] * float(o.spp);
        spp += o.spp;
        ++pass;
        const int w = previewResolution_.x, h = previewResolution_.y;
        const float inv = 1.f / float(spp);
        auto png = std::make_shared<std::string>(
            EncodePngBytes(SrgbImage(w, h, [&](int x, int y) { return sum[size_t(y) * w + x] * inv; })));
        StudioFrame f;
        {
            std::lock_guard<std::mutex> l(frameMutex_);
            f.id = ++frameId_;
            f.generation = generation;
            f.spp = spp;
            f.width = w;
            f.height = h;
            f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - startedAt).count();
            f.png = std::move(png);
            frame_ = f;
        }
        const std::string data = json{{"id", f.id},         {"generation", f.generation}, {"spp", f.spp}, {"target", target},
                                      {"seconds", f.seconds}, {"width", w},                 {"height", h}}
                                     .dump();
        {
            std::lock_guard<std::mutex> l(frameMutex_);
            frameEvent_ = EventStream::Text("frame", data);
        }
        events_.Publish("frame", data);
    }
}

std::string StudioSession::TexturePng(const std::string &texture) {
    std::lock_guard<std::mutex> lock(sceneMutex_);
    if (!live_->Scene().HasEditStack(texture)) throw StudioError(404, "\"" + texture + "\": no editable texture of that name");
    try {
        const MaskMaterial m = MaskMaterialFrom(*live_->EditStack(texture).base->EditData(), "\"" + texture + "\"");
        const int w = m.features.Width(), h = m.features.Height();
        if (m.colour.size() != size_t(w) * h * 3) throw StudioError(404, "\"" + texture + "\": no colour image to paint on");
        return EncodePngBytes(SrgbImage(w, h, [&](int x, int y) {
            const float *c = &m.colour[(size_t(y) * w + x) * 3];
            return RGB(c[0], c[1], c[2]);
        }));
    } catch (const UserError &e) {
        throw StudioError(400, e.what());
    }
}

std::string StudioSession::MaskPng(const std::string &name) {
    std::shared_ptr<const MaskImage> m;
    {
        SceneChange change(*this);  // a scene Mask may be computed now
        try {
            m = live_->Mask(name);
        } catch (const UserError &e) {
            throw StudioError(404, e.what());
        }
    }
    std::vector<uint8_t> bytes(m->alpha.size());
    for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = uint8_t(std::lround(std::clamp(m->alpha[i], 0.f, 1.f) * 255));
    return EncodePngBytes(ImageFromBytes(m->width, m->height, 1, bytes.data()));
}

}  // namespace bendrt
