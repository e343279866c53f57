// bendrt btf info FILE — the header of a UBO2014 BTF file as "key: value" lines:
//   format, width, height, lights, views, color_model, components (k per channel),
//   scalar_bytes, ppmm, cosine_flag (and, for FMF, dynamic_range_reduction and height_map).
// bendrt btf slice FILE (--light L --view V | --light-dir θ φ --view-dir θ φ) -o OUT.exr [--raw] — one texture.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <iostream>
#include <sstream>

#include "materials/btf/btf_image_set.h"
#include "materials/btf/dfmf_btf.h"
#include "materials/textures/image.h"
#include "materials/btf/ubo2014_file.h"
#include "core/parse_integer.h"
#include "core/file_path.h"
#include "cli/edit_cli.h"
#include "renderer/edits/edit_registry.h"
#include "renderer/scene/parser.h"
#include "renderer/bake/btf_baker.h"
#include "renderer/render/progress.h"
#include "materials/svbrdf_exr.h"
#include "cli/commands.h"
#include "core/error.h"

namespace bendrt {

namespace {

int RunInfo(const std::string &path) {
    BtfFile b = ReadBtfFile(path, BtfRead::HeadersOnly);
    const bool dfmf = b.format == BtfFormat::DFMF;
    std::cout << "format: " << (dfmf ? "DFMF" : "FMF") << " (" << b.signature << ")\n";
    std::cout << "width: " << b.width << "\nheight: " << b.height << "\n";
    std::cout << "lights: " << b.lights.size() << "\nviews: " << b.views.size() << "\n";
    std::cout << "color_model: " << (dfmf ? b.colorModel : 0) << "\n";
    std::cout << "components:";
    if (dfmf)
        for (const auto &c : b.channels) std::cout << " " << c.k;
    else
        std::cout << " " << b.fmf.k;
    std::cout << "\nscalar_bytes: " << (dfmf ? b.channels[0].scalarSize : b.fmf.scalarSize) << "\n";
    std::cout << "ppmm: " << b.meta.ppmm << "\ncosine_flag: " << b.meta.cosineFlag << "\n";
    std::cout << "channels:";
    for (const auto &n : b.meta.channelNames) std::cout << " " << n;
    std::cout << "\nmeta_version: " << b.meta.version << "\n";
    if (!dfmf) {
        std::cout << "dynamic_range_reduction: " << b.dynamicRangeReduction << "\n";
        std::cout << "height_map: " << b.heightMapWidth << "x" << b.heightMapHeight << "\n";
    }
    return 0;
}

struct SliceArgs {
    std::string file, output;
    int light = -1, view = -1;
    std::vector<double> lightDir, viewDir;  // θ φ in degrees
    bool raw = false;
};

Vector3f DirectionOf(const std::vector<double> &thetaPhi, const char *option) {
    if (thetaPhi.size() != 2) throw UserError(std::string(option) + ": expected two angles θ φ in degrees");
    const double t = thetaPhi[0] * std::numbers::pi / 180, p = thetaPhi[1] * std::numbers::pi / 180;
    if (!(thetaPhi[0] >= 0 && thetaPhi[0] <= 90) || !std::isfinite(thetaPhi[1]))
        throw UserError(std::string(option) + ": θ must be within [0, 90] degrees and φ finite");
    return Vector3f(float(std::sin(t) * std::cos(p)), float(std::sin(t) * std::sin(p)), float(std::cos(t)));
}

// The decoded texture of one light/view pair: linear RGB (negatives clamped, never the top),
// row 0 = file row y = 0; with --raw the three stored channels d0, d1, d2 instead.
int RunSlice(const SliceArgs &a) {
    const bool byIndex = a.light >= 0 || a.view >= 0, byDir = !a.lightDir.empty() || !a.viewDir.empty();
    if (byIndex == byDir || (byIndex && (a.light < 0 || a.view < 0)) || (byDir && (a.lightDir.empty() || a.viewDir.empty())))
        throw UserError("btf slice: give either --light L --view V (measured indices) or --light-dir θ φ --view-dir θ φ (degrees)");
    if (byDir && a.raw) throw UserError("--raw: only with --light/--view (the stored channels of a measured pair)");
    std::shared_ptr<DfmfBtf> loaded = DfmfBtf::Load(a.file);
    const DfmfBtf &btf = *loaded;
    if (byDir) {
        const Vector3f wi = DirectionOf(a.lightDir, "--light-dir"), wo = DirectionOf(a.viewDir, "--view-dir");
        std::vector<RGB> s = btf.Slice(wi, wo);
        std::vector<float> px(s.size() * 3);
        for (size_t i = 0; i < s.size(); ++i) px[i * 3] = s[i].r, px[i * 3 + 1] = s[i].g, px[i * 3 + 2] = s[i].b;
        WriteFloatImage(a.output, btf.Width(), btf.Height(), 3, px.data(), {}, btf.MmPerTexel());
        return 0;
    }
    if (a.light < 0 || a.light >= btf.NumLights())
        throw UserError("--light " + std::to_string(a.light) + ": the file has lights 0.." + std::to_string(btf.NumLights() - 1));
    if (a.view < 0 || a.view >= btf.NumViews())
        throw UserError("--view " + std::to_string(a.view) + ": the file has views 0.." + std::to_string(btf.NumViews() - 1));
    const int w = btf.Width(), h = btf.Height();
    std::vector<float> px(size_t(w) * h * 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float d[3];
            if (a.raw) {
                btf.Stored(a.light, a.view, x, y, d);
            } else {
                RGB c = btf.Sample(a.light, a.view, x, y);
                d[0] = c.r;
                d[1] = c.g;
                d[2] = c.b;
            }
            for (int c = 0; c < 3; ++c) px[(size_t(y) * w + x) * 3 + c] = d[c];
        }
    WriteFloatImage(a.output, w, h, 3, px.data(),
                    a.raw ? std::vector<std::string>{"d0", "d1", "d2"} : std::vector<std::string>{}, btf.MmPerTexel());
    return 0;
}

struct BtfEditArgs {
    std::string in, out;
    CliEditArgs edit;
};

// bendrt btf edit IN.btf OUT.btf OP 'PARAMS' [--mask M.png]: the operator on the eigen-textures.
int RunBtfEdit(const BtfEditArgs &a) {
    std::shared_ptr<DfmfBtf> btf = DfmfBtf::Load(a.in);
    if (btf->File().format != BtfFormat::DFMF) throw UserError(a.in + ": only DFMF files can be written back (this is FMF)");
    EditedData r = RunCliEdit(*btf, a.edit);
    std::filesystem::path dir = std::filesystem::path(a.out).parent_path();
    if (!dir.empty()) std::filesystem::create_directories(dir);
    static_cast<const DfmfBtf &>(*r.data).WriteDfmf(a.out);
    return 0;
}

struct BakeArgs {
    std::string svbrdf, output, components = "100,51,51";
    BakeOptions options;
    bool quiet = false;
};

// "100,51,51" -> three positive counts (Y, U, V).
std::vector<uint32_t> ParseComponents(const std::string &text) {
    std::stringstream cs(text);
    std::string item;
    std::vector<uint32_t> k;
    while (std::getline(cs, item, ',')) {
        std::optional<int> v = ParseInteger(item);
        if (!v || *v <= 0) throw UserError("--components: \"" + item + "\" is not a positive count");
        k.push_back(uint32_t(*v));
    }
    if (k.size() != 3) throw UserError("--components: three counts (Y, U, V) expected, got \"" + text + "\"");
    return k;
}

struct CompressArgs {
    std::string dir, output, index, components = "100,51,51";
    float mmPerTexel = 0;
    bool quiet = false;
};

// bendrt btf compress DIR -o OUT.btf [--components 100,51,51] [--index index.json] [--mm-per-texel X]
int RunCompress(const CompressArgs &a) {
    auto k = ParseComponents(a.components);
    auto images = a.index.empty() ? ScanBonnDirectory(a.dir) : ReadImageSetIndex(a.index);
    if (!a.quiet) std::fprintf(stderr, "btf compress: %zu images\n", images.size());
    auto r = CompressImageSet(images, k, a.mmPerTexel, [&](int pass) {
        if (!a.quiet) std::fprintf(stderr, "  pass %d/4 over the images\n", pass);
    });
    std::filesystem::path dir = std::filesystem::path(a.output).parent_path();
    if (!dir.empty()) std::filesystem::create_directories(dir);
    WriteDfmfFile(a.output, r.btf);
    const char *names[3] = {"Y", "U", "V"};
    for (int c = 0; c < 3; ++c)
        std::printf("channel %s: k = %u, relative reconstruction error %g\n", names[c], r.btf.channels[c].k, r.relativeError[c]);
    std::printf("%s: %u lights x %u views, %ux%u texels\n", a.output.c_str(), unsigned(r.btf.lights.size()),
                unsigned(r.btf.views.size()), r.btf.width, r.btf.height);
    return 0;
}

struct ExportArgs {
    std::string file, dir;
    std::vector<int> lights, views;
};

int RunExport(const ExportArgs &a) {
    auto files = ExportImageSet(*DfmfBtf::Load(a.file), a.dir, a.lights, a.views);
    std::printf("%s: %zu images (tl{θ}_pl{φ}_tv{θ}_pv{φ}.exr, linear RGB)\n", a.dir.c_str(), files.size());
    return 0;
}

// bendrt btf bake SVBRDF.exr -o OUT.btf [--size N] [--components 100,51,51] [--spp S]
//                 [--export-mesh tile.ply] [--quiet]
int RunBake(BakeArgs &a) {
    auto k = ParseComponents(a.components);
    for (int c = 0; c < 3; ++c) a.options.components[c] = k[c];
    auto maps = ReadSvbrdfExr(a.svbrdf);
    BakeResult r;
    {
        ProgressReporter progress(151, "Baking", a.quiet);
        a.options.progress = [&](int views) { progress.Update(views); };
        r = BakeBtf(*maps, a.options);
    }
    std::filesystem::path dir = std::filesystem::path(a.output).parent_path();
    if (!dir.empty()) std::filesystem::create_directories(dir);
    WriteDfmfFile(a.output, r.btf);
    const char *names[3] = {"Y", "U", "V"};
    for (int i = 0; i < 3; ++i)
        std::cout << "channel " << names[i] << ": k = " << r.btf.channels[i].k << ", relative reconstruction error "
                  << r.relativeError[i] << "\n";
    if (!a.quiet) std::cerr << "bendrt: wrote " << a.output << " (" << r.rays << " rays)\n";
    return 0;
}

}  // namespace

void AddBtfCommand(CLI::App &app, int *exitCode) {
    CLI::App *btf = app.add_subcommand("btf", "UBO2014 BTF files (DFMF, FMF)");
    btf->require_subcommand(1);
    auto path = std::make_shared<std::string>();
    CLI::App *info = btf->add_subcommand("info", "Print a BTF file's header as key: value lines");
    info->add_option("file", *path, "the .btf file")->required();
    info->callback(GuardedCallback(exitCode, [path] { return RunInfo(*path); }));
    auto sa = std::make_shared<SliceArgs>();
    CLI::App *slice = btf->add_subcommand("slice", "Write the texture of one light/view pair (measured, or any directions) as an EXR");
    slice->add_option("file", sa->file, "the .btf file")->required();
    slice->add_option("--light", sa->light, "light index, in file order");
    slice->add_option("--view", sa->view, "view index, in file order");
    slice->add_option("--light-dir", sa->lightDir, "light direction θ φ in degrees, interpolated like rendering")->expected(2);
    slice->add_option("--view-dir", sa->viewDir, "view direction θ φ in degrees, interpolated like rendering")->expected(2);
    slice->add_option("-o,--output", sa->output, "output EXR")->required();
    slice->add_flag("--raw", sa->raw, "the stored channels d0 d1 d2 instead of RGB");
    slice->callback(GuardedCallback(exitCode, [sa] { return RunSlice(*sa); }));
    auto ca = std::make_shared<CompressArgs>();
    CLI::App *compress = btf->add_subcommand("compress", "Make a DFMF BTF from per-direction images (Bonn names or an index)");
    compress->add_option("dir", ca->dir, "directory of tl{θ}_pl{φ}_tv{θ}_pv{φ}.{png,exr,jpg} images");
    compress->add_option("-o,--output", ca->output, "output .btf (DFMF, colour model 11)")->required();
    compress->add_option("--components", ca->components, "SVD components for Y,U,V (default 100,51,51)");
    compress->add_option("--index", ca->index, "JSON index {\"images\": [{\"file\", \"light\": [θ, φ], \"view\": [θ, φ]}]}");
    compress->add_option("--mm-per-texel", ca->mmPerTexel, "physical texel size stored in the file");
    compress->add_flag("--quiet", ca->quiet, "no progress on stderr");
    compress->callback(GuardedCallback(exitCode, [ca] {
        if (ca->dir.empty() && ca->index.empty()) throw UserError("btf compress: give the image directory or --index");
        return RunCompress(*ca);
    }));
    auto xa = std::make_shared<ExportArgs>();
    CLI::App *exp = btf->add_subcommand("export", "Write a BTF's decoded slices as images with Bonn names");
    exp->add_option("file", xa->file, "the .btf file")->required();
    exp->add_option("dir", xa->dir, "output directory")->required();
    exp->add_option("--lights", xa->lights, "light indices (default: all)");
    exp->add_option("--views", xa->views, "view indices (default: all)");
    exp->callback(GuardedCallback(exitCode, [xa] { return RunExport(*xa); }));
    auto ea = std::make_shared<BtfEditArgs>();
    CLI::App *edit = btf->add_subcommand("edit", "Apply an edit operator (" + EditOperatorRegistry().NameList() +
                                                     ") to a DFMF file's eigen-textures");
    edit->add_option("input", ea->in, "input .btf (DFMF)")->required();
    edit->add_option("output", ea->out, "output .btf (DFMF)")->required();
    AddEditOptions(edit, ea->edit);
    edit->callback(GuardedCallback(exitCode, [ea] { return RunBtfEdit(*ea); }));
    auto ba = std::make_shared<BakeArgs>();
    CLI::App *bake = btf->add_subcommand("bake", "Bake a DFMF BTF from an SVBRDF's height field and maps");
    bake->add_option("svbrdf", ba->svbrdf, "SVBRDF EXR with an H channel (e.g. from bendrt matgen)")->required();
    bake->add_option("-o,--output", ba->output, "output .btf (DFMF, colour model 11)")->required();
    bake->add_option("--size", ba->options.size, "BTF width = height in texels (default 64)");
    bake->add_option("--components", ba->components, "SVD components for Y,U,V (default 100,51,51)");
    bake->add_option("--spp", ba->options.spp, "rays per texel and direction pair (default 1)");
    bake->add_option("--export-mesh", ba->options.exportMesh, "also write the tile's height-field mesh (PLY, mm)");
    bake->add_flag("--quiet", ba->quiet, "no progress bar or summary");
    bake->callback(GuardedCallback(exitCode, [ba] { return RunBake(*ba); }));
}

}  // namespace bendrt
