// bendrt btf info FILE — the header of a UBO2014 BTF file as "key: value" lines:
// format, width, height, lights, views, color_model, components (k per channel), scalar_bytes,
// ppmm, cosine_flag (and, for FMF, dynamic_range_reduction and height_map).
#include <iostream>

#include "materials/btf/ubo2014_file.h"
#include "renderer/cli/commands.h"
#include "renderer/core/error.h"

namespace bendrt {

namespace {

int RunInfo(const std::string &path) {
    try {
        BtfFile b = ReadBtfFile(path);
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
    } catch (const std::exception &e) {
        return ReportUserError(e);
    }
}

}  // namespace

void AddBtfCommand(CLI::App &app, int *exitCode) {
    CLI::App *btf = app.add_subcommand("btf", "UBO2014 BTF files (DFMF, FMF)");
    btf->require_subcommand(1);
    auto path = std::make_shared<std::string>();
    CLI::App *info = btf->add_subcommand("info", "Print a BTF file's header as key: value lines");
    info->add_option("file", *path, "the .btf file")->required();
    info->callback([path, exitCode] { *exitCode = RunInfo(*path); });
}

}  // namespace bendrt
