// Process start-up (the binary links no slow-loading library; see README "Start-up"):
//   BM_Startup/command:0   `bendrt --version`                       (target ≤ 50 ms)
//   BM_Startup/command:1   `bendrt edit` of a 64² PNG to a PNG       (≤ 50 ms more than 0)
//   BM_Startup/command:2   the same to an EXR
//   BM_Startup/command:3   the same from a JPEG (OpenImageIO: the on-demand library loads)
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "core/image_file.h"

namespace bendrt {
namespace {

const std::string &Input(const char *ext) {
    static std::map<std::string, std::string> paths;
    std::string &p = paths[ext];
    if (p.empty()) {
        p = (std::filesystem::temp_directory_path() / (std::string("bendrt-bench-startup.") + ext)).string();
        ImageFile img;
        img.width = img.height = 64;
        img.channels = 3;
        img.stored = StoredPixels::UInt8;
        img.pixels.resize(64 * 64 * 3);
        for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = float(i % 251) / 250.f;
        WriteImageFile(p, img);
    }
    return p;
}

void BM_Startup(benchmark::State &state) {
    const std::string bin = BENDRT_BINARY, tmp = std::filesystem::temp_directory_path().string();
    const std::string edit = " '\"float cycles_per_texel\" [0.1 0.2] \"float gain\" 1.5' 2>/dev/null";
    std::string cmd;
    switch (state.range(0)) {
    case 0: cmd = bin + " --version >/dev/null"; break;
    case 1: cmd = bin + " edit " + Input("png") + " " + tmp + "/bendrt-bench-out.png bend" + edit; break;
    case 2: cmd = bin + " edit " + Input("png") + " " + tmp + "/bendrt-bench-out.exr bend" + edit; break;
    default: cmd = bin + " edit " + Input("jpg") + " " + tmp + "/bendrt-bench-out.png bend" + edit; break;
    }
    for (auto _ : state) {
        auto t0 = std::chrono::steady_clock::now();
        if (std::system(cmd.c_str()) != 0) {
            state.SkipWithError(("failed: " + cmd).c_str());
            break;
        }
        state.SetIterationTime(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
}

BENCHMARK(BM_Startup)->DenseRange(0, 3)->ArgName("command")->Iterations(10)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace bendrt
