// bendrt nanovdb info FILE.nvdb [--grid NAME ...]
// bendrt nanovdb convert SCENE.pbrt --medium NAME -o OUT.nvdb
// NanoVDB files for pbrt-v4's "nanovdb" medium. `info` prints each grid's bounds, value range
// and a centre sample. `convert` writes a scene's "uniformgrid" medium as a NanoVDB file: its
// "density" (and "temperature") samples become float grids whose index-to-world map puts voxel
// (i, j, k) at the sample's cell centre in the box p0-p1 (cubic cells only, as NanoVDB's maps
// are uniform), so the same scene with `"string type" "nanovdb" "string filename" OUT` renders
// the same medium, through bendrt or pbrt-v4 alike.
#include <cmath>
#include <iostream>

#include "cli/commands.h"
#include "core/error.h"
#include "renderer/media/medium_registry.h"
#include "renderer/media/nanovdb_grid.h"
#include "renderer/scene/parser.h"

namespace bendrt {

namespace {

struct NanoVdbArgs {
    std::string file, medium, output;
    std::vector<std::string> grids{"density", "temperature"};
};

int RunInfo(const NanoVdbArgs &a) {
    int found = 0;
    for (const std::string &name : a.grids) {
        const std::optional<NanoVdbGrid> g = NanoVdbGrid::Read(a.file, name);
        if (!g) continue;
        ++found;
        const Bounds3f w = g->WorldBounds();
        const auto &ib = g->IndexBounds();
        const Point3f centre = (w.pMin + w.pMax) * 0.5f;
        std::cout << "grid \"" << name << "\": " << (g->IsFogVolume() ? "fog volume" : "other class") << ", index ["
                  << ib[0] << " " << ib[1] << " " << ib[2] << "]-[" << ib[3] << " " << ib[4] << " " << ib[5] << "], world ["
                  << w.pMin.x << " " << w.pMin.y << " " << w.pMin.z << "]-[" << w.pMax.x << " " << w.pMax.y << " " << w.pMax.z
                  << "], values " << g->Minimum() << ".." << g->Maximum() << ", at the centre "
                  << g->Sample(g->WorldToIndex(centre)) << "\n";
    }
    if (!found) throw UserError(a.file + ": none of the grids asked for is in the file");
    return kExitOk;
}

int RunConvert(const NanoVdbArgs &a) {
    const SceneDescription scene = ParseSceneFile(a.file);
    auto it = scene.media.find(a.medium);
    if (it == scene.media.end()) throw UserError(a.file + ": no medium named \"" + a.medium + "\"");
    const TransformedEntity &m = it->second;
    if (m.type != "uniformgrid")
        throw UserError(m.loc, "\"" + a.medium + "\": a \"" + m.type + "\" medium; only \"uniformgrid\" media convert");
    const ParameterDictionary &p = m.params;
    int nx, ny, nz;
    CheckGridSize(p, m.loc, &nx, &ny, &nz);
    const Point3f p0 = p.GetOnePoint3f("p0", Point3f(0, 0, 0)), p1 = p.GetOnePoint3f("p1", Point3f(1, 1, 1));
    const float cx = (p1.x - p0.x) / float(nx), cy = (p1.y - p0.y) / float(ny), cz = (p1.z - p0.z) / float(nz);
    if (!(cx > 0 && cy > 0 && cz > 0) || std::abs(cx - cy) > 1e-4f * cx || std::abs(cx - cz) > 1e-4f * cx)
        throw UserError(m.loc, "\"" + a.medium + "\": cells of " + std::to_string(cx) + " x " + std::to_string(cy) + " x " +
                                   std::to_string(cz) + "; NanoVDB's uniform map needs cubic cells");
    std::vector<NanoVdbDenseGrid> grids;
    for (const char *name : {"density", "temperature"}) {
        std::vector<float> v = GridValues(p, name, size_t(nx) * ny * nz);
        if (v.empty()) continue;
        grids.push_back({name, nx, ny, nz, std::move(v), p0 + Vector3f(cx, cx, cx) * 0.5f, cx});
    }
    if (grids.empty()) throw UserError(m.loc, "\"" + a.medium + "\": no \"density\" values");
    WriteNanoVdbFile(a.output, grids);
    std::cout << "wrote " << a.output << " (" << grids.size() << " grid" << (grids.size() > 1 ? "s" : "") << ", " << nx
              << "x" << ny << "x" << nz << ")\n";
    return kExitOk;
}

}  // namespace

void AddNanoVdbCommand(CLI::App &app, int *exitCode) {
    auto a = std::make_shared<NanoVdbArgs>();
    CLI::App *cmd = app.add_subcommand("nanovdb", "Inspect NanoVDB files, or write one from a uniformgrid medium");
    cmd->require_subcommand(1);
    CLI::App *info = cmd->add_subcommand("info", "Print a NanoVDB file's float grids");
    info->add_option("file", a->file, "the .nvdb file")->required();
    info->add_option("--grid", a->grids, "grid names to look for (default: density temperature)");
    info->callback(GuardedCallback(exitCode, [a] { return RunInfo(*a); }));
    CLI::App *convert = cmd->add_subcommand("convert", "Write a scene's uniformgrid medium as a NanoVDB file");
    convert->add_option("scene", a->file, "the scene file")->required();
    convert->add_option("--medium", a->medium, "the medium's name (MakeNamedMedium)")->required();
    convert->add_option("-o,--output", a->output, "the .nvdb file to write")->required();
    convert->callback(GuardedCallback(exitCode, [a] { return RunConvert(*a); }));
}

}  // namespace bendrt
