// Appearance-bending throughput on UBO2014-size eigen-textures (400 x 400 planes):
//   BM_Bend/<basis>/<planes>   bend on `planes` planes (basis 0 = Fourier, 2 = db2, 6 = db6),
//                              labelled with the wavelet kernels that ran (avx2-fma or portable)
//   BM_BendPortable/<planes>   the db6 bend with the portable wavelet kernels forced
//   BM_RawFftw/<planes>        FFTW r2c + c2r on the same planes: the practical limit
// Thesis figures (200 components, 4-core i5): 0.5 s Fourier, 1.2 s D1, 4.8 s D6.
#include <benchmark/benchmark.h>

#include <fftw3.h>

#include "editops/appearance_bending.h"
#include "editops/daubechies_wavelet.h"
#include "core/rng.h"

namespace bendrt {
namespace {

TextureStack Planes(int n) {
    TextureStack s(400, 400, 0.1f);
    RNG rng(5);
    for (int p = 0; p < n; ++p) {
        std::vector<float> v(400 * 400);
        for (float &x : v) x = rng.Uniform() - 0.5f;
        s.AddPlane("Y." + std::to_string(p), std::move(v), PlaneEncoding::Log);
    }
    return s;
}

// The "roughen" bend, gain 1.5, of n planes in the basis of `order` (0 = Fourier, else dbN).
void RunBend(benchmark::State &state, int order, int n) {
    TextureStack s = Planes(n);
    BendSettings b;
    b.basis = order == 0 ? BendBasis::Fourier : BendBasis::Wavelet;
    b.waveletOrder = order;
    b.preset = "roughen";
    b.gain = 1.5;
    std::vector<int> all(n);
    for (int p = 0; p < n; ++p) all[p] = p;
    for (auto _ : state) ApplyBend(s, all, b, {}, EditRange::Log, EditMode::Components);  // 2 threads (TBB)
    state.counters["planes"] = n;
    if (order > 0) state.SetLabel(WaveletKernels());
}

void BM_Bend(benchmark::State &state) { RunBend(state, int(state.range(0)), int(state.range(1))); }

void BM_BendPortable(benchmark::State &state) {
    ForcePortableWaveletKernels(true);
    RunBend(state, 6, int(state.range(0)));
    ForcePortableWaveletKernels(false);
}

void BM_RawFftw(benchmark::State &state) {
    const int n = int(state.range(0));
    TextureStack s = Planes(n);
    float *real = fftwf_alloc_real(400 * 400);
    fftwf_complex *spec = fftwf_alloc_complex(400 * 201);
    fftwf_plan f = fftwf_plan_dft_r2c_2d(400, 400, real, spec, FFTW_ESTIMATE);
    fftwf_plan i = fftwf_plan_dft_c2r_2d(400, 400, spec, real, FFTW_ESTIMATE);
    for (auto _ : state)
        for (int p = 0; p < n; ++p) {
            std::copy(s.Plane(p).begin(), s.Plane(p).end(), real);
            fftwf_execute(f);
            fftwf_execute(i);
            benchmark::DoNotOptimize(real[7]);
        }
    fftwf_destroy_plan(f);
    fftwf_destroy_plan(i);
    fftwf_free(real);
    fftwf_free(spec);
}

BENCHMARK(BM_Bend)->ArgsProduct({{0, 2, 6}, {100, 228}})->ArgNames({"db", "planes"})->Unit(benchmark::kSecond)
    ->Iterations(1)->UseRealTime();
BENCHMARK(BM_BendPortable)->Arg(228)->ArgName("planes")->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_RawFftw)->Arg(100)->Arg(228)->ArgName("planes")->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace bendrt
