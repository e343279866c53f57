// Cortex operators (thesis Ch. 5.4.6: 0.4 min per texture, 40 min per BTF, learning 51 s – 90 min):
//   BM_CortexApply/256         apply G to one 256² texture, its transfer already built (target ≤ 10 ms)
//   BM_CortexTransfer/256      building the transfer Σ a_ξ conj(Γ̂_ξ) for a size (once per size)
//   BM_CortexEditBtf           the Edit on 100 + 51 + 51 eigen-textures of 400², transfer included
//                              (target ≤ 1 s)
//   BM_CortexLearn/20          learning an operator from 20 textures of 256² (target ≤ 60 s)
#include <benchmark/benchmark.h>

#include "editops/cortex/cortex_learning.h"
#include "editops/cortex/cortex_operator_file.h"
#include "editops/edit_operator.h"
#include "editops/fourier_basis.h"
#include "core/rng.h"

namespace bendrt {
namespace {

std::vector<float> Texture(int n, uint64_t seed) {
    RNG rng(seed);
    std::vector<float> t(size_t(n) * n);
    for (float &x : t) x = rng.Uniform();
    ApplyRadialGain(t, n, n, [](double f) { return 1 / (1 + 40 * f); });
    return t;
}

const std::vector<double> &Identity() {
    static const auto c = ReadCortexOperatorFile(std::string(BENDRT_SOURCE_DIR) + "/scenes/cortex/identity.json").coefficients;
    return c;
}

void BM_CortexApply(benchmark::State &state) {
    const int n = int(state.range(0));
    auto bank = GaborBank::Create();
    auto k = CortexTransfer(*bank, Identity(), n, n, GaborBank::kRetinaTexelsPerDegree);
    std::vector<std::complex<float>> delta(k.size());
    for (size_t i = 0; i < k.size(); ++i) delta[i] = std::complex<float>((k[i] - 1.0) / (double(n) * n));
    auto t = Texture(n, 1);
    for (auto _ : state) {
        ApplyTransferDelta(t, n, n, delta);
        benchmark::DoNotOptimize(t[3]);
    }
}

void BM_CortexTransfer(benchmark::State &state) {
    const int n = int(state.range(0));
    auto bank = GaborBank::Create();
    for (auto _ : state)
        benchmark::DoNotOptimize(CortexTransfer(*bank, Identity(), n, n, GaborBank::kRetinaTexelsPerDegree));
}

// The registry's cortex row on 202 planes of 400² (a UBO2014-size BTF's eigen-textures): the
// parse, the transfer for that size and one FFT convolution per plane (planes in parallel).
class BenchParams final : public EditParams {
  public:
    explicit BenchParams(std::string path) : path_(std::move(path)) {}
    bool Has(const std::string &n) const override { return n == "operator"; }
    std::optional<double> Float(const std::string &) const override { return std::nullopt; }
    std::optional<int> Int(const std::string &) const override { return std::nullopt; }
    std::optional<std::string> String(const std::string &n) const override { return Path(n); }
    std::vector<double> Floats(const std::string &) const override { return {}; }
    std::vector<int> Ints(const std::string &) const override { return {}; }
    std::optional<std::string> Path(const std::string &n) const override {
        return n == "operator" ? std::optional<std::string>(path_) : std::nullopt;
    }
    [[noreturn]] void Fail(const std::string &n, const std::string &m) const override { throw std::runtime_error(n + ": " + m); }

  private:
    std::string path_;
};

void BM_CortexEditBtf(benchmark::State &state) {
    const int n = 400, planes = 202;
    const std::string path = std::string(BENDRT_SOURCE_DIR) + "/scenes/cortex/edge.json";
    const EditOperator *op = FindEditOperator("cortex");
    std::vector<std::vector<float>> data(planes, Texture(n, 2));
    for (auto _ : state) {
        state.PauseTiming();
        auto copy = data;
        EditPlanes p;
        for (auto &d : copy) p.planes.push_back(d);
        p.rows = p.cols = n;
        p.mmPerTexel = 0.1f;
        state.ResumeTiming();
        auto settings = op->parse(BenchParams(path));  // a fresh transfer every iteration
        op->apply(p, *settings);
        benchmark::DoNotOptimize(copy[0][5]);
    }
    state.counters["planes"] = planes;
}

void BM_CortexLearn(benchmark::State &state) {
    const int count = int(state.range(0)), n = 256;
    auto bank = GaborBank::Create();
    CortexTrainingSet set;
    set.rows = set.cols = n;
    for (int i = 0; i < count; ++i) {
        CortexPair p;
        p.source = Texture(n, 10 + i);
        p.target = p.source;
        p.label = std::to_string(i);
        set.pairs.push_back(std::move(p));
    }
    for (auto _ : state) benchmark::DoNotOptimize(LearnCortexOperator(*bank, set).residual);
    state.counters["textures"] = count;
}

BENCHMARK(BM_CortexApply)->Arg(256)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CortexTransfer)->Arg(256)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CortexEditBtf)->Unit(benchmark::kSecond)->Iterations(2);
BENCHMARK(BM_CortexLearn)->Arg(20)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace bendrt
