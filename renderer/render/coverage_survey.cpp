#include "renderer/render/coverage_survey.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <regex>
#include <sstream>

#include "core/error.h"
#include "core/file_bytes.h"
#include "renderer/film/film.h"
#include "renderer/render/render_loop.h"
#include "renderer/render/render_scene.h"
#include "renderer/scene/parser.h"

namespace bendrt {

namespace {
// "file.pbrt:12:3: message" -> "message".
std::string WithoutLocation(const std::string &m) {
    static const std::regex loc(R"(^(Warning: |Error: )?[^ ]*:\d+:\d+: )");
    return std::regex_replace(m, loc, "");
}
std::string Shorten(std::string s) {
    if (s.size() > 90) s = s.substr(0, 87) + "...";
    return s;
}
bool IsSceneFile(const std::filesystem::path &p) {
    const std::string name = p.filename().string();
    auto ends = [&](const std::string &suffix) {
        return name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    if (!ends(".pbrt") && !ends(".pbrt.gz")) return false;
    try {
        return ReadFileBytes(p.string()).find("WorldBegin") != std::string::npos;
    } catch (const std::exception &) {
        return false;
    }
}
}  // namespace

std::string ClassifyError(const std::string &message, const ErrorCause &cause) {
    switch (cause.kind) {
    case ErrorKind::UnknownType: return cause.subject;
    case ErrorKind::UnusedParameter: return "parameter \"" + cause.subject + "\" (not read)";
    case ErrorKind::MissingFile: return "missing file";
    case ErrorKind::Other: break;
    }
    return "error: " + Shorten(WithoutLocation(message));
}

std::string ClassifyWarning(const std::string &message) {
    // Counts vary between scenes (sample counts, line numbers): one row per kind of warning.
    static const std::regex number(R"(\b\d+(\.\d+)?\b)");
    return Shorten(std::regex_replace(WithoutLocation(message), number, "N"));
}

int CoverageReport::Rendered() const {
    return int(std::count_if(scenes.begin(), scenes.end(), [](const SceneCoverage &s) { return s.rendered; }));
}

std::string CoverageReport::ToString() const {
    std::ostringstream o;
    for (const auto &s : scenes) {
        o << s.path << ": ";
        if (s.rendered) o << "rendered (" << s.seconds << " s)";
        else o << "blocked by " << (s.blockers.empty() ? "?" : s.blockers[0]) << (s.blockers.size() > 1 ? " (+more)" : "");
        o << "\n";
    }
    auto table = [&](const char *title, const std::map<std::string, int> &m) {
        std::vector<std::pair<std::string, int>> rows(m.begin(), m.end());
        std::stable_sort(rows.begin(), rows.end(), [](const auto &a, const auto &b) { return a.second > b.second; });
        o << "\n| " << title << " | scenes |\n|---|---|\n";
        for (const auto &[k, n] : rows) o << "| " << k << " | " << n << " |\n";
    };
    table("blocking feature", blockerScenes);
    table("warning", warningScenes);
    o << "\nrendered " << Rendered() << " of " << scenes.size() << " scenes\n";
    return o.str();
}

CoverageReport SurveyScenes(const std::string &dir, int threads) {
    namespace fs = std::filesystem;
    if (!fs::is_directory(dir)) throw UserError(dir + ": not a directory");
    std::vector<fs::path> files;
    for (const auto &e : fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied))
        if (e.is_regular_file() && IsSceneFile(e.path())) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    CoverageReport report;
    for (const auto &f : files) {
        SceneCoverage c;
        c.path = fs::relative(f, dir).string();
        std::vector<std::string> warnings;
        SetDiagnosticSink([&](const std::string &line) { warnings.push_back(line); });
        auto t0 = std::chrono::steady_clock::now();
        try {
            SceneDescription desc = ParseSceneFile(f.string());
            RenderOptions opt;
            opt.spp = 1;
            opt.quiet = true;
            opt.crop = std::array<float, 4>{0.45f, 0.55f, 0.45f, 0.55f};
            RenderScene scene(desc, opt);
            const float crop[4] = {scene.CropWindow()[0], scene.CropWindow()[1], scene.CropWindow()[2],
                                   scene.CropWindow()[3]};
            Film film(scene.Resolution(), crop);
            RenderImage(scene, film, threads, true);
            c.rendered = true;
        } catch (const UserError &e) {
            for (size_t i = 0; i < e.Messages().size(); ++i) {
                std::string b = ClassifyError(e.Messages()[i], e.Causes()[i]);
                if (std::find(c.blockers.begin(), c.blockers.end(), b) == c.blockers.end()) c.blockers.push_back(b);
            }
        } catch (const std::exception &e) {
            c.blockers.push_back("error: " + Shorten(e.what()));
        }
        SetDiagnosticSink(nullptr);
        c.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        for (const auto &w : warnings) {
            std::string k = ClassifyWarning(w);
            if (std::find(c.warnings.begin(), c.warnings.end(), k) == c.warnings.end()) c.warnings.push_back(k);
        }
        for (const auto &b : c.blockers) ++report.blockerScenes[b];
        for (const auto &w : c.warnings) ++report.warningScenes[w];
        report.scenes.push_back(std::move(c));
    }
    return report;
}

}  // namespace bendrt
