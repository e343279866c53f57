// bendrt cortex bank [-o bank.png]       the 517-filter Gabor bank: its bins and frequency coverage
// bendrt cortex learn OPERATOR -o OP.json [--train IMAGE...] [--bend 'PARAMS'] [--btf FILE... --degrees D]
//                     [--pooled] [--size N] [--seed S] [--kernel K.png] [--quiet]
// Learns a cortex operator (thesis Ch. 5.3) from example edits; apply it with Edit "cortex".
#include <chrono>
#include <filesystem>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>

#include "editops/cortex/cortex_learning.h"
#include "editops/cortex/cortex_operator_file.h"
#include "editops/cortex/edge_enhancement.h"
#include "materials/textures/image.h"
#include "cli/commands.h"
#include "core/error.h"
#include "core/file_path.h"
#include "renderer/edits/cortex_training.h"

namespace bendrt {

namespace {

constexpr double kPi = std::numbers::pi;

struct BankArgs {
    std::string output;
    uint64_t seed = GaborBank::kDefaultSeed;
};

// The bank in the frequency plane on a log-radius axis (as Lee 1996, thesis Fig. 5.4): each
// pixel is a frequency (angle = orientation, radius ∝ log frequency from 0.25 to 32 c/°); its
// colour is that of the bin of the filter responding most, its brightness that response |γ̂|,
// with the bin edges drawn as grey circles.
void DrawBank(const GaborBank &bank, const std::string &path) {
    const int n = 768;
    const double fmin = 0.25, fmax = 32, octaves = std::log2(fmax / fmin), half = n / 2.0;
    std::vector<float> px(size_t(n) * n * 3, 0.f);
    struct Lobe { double cx, cy, su, sv, c, s, lo, hi; int bin; };
    std::vector<Lobe> lobes;
    for (const GaborFilter &f : bank.Filters()) {
        double c = std::cos(f.orientation), s = std::sin(f.orientation);
        double reach = 4 / (2 * kPi * std::min(f.sigmaU, f.sigmaV));
        for (int sign : {1, -1})
            lobes.push_back({sign * f.frequency * c, sign * f.frequency * s, f.sigmaU, f.sigmaV, c, s,
                             std::max(0.0, f.frequency - reach), f.frequency + reach, f.bin});
    }
    const int bins = int(bank.Bins().size());
    auto hue = [&](int b, float rgb[3]) {
        double h = 6.0 * b / bins * 0.83;  // red … violet
        int i = int(h);
        double t = h - i;
        double v[6][3] = {{1, t, 0}, {1 - t, 1, 0}, {0, 1, t}, {0, 1 - t, 1}, {t, 0, 1}, {1, 0, 1 - t}};
        for (int k = 0; k < 3; ++k) rgb[k] = float(v[std::min(i, 5)][k]);
    };
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            double dx = x + 0.5 - half, dy = y + 0.5 - half, r = std::hypot(dx, dy) / half;
            if (r > 1) continue;
            double f = fmin * std::exp2(r * octaves), a = std::atan2(dy, dx);
            double fx = f * std::cos(a), fy = f * std::sin(a);
            double best = 0;
            int bestBin = 0;
            for (const Lobe &l : lobes) {
                if (f < l.lo || f > l.hi) continue;
                double ex = fx - l.cx, ey = fy - l.cy, du = ex * l.c + ey * l.s, dv = -ex * l.s + ey * l.c;
                double v = std::exp(-2 * kPi * kPi * (l.su * l.su * du * du + l.sv * l.sv * dv * dv));
                if (v > best) best = v, bestBin = l.bin;
            }
            float rgb[3];
            hue(bestBin, rgb);
            for (int k = 0; k < 3; ++k) px[(size_t(y) * n + x) * 3 + k] = float(best) * rgb[k];
            for (const FrequencyBin &b : bank.Bins())  // bin edges
                for (double e : {b.lo, b.hi})
                    if (std::abs(std::log2(f / e) / octaves * half) < 0.6)
                        for (int k = 0; k < 3; ++k) px[(size_t(y) * n + x) * 3 + k] = 0.5f;
        }
    WriteFloatImage(path, n, n, 3, px.data());
}

int RunBank(const BankArgs &a) {
    auto bank = GaborBank::Create(a.seed);
    std::printf("cortex filter bank: %d real Gabor filters, version %d, seed %llu\n", bank->Size(), GaborBank::kVersion,
                (unsigned long long)bank->Seed());
    std::printf("retina: %d x %d texels over 5 degrees (%.1f texels/degree) at %.0f cm\n\n", GaborBank::kRetinaSize,
                GaborBank::kRetinaSize, GaborBank::kRetinaTexelsPerDegree, GaborBank::kDefaultViewingDistanceCm);
    std::printf("%s\n", bank->BinTable().c_str());
    std::printf("| bin (c/°) | filters | bandwidth (oct) | σu (°) | σv (°) | even / odd phase |\n|---|---|---|---|---|---|\n");
    for (size_t b = 0; b < bank->Bins().size(); ++b) {
        double bmin = 1e9, bmax = 0, umin = 1e9, umax = 0, vmin = 1e9, vmax = 0;
        int even = 0, odd = 0, count = 0;
        for (const GaborFilter &f : bank->Filters()) {
            if (f.bin != int(b)) continue;
            ++count;
            bmin = std::min(bmin, f.bandwidth), bmax = std::max(bmax, f.bandwidth);
            umin = std::min(umin, f.sigmaU), umax = std::max(umax, f.sigmaU);
            vmin = std::min(vmin, f.sigmaV), vmax = std::max(vmax, f.sigmaV);
            (std::abs(std::cos(f.phase)) >= std::abs(std::sin(f.phase)) ? even : odd)++;
        }
        if (!count) continue;
        const FrequencyBin &bin = bank->Bins()[b];
        std::printf("| %.2f–%.1f | %d | %.2f–%.2f | %.3f–%.3f | %.3f–%.3f | %d / %d |\n", bin.lo, bin.hi, count, bmin, bmax,
                    umin, umax, vmin, vmax, even, odd);
    }
    if (!a.output.empty()) {
        DrawBank(*bank, a.output);
        std::printf("\nfrequency coverage: %s (log radius 0.25–32 c/°, colour = bin, brightness = response)\n",
                    a.output.c_str());
    }
    return 0;
}

struct LearnArgs {
    std::string op, output, bend, kernel;
    std::vector<std::string> train, btfs;
    double degrees = std::nan("");
    double ridge = CortexLearnOptions{}.ridge;
    double mmPerTexel = 0;
    int size = GaborBank::kRetinaSize;
    uint64_t seed = 1;
    bool pooled = false, quiet = false;
};

// Correlation of two equally sized crops.
double Correlation(const std::vector<double> &a, const std::vector<double> &b) {
    double ma = 0, mb = 0;
    for (size_t i = 0; i < a.size(); ++i) ma += a[i] / a.size(), mb += b[i] / b.size();
    double sab = 0, saa = 0, sbb = 0;
    for (size_t i = 0; i < a.size(); ++i) sab += (a[i] - ma) * (b[i] - mb), saa += (a[i] - ma) * (a[i] - ma), sbb += (b[i] - mb) * (b[i] - mb);
    return sab / std::sqrt(saa * sbb);
}

std::vector<double> CentreCrop(const std::vector<float> &img, int rows, int cols, int r) {
    std::vector<double> out;
    for (int y = rows / 2 - r; y <= rows / 2 + r; ++y)
        for (int x = cols / 2 - r; x <= cols / 2 + r; ++x) out.push_back(img[size_t(y) * cols + x]);
    return out;
}

// The kernel picture (thesis Fig. 5.8): G δ and (G − G_I) δ, 33 x 33 texels around the centre,
// each scaled ×12, red positive, blue negative, normalised to its largest magnitude.
void DrawKernel(const std::vector<float> &g, const std::vector<float> &d, int rows, int cols, const std::string &path) {
    const int r = 16, zoom = 12, side = (2 * r + 1) * zoom, gap = 8, w = 2 * side + gap;
    std::vector<float> px(size_t(w) * side * 3, 1.f);
    auto panel = [&](const std::vector<float> &k, int x0) {
        auto crop = CentreCrop(k, rows, cols, r);
        double m = 0;
        for (double v : crop) m = std::max(m, std::abs(v));
        for (int y = 0; y < side; ++y)
            for (int x = 0; x < side; ++x) {
                double v = m > 0 ? crop[size_t(y / zoom) * (2 * r + 1) + x / zoom] / m : 0;
                float *p = &px[(size_t(y) * w + x0 + x) * 3];
                p[0] = float(v < 0 ? 1 + v : 1), p[1] = float(1 - std::abs(v)), p[2] = float(v > 0 ? 1 - v : 1);
            }
    };
    panel(g, 0);
    panel(d, side + gap);
    WriteFloatImage(path, w, side, 3, px.data());
}

// The training pairs of operator `a.op`, and what the operator file records about them.
CortexTrainingSet LearnTrainingSet(const LearnArgs &a, nlohmann::json &training) {
    const std::string &op = a.op;
    CortexTrainingSet set;
    auto needImages = [&] {
        if (a.train.empty()) throw UserError("cortex learn " + op + ": give the training images with --train IMAGE...");
    };
    if (op != "spotlight" && !a.btfs.empty()) throw UserError("--btf: only for the spotlight operator");
    if (op != "bandpass" && !a.bend.empty()) throw UserError("--bend: only for the bandpass operator");
    if (op == "identity") {
        needImages();
        set = ImageTrainingSet(a.train, a.size, [](std::vector<float> &, int, int) {}, a.mmPerTexel);
    } else if (op == "edge") {
        needImages();
        training["edits"] = "E = I + sX SX'SX + sY SY'SY + sG G'G, s ~ U(0, 0.5), random Gabor G";
        training["edit_seed"] = a.seed;
        set = ImageTrainingSet(a.train, a.size, [&](std::vector<float> &p, int size, int i) {
            ApplyEdgeEnhancement(p, size, size, EdgeEnhancementTransfer(DrawEdgeEnhancement(a.seed, i), size, size));
        }, a.mmPerTexel);
    } else if (op == "bandpass") {
        needImages();
        if (a.bend.empty()) throw UserError("cortex learn bandpass: give the bend parameters with --bend '\"string band\" \"roughen\" \"float gain\" 2'");
        training["bend"] = a.bend;
        set = ImageTrainingSet(a.train, a.size, OperatorEdit("bend", a.bend, a.mmPerTexel), a.mmPerTexel);
    } else if (op == "spotlight") {
        if (a.btfs.empty()) throw UserError("cortex learn spotlight: give the training BTFs with --btf FILE...");
        if (!std::isfinite(a.degrees)) throw UserError("cortex learn spotlight: give the light's azimuth change with --degrees 15 (or -15)");
        if (!a.train.empty()) throw UserError("--train: the spotlight operator learns from BTFs (--btf)");
        if (a.mmPerTexel > 0) throw UserError("--mm-per-texel: the spotlight operator takes the BTFs' texel size");
        training["light_from"] = {30, 0};
        training["light_to"] = {30, a.degrees};
        training["view"] = {0, 0};
        training["domain"] = "ln(Y + 1e-5)";
        set = SpotlightTrainingSet(a.btfs, a.degrees);
    } else {
        throw UserError("cortex learn: operator \"" + op + "\" unknown (identity, edge, bandpass, spotlight)");
    }
    return set;
}

// The operator file: the learned and identity coefficients with the training record.
CortexOperatorFile WriteLearnedOperator(const LearnArgs &a, const GaborBank &bank, const CortexTrainingSet &set,
                                        const CortexLearned &learned, nlohmann::json training) {
    const std::string &op = a.op;
    CortexOperatorFile file;
    file.operatorName = op;
    file.fit = a.pooled ? "pooled" : "svd";
    file.bankSeed = bank.Seed();
    file.texelsPerDegree = set.texelsPerDegree;
    file.coefficients = learned.coefficients;
    file.identityCoefficients = learned.identityCoefficients;
    file.residual = learned.residual;
    file.editResidual = learned.editResidual;
    if (!learned.singularValues.empty()) training["singular_values"] = learned.singularValues;
    file.training = training;
    WriteAtomically(a.output, [&](const std::string &tmp) {
        FILE *f = std::fopen(tmp.c_str(), "wb");
        if (!f) throw UserError(a.output + ": cannot write");
        std::string text = CortexOperatorJson(file);
        bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
        ok &= std::fclose(f) == 0;
        if (!ok) throw UserError(a.output + ": write failed");
    });
    return file;
}

// The learned kernels: the --kernel picture, and for `edge` their agreement with the example edits.
void ReportLearnedKernels(const LearnArgs &a, const GaborBank &bank, const CortexOperatorFile &file,
                          const CortexTrainingSet &set) {
    const std::string &op = a.op;
    if (!a.kernel.empty() || op == "edge") {
        const int n = 128;
        auto g = CortexKernelImage(CortexTransfer(bank, file.coefficients, n, n, set.texelsPerDegree), n, n);
        std::vector<double> diff(file.coefficients);
        for (size_t i = 0; i < diff.size(); ++i) diff[i] -= file.identityCoefficients[i];
        auto d = CortexKernelImage(CortexTransfer(bank, diff, n, n, set.texelsPerDegree), n, n);
        if (op == "edge") {
            // The mean example edit's kernel minus the identity, and the sign-inverted Laplacian
            // with diagonal weights (Fig. 5.8), against the learned (G − G_I) δ.
            auto mean = MeanEdgeEnhancementTransfer(a.seed, int(set.pairs.size()), n, n);
            std::vector<float> delta(size_t(n) * n, 0.f);
            delta[size_t(n / 2) * n + n / 2] = 1;
            std::vector<float> e = delta;
            ApplyEdgeEnhancement(e, n, n, mean);
            e[size_t(n / 2) * n + n / 2] -= 1;
            std::vector<double> lap = {-1, -1, -1, -1, 8, -1, -1, -1, -1};
            std::printf("edge kernel (G - G_I) vs the mean example edit: correlation %.3f (7x7); vs the sign-inverted "
                        "Laplacian with diagonal weights: %.3f (3x3)\n",
                        Correlation(CentreCrop(d, n, n, 3), CentreCrop(e, n, n, 3)), Correlation(CentreCrop(d, n, n, 1), lap));
        }
        if (!a.kernel.empty()) DrawKernel(g, d, n, n, a.kernel);
    }
}

int RunLearn(const LearnArgs &a) {
    const auto t0 = std::chrono::steady_clock::now();
    auto bank = GaborBank::Create();
    const std::string &op = a.op;
    nlohmann::json training;
    const CortexTrainingSet set = LearnTrainingSet(a, training);
    if (!(a.ridge >= 0)) throw UserError("--ridge must be >= 0");
    if (a.mmPerTexel < 0 || !std::isfinite(a.mmPerTexel)) throw UserError("--mm-per-texel must be > 0");
    nlohmann::json sources = nlohmann::json::array();
    for (const auto &p : set.pairs) sources.push_back(std::filesystem::path(p.label).filename().string());
    training["pairs"] = set.pairs.size();
    training["size"] = {set.cols, set.rows};
    training["sources"] = sources;
    training["ridge"] = a.ridge;
    if (!a.quiet)
        std::fprintf(stderr, "cortex learn %s: %zu pairs of %dx%d, %.1f texels/degree\n", op.c_str(), set.pairs.size(),
                     set.cols, set.rows, set.texelsPerDegree);
    CortexLearnOptions opt;
    opt.fit = a.pooled ? CortexFit::Pooled : CortexFit::Svd;
    opt.ridge = a.ridge;
    if (!a.quiet) opt.progress = [](int done, int total) { std::fprintf(stderr, "\r  normal equations %d/%d", done, total); };
    CortexLearned learned;
    try {
        learned = LearnCortexOperator(*bank, set, opt);
    } catch (const std::invalid_argument &e) {
        throw UserError(std::string("cortex learn: ") + e.what());
    }
    if (!a.quiet) std::fprintf(stderr, "\n");

    const CortexOperatorFile file = WriteLearnedOperator(a, *bank, set, learned, training);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%s: %s operator, %s fit over %zu pairs, residual %.3g (relative to |E T|)", a.output.c_str(), op.c_str(),
                file.fit.c_str(), set.pairs.size(), learned.residual);
    if (learned.editResidual > 0) std::printf(", %.3g relative to the edit |E T - T|", learned.editResidual);
    std::printf(", %.1f s\n", secs);

    ReportLearnedKernels(a, *bank, file, set);
    return 0;
}

}  // namespace

void AddCortexCommand(CLI::App &app, int *exitCode) {
    CLI::App *cortex = app.add_subcommand("cortex", "Cortex operators (thesis Ch. 5): the Gabor bank, learning from examples");
    cortex->require_subcommand(1);

    auto ba = std::make_shared<BankArgs>();
    CLI::App *bank = cortex->add_subcommand("bank", "Print the 517-filter bank per frequency bin and draw its frequency coverage");
    bank->add_option("-o,--output", ba->output, "PNG of the bank in the log-polar frequency plane");
    bank->callback(GuardedCallback(exitCode, [ba] { return RunBank(*ba); }));

    auto la = std::make_shared<LearnArgs>();
    CLI::App *learn = cortex->add_subcommand("learn", "Learn an operator from example edits (Eq. 5.8–5.11) into OP.json");
    learn->add_option("operator", la->op, "identity | edge | bandpass | spotlight")->required();
    learn->add_option("-o,--output", la->output, "operator file (JSON)")->required();
    learn->add_option("--train", la->train, "training images (identity, edge, bandpass): luminance, central crop");
    learn->add_option("--size", la->size, "training texture size in texels (default 256, the retina)");
    learn->add_option("--mm-per-texel", la->mmPerTexel,
                      "texel size the operator is for (default 0.194: the retina's 51.2 texels/degree at 57 cm)");
    learn->add_option("--bend", la->bend, "bandpass: the bend parameters in scene syntax, e.g. '\"string band\" \"roughen\" \"float gain\" 2'");
    learn->add_option("--btf", la->btfs, "spotlight: training BTFs (.btf)");
    learn->add_option("--degrees", la->degrees, "spotlight: light azimuth change in degrees (15 or -15)");
    learn->add_option("--seed", la->seed, "edge: seed of the random example edits (default 1)");
    learn->add_option("--ridge", la->ridge, "Tikhonov weight relative to the mean diagonal (default 1e-7)");
    learn->add_flag("--pooled", la->pooled, "pooled least squares over all pairs (Eq. 5.9) instead of the SVD (Eq. 5.10)");
    learn->add_option("--kernel", la->kernel, "PNG of the learned kernel G δ and (G - G_I) δ (thesis Fig. 5.8)");
    learn->add_flag("--quiet", la->quiet, "no progress on stderr");
    learn->callback(GuardedCallback(exitCode, [la] { return RunLearn(*la); }));
}

}  // namespace bendrt
