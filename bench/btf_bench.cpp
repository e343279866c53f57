// BTF benchmarks (figures for the closing notes):
//   BM_BtfLoad           DfmfBtf::Load of a random UBO2014-size DFMF (400x400, 151x151,
//                        k = 100/64/64, half): seconds, file MB, resident MB after it and
//                        its peak during it (peak_over_file, target ≤ 1.3x the file)
//   BM_BtfReadHeaders    ReadBtfFile(HeadersOnly) of that file (what `bendrt btf info` reads)
//   BM_BtfInfoProcess    `bendrt btf info` of that file, the whole process (target ≤ 50 ms)
//   BM_BtfReadFull       ReadBtfFile of that file (mmap + parallel half conversion to float: what
//                        the compressor and the tests read; rendering and editing use Load)
//   BM_NumpyPeer         the peer: python3 numpy fromfile(float16) + astype(float32) of the same
//                        file, interpreter start included (target: BM_BtfLoad no slower)
//   BM_NumpyEditPeer     the same, then converted back to half and written (target:
//                        BM_BtfEditProcess/basis:0 within 1.2x)
//   BM_BtfEval/lights:N  evaluations per second per core at random texels and directions, N light
//                        directions per shading point (Prepare once, then N Evals; a path tracer
//                        does 2: the light sample and the BSDF sample). Target ≥ 2 M/s at N = 2.
//   BM_DirectionLookup   barycentric weights over the Dome 1 directions (151 + the virtual ring)
//                        at cosine-distributed directions: three per shading point; coherent:1
//                        in runs of 16 close directions with the last triangle as the hint
//   BM_BtfSphereRender   scenes/btf-sphere.pbrt at 16 spp: material 0 diffuse, 1 the baked BTFs,
//                        2 the UBO2014-size file on both spheres (target: 2 within 1.3x of 0);
//                        "Mrays" shows that the materials' light transport is alike (equal ray
//                        counts): the ratio is the cost of evaluating the BTF
//   BM_BtfEditProcess/basis:B  `bendrt btf edit` of that file end to end (load, bend all 228
//                        eigen-textures "roughen" gain 2, validate, write): B 0 Fourier (target
//                        ≤ 1 s), 6 db6 (≤ 2 s); the process, start-up included
//   BM_BtfBake/<size>    bendrt btf bake of the matgen leather at 64 and 128 texels
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bench/bench_scenes.h"
#include "materials/btf/dfmf_btf.h"
#include "materials/btf/direction_interpolator.h"
#include "materials/btf/dome1_sampling.h"
#include "materials/svbrdf_exr.h"
#include "renderer/bake/btf_baker.h"
#include "core/rng.h"
#include "core/sampling.h"
#include "renderer/film/film.h"
#include "renderer/render/render_loop.h"
#include "renderer/scene/parser.h"

namespace bendrt {
namespace {

const std::string kScenes = std::string(BENDRT_SOURCE_DIR) + "/scenes";

double ResidentMB() {
    std::ifstream in("/proc/self/statm");
    long pages = 0, resident = 0;
    in >> pages >> resident;
    return double(resident) * sysconf(_SC_PAGESIZE) / (1 << 20);
}

const std::string &Ubo2014SizeFile() {
    static const std::string path = [] {
        std::string p = (std::filesystem::temp_directory_path() / "bendrt-bench-ubo2014.btf").string();
        BtfFile b;
        b.views = b.lights = Dome1Directions();
        b.width = b.height = 400;
        b.meta.ppmm = 10;  // 0.1 mm texels, as UBO2014's materials
        const uint32_t ks[3] = {100, 64, 64};
        RNG rng(1);
        for (int c = 0; c < 3; ++c) {
            BtfFactors f;
            f.scalarSize = 2;
            f.k = ks[c];
            f.rows = 151 * 151;
            f.cols = 400 * 400;
            f.S.assign(f.k, 1.f);
            f.U.resize(size_t(f.rows) * f.k);
            f.SxV.resize(size_t(f.cols) * f.k);
            for (float &x : f.U) x = (rng.Uniform() - 0.5f) * 0.1f;
            for (float &x : f.SxV) x = (rng.Uniform() - 0.5f) * 0.1f;
            b.channels.push_back(std::move(f));
        }
        WriteDfmfFile(p, b);
        return p;
    }();
    return path;
}

// The process's peak resident set since the last ResetPeakResident, in MB (VmHWM).
double PeakResidentMB() {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024;  // kB
    return -1;
}

// Linux resets VmHWM to the current resident set on "5" written to clear_refs.
bool ResetPeakResident() {
    std::ofstream out("/proc/self/clear_refs");
    out << "5";
    return bool(out.flush());
}

void BM_BtfLoad(benchmark::State &state) {
    const std::string &path = Ubo2014SizeFile();
    double fileMB = double(std::filesystem::file_size(path)) / (1 << 20), before = 0, after = 0, peak = 0;
    for (auto _ : state) {
        before = ResidentMB();
        const bool reset = ResetPeakResident();
        auto btf = DfmfBtf::Load(path);
        after = ResidentMB();
        peak = reset ? PeakResidentMB() : -1;
        benchmark::DoNotOptimize(btf.get());
    }
    state.counters["file_MB"] = fileMB;
    state.counters["resident_MB"] = after - before;
    state.counters["resident_over_file"] = (after - before) / fileMB;
    // The peak during the load, above what was resident before it (target ≤ 1.3x the file).
    if (peak >= 0) state.counters["peak_over_file"] = (peak - before) / fileMB;
}

void BM_BtfReadHeaders(benchmark::State &state) {
    const std::string &path = Ubo2014SizeFile();
    for (auto _ : state) benchmark::DoNotOptimize(ReadBtfFile(path, BtfRead::HeadersOnly).width);
}

double SecondsOf(const std::string &cmd) {
    auto t0 = std::chrono::steady_clock::now();
    if (std::system(cmd.c_str()) != 0) return -1;
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void BM_BtfInfoProcess(benchmark::State &state) {
    const std::string cmd = std::string(BENDRT_BINARY) + " btf info " + Ubo2014SizeFile() + " >/dev/null";
    for (auto _ : state) state.SetIterationTime(SecondsOf(cmd));
}

void BM_BtfReadFull(benchmark::State &state) {
    const std::string &path = Ubo2014SizeFile();
    for (auto _ : state) benchmark::DoNotOptimize(ReadBtfFile(path).channels.size());
}

// Runs the numpy one-liner `code` (the file's path is `path`), or skips without numpy.
void NumpyPeer(benchmark::State &state, const std::string &code) {
    const std::string cmd = "/usr/bin/python3 -c \"import numpy as np; path = '" + Ubo2014SizeFile() + "'; " + code + "\"";
    for (auto _ : state) {
        double s = SecondsOf(cmd);
        if (s < 0) {
            state.SkipWithError("python3-numpy is not installed");
            break;
        }
        state.SetIterationTime(s);
    }
}

void BM_NumpyPeer(benchmark::State &state) {
    NumpyPeer(state, "a = np.fromfile(path, dtype=np.float16); b = a.astype(np.float32)");
}

// The peer of `btf edit`: read, convert to float, convert back and write the whole file.
void BM_NumpyEditPeer(benchmark::State &state) {
    const std::string out = (std::filesystem::temp_directory_path() / "bendrt-bench-numpy.btf").string();
    NumpyPeer(state, "a = np.fromfile(path, dtype=np.float16); b = a.astype(np.float32); b.astype(np.float16).tofile('" +
                         out + "')");
}

void BM_BtfEval(benchmark::State &state) {
    static std::shared_ptr<DfmfBtf> btf = DfmfBtf::Load(Ubo2014SizeFile());
    const int lights = int(state.range(0));
    RNG rng(2);
    int64_t n = 0;
    BtfShadingPoint sp;
    for (auto _ : state) {
        Vector3f wo = SampleCosineHemisphere({rng.Uniform(), rng.Uniform()});
        btf->Prepare(Point2f(rng.Uniform(), rng.Uniform()), wo, &sp);
        for (int i = 0; i < lights; ++i) {
            Vector3f wi = SampleCosineHemisphere({rng.Uniform(), rng.Uniform()});
            benchmark::DoNotOptimize(btf->Eval(sp, wi));
        }
        n += lights;
    }
    state.counters["evals/s"] = benchmark::Counter(double(n), benchmark::Counter::kIsRate);
    state.SetLabel(FactorKernels());  // which kernels ran (the figures depend on it)
}

void BM_DirectionLookup(benchmark::State &state) {
    const DirectionInterpolator dirs(Dome1Directions());
    const bool coherent = state.range(0) != 0;
    RNG rng(4);
    std::vector<Vector3f> w(4096);
    for (size_t j = 0; j < w.size(); ++j) {
        w[j] = SampleCosineHemisphere({rng.Uniform(), rng.Uniform()});
        if (coherent && j % 16)  // 16 directions 0.1 degree apart, as a pixel's view directions
            w[j] = Normalize(w[j - 1] + 2e-3f * SampleUniformSphere({rng.Uniform(), rng.Uniform()}));
    }
    size_t i = 0;
    int hint = -1;
    for (auto _ : state) benchmark::DoNotOptimize(dirs.Barycentric(w[i++ & 4095], coherent ? &hint : nullptr));
    state.counters["lookups/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_BtfSphereRender(benchmark::State &state) {
    std::string text = bench::ReadText(kScenes + "/btf-sphere.pbrt");
    if (state.range(0) == 2)
        for (const char *f : {"assets/knit.btf", "assets/leather.btf"}) text = bench::ReplaceAll(text, f, Ubo2014SizeFile());
    if (state.range(0) == 0)
        for (const char *m : {"Material \"btf\" \"texture btf\" \"knit\"", "Material \"btf\" \"texture btf\" \"leather\""})
            text = bench::ReplaceAll(text, m, "Material \"diffuse\" \"rgb reflectance\" [0.5 0.4 0.3]");
    bench::RenderTimed(state, ParseSceneString(text, "btf-sphere.pbrt", kScenes), 16);
}

void BM_BtfEditProcess(benchmark::State &state) {
    const std::string out = (std::filesystem::temp_directory_path() / "bendrt-bench-edited.btf").string();
    const std::string params = state.range(0) == 0 ? "\"string band\" \"roughen\" \"float gain\" 2"
                                                   : "\"string band\" \"roughen\" \"float gain\" 2 \"string basis\" "
                                                     "\"wavelet\" \"string wavelet\" \"db6\"";
    const std::string cmd = std::string(BENDRT_BINARY) + " btf edit " + Ubo2014SizeFile() + " " + out + " bend '" +
                            params + "' >/dev/null";
    for (auto _ : state) {
        double s = SecondsOf(cmd);
        if (s < 0) {
            state.SkipWithError("btf edit failed");
            break;
        }
        state.SetIterationTime(s);
    }
    std::filesystem::remove(out);
}

void BM_BtfBake(benchmark::State &state) {
    auto maps = ReadSvbrdfExr(std::string(BENDRT_ASSET_DIR) + "/leather.exr");
    BakeOptions o;
    o.size = int(state.range(0));
    for (auto _ : state) benchmark::DoNotOptimize(BakeBtf(*maps, o).rays);
}

BENCHMARK(BM_BtfLoad)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_BtfReadHeaders)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BtfInfoProcess)->Iterations(5)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BtfReadFull)->Iterations(3)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_NumpyPeer)->Iterations(3)->UseManualTime()->Unit(benchmark::kSecond);
BENCHMARK(BM_NumpyEditPeer)->Iterations(3)->UseManualTime()->Unit(benchmark::kSecond);
BENCHMARK(BM_BtfEval)->Arg(1)->Arg(2)->Arg(8)->ArgName("lights")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_DirectionLookup)->Arg(0)->Arg(1)->ArgName("coherent");
BENCHMARK(BM_BtfSphereRender)->Arg(0)->Arg(1)->Arg(2)->ArgName("material")->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_BtfEditProcess)->Arg(0)->Arg(6)->ArgName("basis")->Iterations(2)->UseManualTime()->Unit(benchmark::kSecond);
BENCHMARK(BM_BtfBake)->Arg(64)->Arg(128)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
}  // namespace bendrt
