// bendrt matgen PATTERN -o OUT.exr [--size N] [--mm-per-texel X] [--seed S]
//        [--lattice A1X A1Y A2X A2Y] [--bulge TEXELS] [--fold TEXELS] [--noise K] [--texel-noise S]
//        [--boundary linear|shaded] [--contrast-only roughness|specular|height] [--quiet]
// Writes OUT.exr (SVBRDF maps with H and N), OUT.mask.png (foreground coverage), OUT.strokes.png
// (strokes drawn from the mask, for bendrt mask) and OUT.json
// (the true lattice, deformation and region parameters).

#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "materials/procedural/near_regular_pattern.h"
#include "materials/procedural/stroke_scribbles.h"
#include "materials/svbrdf_exr.h"
#include "cli/commands.h"
#include "core/error.h"
#include "core/image_file.h"
#include "core/file_path.h"
#include "renderer/render/progress.h"

namespace bendrt {

namespace {

struct MatgenArgs {
    std::string pattern, output;
    MatgenOptions options;
    std::vector<float> lattice;
    std::string boundary = "linear";
    bool quiet = false;
};

std::string Stem(const std::string &out) {
    std::filesystem::path p(out);
    return (p.parent_path() / p.stem()).string();
}

nlohmann::json Region(const RegionParams &r) {
    return {{"Rd", {r.Rd.r, r.Rd.g, r.Rd.b}}, {"Rs", {r.Rs.r, r.Rs.g, r.Rs.b}}, {"nu", r.nu}, {"nv", r.nv}};
}

// An 8-bit PNG (w x w, `channels` per texel), atomically.
void WritePng8(const std::string &path, int w, int channels, const std::vector<uint8_t> &px, const std::string &what) {
    try {
        WriteImageFile(path, ImageFromBytes(w, w, channels, px.data()));
    } catch (const UserError &e) {
        throw UserError(path + ": cannot write " + what + " (" + e.what() + ")");
    }
}

int RunMatgen(MatgenArgs &a) {
    auto pattern = CreatePattern(a.pattern);
    if (!pattern) {
        std::string names;
        for (const auto &n : MatgenPatterns()) names += (names.empty() ? "" : ", ") + n;
        throw UserError("matgen: unknown pattern \"" + a.pattern + "\" (patterns: " + names + ")");
    }
    if (std::filesystem::path(a.output).extension() != ".exr") throw UserError("matgen: -o must name an .exr file");
    if (!a.lattice.empty()) {
        a.options.customLattice = true;
        a.options.a1 = Vector2f(a.lattice[0], a.lattice[1]);
        a.options.a2 = Vector2f(a.lattice[2], a.lattice[3]);
    }
    a.options.boundary = a.boundary == "shaded" ? MatgenOptions::Boundary::Shaded : MatgenOptions::Boundary::Linear;
    MatgenResult r;
    {
        ProgressReporter progress(a.options.size, "matgen " + a.pattern, a.quiet);
        a.options.progress = [&](int rows) { progress.Update(rows); };
        try {
            r = GenerateNearRegular(*pattern, a.options);
        } catch (const std::invalid_argument &e) {
            throw UserError(std::string("matgen: ") + e.what());
        }
    }
    std::filesystem::path dir = std::filesystem::path(a.output).parent_path();
    if (!dir.empty()) std::filesystem::create_directories(dir);
    std::string stem = Stem(a.output);
    WriteSvbrdfExr(a.output, *r.maps);

    const int w = a.options.size;
    std::vector<uint8_t> mask(r.mask.size());
    for (size_t i = 0; i < mask.size(); ++i) mask[i] = uint8_t(std::lround(r.mask[i] * 255));
    WritePng8(stem + ".mask.png", w, 1, mask, "mask");

    // Strokes as a user would paint them (bendrt mask --strokes): red foreground, blue background.
    // A material too fine for strokes still gets its maps: a warning, and no strokes file.
    std::vector<uint8_t> strokes;
    try {
        ScribbleOptions so;
        so.seed = a.options.seed;
        strokes = DrawScribbles(r.mask, w, w, r.a1, r.a2, so);
    } catch (const std::invalid_argument &e) {
        Warning("matgen: no " + stem + ".strokes.png: " + e.what());
        std::filesystem::remove(stem + ".strokes.png");
    }
    if (!strokes.empty()) WritePng8(stem + ".strokes.png", w, 3, strokes, "strokes");

    const Deformation &d = r.deformation;
    nlohmann::json j = {
        {"pattern", a.pattern},
        {"size", w},
        {"mmPerTexel", a.options.mmPerTexel},
        {"seed", a.options.seed},
        {"texelNoise", a.options.texelNoise},
        {"boundary", a.boundary},
        {"contrastOnly", a.options.contrastOnly},
        {"lattice", {{"a1", {r.a1.x, r.a1.y}}, {"a2", {r.a2.x, r.a2.y}}, {"units", "texels"}}},
        {"deformation",
         {{"model", "texel x shows the undeformed pattern at x + bulge(x) + fold(x)"},
          {"bulge", {{"center", {d.bulgeCenter.x, d.bulgeCenter.y}}, {"sigma", d.bulgeSigma},
                     {"amplitude", d.bulgeAmplitude},
                     {"formula", "amplitude * exp(-|x-center|^2 / (2 sigma^2)) * (x-center) / sigma"}}},
          {"fold", {{"normal", {d.foldNormal.x, d.foldNormal.y}}, {"offset", d.foldOffset}, {"width", d.foldWidth},
                    {"amplitude", d.foldAmplitude},
                    {"formula", "amplitude * (1 + tanh((x.normal - offset) / width)) / 2 * (-normal.y, normal.x)"}}}}},
        {"foreground", Region(r.foreground)},
        {"background", Region(r.background)},
        {"files", {{"svbrdf", std::filesystem::path(a.output).filename().string()},
                   {"mask", std::filesystem::path(stem).filename().string() + ".mask.png"},
                   {"strokes", std::filesystem::path(stem).filename().string() + ".strokes.png"}}}};
    WriteAtomically(stem + ".json", [&](const std::string &tmp) {
        std::ofstream out(tmp);
        out << j.dump(2) << "\n";
        if (!out) throw UserError(stem + ".json: cannot write");
    });
    if (!a.quiet)
        std::cerr << "bendrt: wrote " << a.output << ", " << stem << ".mask.png, " << stem << ".strokes.png, " << stem << ".json (" << w << "x" << w
                  << ", " << a.options.mmPerTexel << " mm/texel)\n";
    return 0;
}

}  // namespace

void AddMatgenCommand(CLI::App &app, int *exitCode) {
    auto a = std::make_shared<MatgenArgs>();
    CLI::App *cmd = app.add_subcommand("matgen", "Generate a procedural near-regular SVBRDF with ground-truth mask");
    cmd->add_option("pattern", a->pattern, "mesh | knit | steel | leather | tiles | bricks")->required();
    cmd->add_option("-o,--output", a->output, "output SVBRDF EXR (OUT.mask.png and OUT.json are written beside it)")
        ->required();
    cmd->add_option("--size", a->options.size, "width = height in texels (default 256)");
    cmd->add_option("--mm-per-texel", a->options.mmPerTexel, "physical texel size (default 0.1)");
    cmd->add_option("--seed", a->options.seed, "noise and deformation seed (default 1)");
    cmd->add_option("--lattice", a->lattice, "lattice vectors A1X A1Y A2X A2Y in texels (default: the pattern's)")
        ->expected(4)
        ->allow_extra_args(false);
    cmd->add_option("--bulge", a->options.bulge, "bulge amplitude in texels (default size/40; 0 = none)");
    cmd->add_option("--fold", a->options.fold, "fold amplitude in texels (default size/64; 0 = none)");
    cmd->add_option("--noise", a->options.noise, "noise scale factor (default 1; 0 = none)");
    cmd->add_option("--texel-noise", a->options.texelNoise,
                    "relative deviation of independent per-texel noise on every channel (default 0)");
    cmd->add_option("--boundary", a->boundary, "linear (default: parameters mix by coverage) | shaded (smoothstep of "
                                              "coverage, darkened where the relief slopes)")
        ->check(CLI::IsMember({"linear", "shaded"}));
    cmd->add_option("--contrast-only", a->options.contrastOnly,
                    "roughness | specular | height: the regions differ only in that channel")
        ->check(CLI::IsMember({"roughness", "specular", "height"}));
    cmd->add_flag("--quiet", a->quiet, "no progress bar or summary");
    cmd->callback(GuardedCallback(exitCode, [a] { return RunMatgen(*a); }));
}

}  // namespace bendrt
