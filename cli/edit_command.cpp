// bendrt edit IN OUT OP 'PARAMS' [--mask M.png] [--mm-per-texel X] [--explain] [--quiet]
// Applies a registered edit operator to a flat image or to SVBRDF maps, with the parameters in
// scene syntax, e.g.
//   bendrt edit in.exr out.exr bend '"string basis" "wavelet" "integer octaves" [2 3] "float gain" 1.5'
// Images: RGB edits act on luminance (chroma kept), one-channel images directly; 8-bit files are
// decoded from sRGB and written back encoded. SVBRDF EXRs (Rd.R ... nv channels) are edited in
// the group named by "string group" (default Rd) and written as SVBRDF EXRs.

#include <filesystem>
#include <iostream>

#include "materials/svbrdf_exr.h"
#include "cli/commands.h"
#include "cli/edit_cli.h"
#include "core/error.h"
#include "core/image_file.h"
#include "core/file_path.h"
#include "renderer/edits/edit_registry.h"
#include "renderer/edits/image_edit_data.h"

namespace bendrt {

namespace {

struct EditArgs {
    std::string in, out;
    CliEditArgs edit;
    float mmPerTexel = 0;
    bool quiet = false;
};

bool IsSvbrdf(const ImageFile &img) {
    for (const char *c : SvbrdfMaps::kRequired)
        if (std::find(img.channelNames.begin(), img.channelNames.end(), c) == img.channelNames.end()) return false;
    return true;
}

int RunEdit(const EditArgs &a) {
    ImageFile img = ReadImageFile(a.in);
    float mm = a.mmPerTexel > 0 ? a.mmPerTexel : img.Float("mmPerTexel", 0.f);
    std::filesystem::path dir = std::filesystem::path(a.out).parent_path();

    if (IsSvbrdf(img)) {
        auto maps = ReadSvbrdfExr(a.in);
        if (a.mmPerTexel > 0) maps->Stack().SetMmPerTexel(a.mmPerTexel);
        EditedData r = RunCliEdit(*maps, a.edit);
        if (!dir.empty()) std::filesystem::create_directories(dir);
        WriteSvbrdfExr(a.out, static_cast<const SvbrdfMaps &>(*r.data));
    } else {
        const int w = img.width, h = img.height, nc = img.channels;
        std::vector<float> &px = img.pixels;
        bool encoded = img.EightOrSixteenBit();
        int colour = nc >= 3 ? 3 : 1;
        TextureStack stack(w, h, mm);
        for (int c = 0; c < colour; ++c) {
            std::vector<float> plane(size_t(w) * h);
            for (size_t i = 0; i < plane.size(); ++i) {
                float v = px[i * nc + c];
                plane[i] = encoded ? SRGBToLinear(v) : v;
            }
            stack.AddPlane("c" + std::to_string(c), std::move(plane));
        }
        EditedData r = RunCliEdit(ImageEditData(std::move(stack)), a.edit);
        const TextureStack &edited = static_cast<const ImageEditData &>(*r.data).Stack();
        std::string ext = std::filesystem::path(a.out).extension().string();
        bool floatOut = ext == ".exr" || ext == ".hdr" || ext == ".tif" || ext == ".tiff" || ext == ".pfm";
        for (int c = 0; c < colour; ++c) {
            auto plane = edited.Plane(c);
            for (size_t i = 0; i < plane.size(); ++i)
                px[i * nc + c] = floatOut ? plane[i] : LinearToSRGB(std::clamp(plane[i], 0.f, 1.f));
        }
        ImageFile out;
        out.width = w;
        out.height = h;
        out.channels = nc;
        out.channelNames = img.channelNames;
        out.pixels = std::move(px);
        out.stored = floatOut ? StoredPixels::Float : StoredPixels::UInt8;
        if (mm > 0) out.floats["mmPerTexel"] = mm;
        WriteImageFile(a.out, out);
    }
    if (!a.quiet) std::cerr << "bendrt: wrote " << a.out << "\n";
    return 0;
}

}  // namespace

void AddEditCommand(CLI::App &app, int *exitCode) {
    auto a = std::make_shared<EditArgs>();
    CLI::App *cmd = app.add_subcommand("edit", "Apply an edit operator (" + EditOperatorRegistry().NameList() +
                                                   ") to an image or SVBRDF maps");
    cmd->add_option("input", a->in, "image or SVBRDF EXR")->required();
    cmd->add_option("output", a->out, "output file")->required();
    AddEditOptions(cmd, a->edit);
    cmd->add_option("--mm-per-texel", a->mmPerTexel, "texel size in mm (else the EXR attribute mmPerTexel)");
    cmd->add_flag("--quiet", a->quiet, "no summary line");
    cmd->callback(GuardedCallback(exitCode, [a] { return RunEdit(*a); }));
}

}  // namespace bendrt
