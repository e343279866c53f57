// Build tool: fits the RGB-to-spectrum coefficient table of each colour space (see
// core/rgb_to_spectrum.h) and writes it as raw little-endian floats, which the library embeds.
// usage: bendrt_make_rgb_spectrum_tables OUT.bin
#include <tbb/parallel_for.h>

#include <cstdio>
#include <vector>

#include "core/color_space.h"

int main(int argc, char **argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s OUT.bin\n", argv[0]);
        return 2;
    }
    using namespace bendrt;
    // Every named space's table, one after another in RGBColorSpace::All()'s order.
    std::vector<float> table;
    std::vector<double> worst;
    for (const RGBColorSpace *cs : RGBColorSpace::All()) {
        const size_t at = table.size();
        table.resize(at + kRGBToSpectrumTableFloats);
        worst.push_back(ComputeRGBToSpectrumTable(cs->FitTarget(), table.data() + at,
                                                  [](int n, const std::function<void(int)> &body) {
                                                      tbb::parallel_for(0, n, [&](int i) { body(i); });
                                                  }));
    }
    std::string tmp = std::string(argv[1]) + ".tmp";
    FILE *f = std::fopen(tmp.c_str(), "wb");
    if (!f || std::fwrite(table.data(), sizeof(float), table.size(), f) != table.size() || std::fclose(f) != 0) {
        std::fprintf(stderr, "%s: cannot write\n", tmp.c_str());
        return 1;
    }
    if (std::rename(tmp.c_str(), argv[1]) != 0) {
        std::fprintf(stderr, "%s: cannot rename\n", argv[1]);
        return 1;
    }
    for (size_t i = 0; i < worst.size(); ++i)
        std::printf("%s: %d^3 x 3 entries, worst CIELAB residual %.3g\n", RGBColorSpace::All()[i]->Name().c_str(),
                    kRGBToSpectrumRes, worst[i]);
    return 0;
}
