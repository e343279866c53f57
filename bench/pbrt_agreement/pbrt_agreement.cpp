// bendrt_pbrt_agreement: renders pbrt-v4 test scenes with pbrt-v4 and with bendrt at the same
// spp, crop and thread count, and prints how far the images agree and what each costs.
//
// The peers (`../shared/peers/`: the pbrt-v4 binary and its scene collection) are not part of
// the project: when they are absent the harness says so and exits 0, so it can sit in scripts
// that also run where they are missing.
//
// Figures, each over the crop, on luminance Y = 0.2126 R + 0.7152 G + 0.0722 B:
//   block error   |Y_b - Y_p| / max(Y_p, 1% of the crop's mean) of 16x16 block means; median, mean
//   chroma        luminance-weighted mean distance of the blocks' (r, g) = (R, G) / (R + G + B)
//   mean ratio    mean Y_b / mean Y_p
//   noise         std(Y_seed1 - Y_seed2) / sqrt 2 / mean Y: the per-pixel standard deviation at
//                 this spp, relative to the mean (two seeds, so image structure cancels); the
//                 noise ratio is bendrt's over pbrt-v4's
//   time ratio    bendrt's wall time over pbrt-v4's (the mean of the two seeds' runs)
// The block figures compare the two seeds' average of each renderer.
//
// The two-seed noise is only the per-pixel deviation when a renderer's seeds are independent.
// pbrt-v4's are not (its Halton sampler keeps the pixel positions unscrambled: seed-to-seed
// error correlation 0.17 to 0.5 measured), which understates its noise. With --reference-spp N,
// pbrt-v4 also renders a reference at N spp (seed 99) and the noise is each renderer's RMS
// difference from it (both seeds), relative to the mean, less the reference's own noise, which
// is estimated as pbrt-v4's at this spp scaled by sqrt(spp / N). Where the images differ (the
// crown's gems) that difference counts as bendrt's noise. --markdown then prints both ratios.
//
// At 16 spp a block error is partly noise: pbrt-v4's own two-seed average misses its reference
// by 2.0% median on the crown at 16 spp. With --reference-spp, both renderers' two-seed averages are
// also compared with the reference (block error median / mean): where bendrt's figure is near
// pbrt-v4's, what is left of the block error is the noise of 2 x spp samples, not a difference.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "core/image_file.h"

namespace fs = std::filesystem;

namespace {

double Sqr(double x) { return x * x; }

struct Options {
    std::string pbrt = std::string(BENDRT_SOURCE_DIR) + "/../shared/peers/pbrt-v4/pbrt";
    std::string scenes = std::string(BENDRT_SOURCE_DIR) + "/../shared/peers/pbrt-v4-scenes";
    std::string bendrt = BENDRT_BINARY;
    std::string keep;  // directory to keep the images in; empty: a temporary one, removed
    int referenceSpp = 0;  // > 0: noise against a pbrt-v4 reference at this spp
    int spp = 16, threads = 2;
    float crop[4] = {0.3f, 0.7f, 0.3f, 0.7f};
    bool markdown = false;
    std::vector<std::string> scenesToRender;
};

const char *kDefaultScenes[] = {"killeroos/killeroo-simple.pbrt", "killeroos/killeroo-gold.pbrt",
                                "killeroos/killeroo-coated-gold.pbrt", "pbrt-book/book.pbrt",
                                "bmw-m6/bmw-m6.pbrt", "crown/crown.pbrt"};

std::string Quote(const std::string &s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// Runs a command in `dir`; returns its wall time in seconds, or -1 when it failed.
double Run(const std::string &dir, const std::string &command, const std::string &log) {
    auto t0 = std::chrono::steady_clock::now();
    int rc = std::system(("cd " + Quote(dir) + " && " + command + " >" + Quote(log) + " 2>&1").c_str());
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return rc == 0 ? s : -1;
}

struct Plane {
    int w = 0, h = 0;
    std::vector<double> r, g, b;
    double Y(size_t i) const { return 0.2126 * r[i] + 0.7152 * g[i] + 0.0722 * b[i]; }
};

Plane ReadPlane(const std::string &path) {
    bendrt::ImageFile im = bendrt::ReadImageFile(path);
    Plane p;
    p.w = im.width;
    p.h = im.height;
    size_t n = size_t(p.w) * p.h;
    p.r.resize(n);
    p.g.resize(n);
    p.b.resize(n);
    for (int y = 0; y < p.h; ++y)
        for (int x = 0; x < p.w; ++x) {
            size_t i = size_t(y) * p.w + x;
            p.r[i] = im.At(x, y, 0);
            p.g[i] = im.At(x, y, std::min(1, im.channels - 1));
            p.b[i] = im.At(x, y, std::min(2, im.channels - 1));
        }
    return p;
}

Plane Average(const Plane &a, const Plane &b) {
    Plane m = a;
    for (size_t i = 0; i < m.r.size(); ++i) {
        m.r[i] = (a.r[i] + b.r[i]) / 2;
        m.g[i] = (a.g[i] + b.g[i]) / 2;
        m.b[i] = (a.b[i] + b.b[i]) / 2;
    }
    return m;
}

double MeanY(const Plane &p) {
    double s = 0;
    for (size_t i = 0; i < p.r.size(); ++i) s += p.Y(i);
    return s / double(p.r.size());
}

// Relative per-pixel standard deviation from two independent renders.
double Noise(const Plane &a, const Plane &b) {
    double s = 0, s2 = 0;
    size_t n = a.r.size();
    for (size_t i = 0; i < n; ++i) {
        double d = a.Y(i) - b.Y(i);
        s += d;
        s2 += d * d;
    }
    double var = s2 / n - (s / n) * (s / n);
    return std::sqrt(std::max(0.0, var) / 2) / ((MeanY(a) + MeanY(b)) / 2);
}

double RmsDifference(const Plane &a, const Plane &ref) {
    double s2 = 0;
    for (size_t i = 0; i < a.r.size(); ++i) s2 += (a.Y(i) - ref.Y(i)) * (a.Y(i) - ref.Y(i));
    return std::sqrt(s2 / double(a.r.size())) / MeanY(ref);
}

struct Agreement {
    double median = 0, mean = 0, chroma = 0, meanRatio = 0;
};

Agreement Compare(const Plane &b, const Plane &p) {
    const int B = 16;
    double floor = 0.01 * MeanY(p);
    std::vector<double> errors;
    double chromaSum = 0, weightSum = 0;
    for (int by = 0; by + B <= p.h; by += B)
        for (int bx = 0; bx + B <= p.w; bx += B) {
            double sb[3] = {0, 0, 0}, sp[3] = {0, 0, 0};
            for (int y = by; y < by + B; ++y)
                for (int x = bx; x < bx + B; ++x) {
                    size_t i = size_t(y) * p.w + x;
                    sb[0] += b.r[i], sb[1] += b.g[i], sb[2] += b.b[i];
                    sp[0] += p.r[i], sp[1] += p.g[i], sp[2] += p.b[i];
                }
            double yb = 0.2126 * sb[0] + 0.7152 * sb[1] + 0.0722 * sb[2];
            double yp = 0.2126 * sp[0] + 0.7152 * sp[1] + 0.0722 * sp[2];
            errors.push_back(std::abs(yb - yp) / std::max(yp, floor * B * B));
            double tb = sb[0] + sb[1] + sb[2], tp = sp[0] + sp[1] + sp[2];
            if (tb > 0 && tp > 0) {
                double d = std::hypot(sb[0] / tb - sp[0] / tp, sb[1] / tb - sp[1] / tp);
                chromaSum += yp * d;
                weightSum += yp;
            }
        }
    Agreement a;
    if (errors.empty()) return a;
    std::vector<double> sorted = errors;
    std::sort(sorted.begin(), sorted.end());
    a.median = sorted[sorted.size() / 2];
    for (double e : errors) a.mean += e / double(errors.size());
    a.chroma = weightSum > 0 ? chromaSum / weightSum : 0;
    a.meanRatio = MeanY(b) / MeanY(p);
    return a;
}

int Usage() {
    std::cerr << "usage: bendrt_pbrt_agreement [--pbrt BIN] [--scenes DIR] [--bendrt BIN] [--spp N] [--threads N]\n"
                 "         [--crop X0 X1 Y0 Y1] [--keep DIR] [--markdown] [--reference-spp N] [SCENE.pbrt ...]\n"
                 "SCENE paths are relative to --scenes (default: the six scenes of the spectral issue).\n";
    return 2;
}

}  // namespace

int main(int argc, char **argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto next = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::cerr << a << " needs a value\n";
                std::exit(Usage());
            }
            return argv[++i];
        };
        try {
            // Paths made absolute: the renderers run in the scene's directory.
            if (a == "--pbrt") o.pbrt = std::filesystem::absolute(next()).string();
            else if (a == "--scenes") o.scenes = std::filesystem::absolute(next()).string();
            else if (a == "--bendrt") o.bendrt = std::filesystem::absolute(next()).string();
            else if (a == "--spp") o.spp = std::stoi(next());
            else if (a == "--threads") o.threads = std::stoi(next());
            else if (a == "--keep") o.keep = std::filesystem::absolute(next()).string();
            else if (a == "--reference-spp") o.referenceSpp = std::stoi(next());
            else if (a == "--markdown") o.markdown = true;
            else if (a == "--crop")
                for (float &c : o.crop) c = std::stof(next());
            else if (a == "-h" || a == "--help") return Usage();
            else if (!a.empty() && a[0] == '-') {
                std::cerr << "unknown option " << a << "\n";
                return Usage();
            } else o.scenesToRender.push_back(a);
        } catch (const std::exception &) {
            std::cerr << a << ": not a number\n";
            return Usage();
        }
    }
    if (!fs::exists(o.pbrt) || !fs::is_directory(o.scenes)) {
        std::cout << "skipped: pbrt-v4 (" << o.pbrt << ") or its scenes (" << o.scenes
                  << ") are not here; pass --pbrt and --scenes\n";
        return 0;
    }
    if (o.scenesToRender.empty()) o.scenesToRender.assign(std::begin(kDefaultScenes), std::end(kDefaultScenes));
    fs::path work = o.keep.empty() ? fs::temp_directory_path() / ("bendrt-agreement-" + std::to_string(getpid()))
                                   : fs::path(o.keep);
    fs::create_directories(work);

    char crop[128];
    std::snprintf(crop, sizeof crop, "%g,%g,%g,%g", o.crop[0], o.crop[1], o.crop[2], o.crop[3]);
    char cropArgs[128];
    std::snprintf(cropArgs, sizeof cropArgs, "%g %g %g %g", o.crop[0], o.crop[1], o.crop[2], o.crop[3]);
    std::printf("pbrt-v4 agreement at %d spp, crop %s, %d threads\n", o.spp, crop, o.threads);
    if (o.referenceSpp > 0)
        std::printf("against the reference (pbrt-v4 at %d spp): the block error of each renderer's two-seed average, "
                    "bendrt | pbrt-v4\n",
                    o.referenceSpp);
    if (o.markdown)
        std::printf("| scene | block error median / mean | chroma | mean ratio | noise ratio%s | time ratio |%s\n"
                    "|---|---|---|---|---|---|%s\n",
                    o.referenceSpp > 0 ? " (two seeds / reference)" : "",
                    o.referenceSpp > 0 ? " against the reference: bendrt \\| pbrt-v4 |" : "",
                    o.referenceSpp > 0 ? "---|" : "");
    else
        std::printf("%-36s %8s %8s %7s %7s %7s %7s %7s %7s\n", "scene", "median", "mean", "chroma", "Y b/p",
                    "noise b", "noise p", "ratio", "time b/p");
    int failures = 0;
    for (const std::string &scene : o.scenesToRender) {
        fs::path file = fs::path(o.scenes) / scene;
        std::string stem = scene;
        std::replace(stem.begin(), stem.end(), '/', '_');
        Plane images[2][2];  // [renderer: bendrt, pbrt][seed]
        double seconds[2] = {0, 0};
        bool ok = true;
        for (int seed = 0; seed < 2 && ok; ++seed) {
            std::string tag = stem + ".seed" + std::to_string(seed + 1);
            std::string outB = (work / (tag + ".bendrt.exr")).string(), outP = (work / (tag + ".pbrt.exr")).string();
            double tb = Run(file.parent_path().string(),
                            Quote(o.bendrt) + " render --quiet --spp " + std::to_string(o.spp) + " --threads " +
                                std::to_string(o.threads) + " --seed " + std::to_string(seed + 1) + " --crop " +
                                cropArgs + " -o " + Quote(outB) + " " + Quote(file.string()),
                            (work / (tag + ".bendrt.log")).string());
            double tp = Run(file.parent_path().string(),
                            Quote(o.pbrt) + " --spp " + std::to_string(o.spp) + " --nthreads " +
                                std::to_string(o.threads) + " --seed " + std::to_string(seed + 1) +
                                " --cropwindow " + crop + " --outfile " + Quote(outP) + " " + Quote(file.string()),
                            (work / (tag + ".pbrt.log")).string());
            if (tb < 0 || tp < 0) {
                std::printf("%-36s %s failed (log in %s)\n", scene.c_str(), tb < 0 ? "bendrt" : "pbrt-v4",
                            work.c_str());
                ok = false;
                o.keep = work.string();  // keep the log
                break;
            }
            seconds[0] += tb / 2;
            seconds[1] += tp / 2;
            images[0][seed] = ReadPlane(outB);
            images[1][seed] = ReadPlane(outP);
            if (images[0][seed].w != images[1][seed].w || images[0][seed].h != images[1][seed].h) {
                std::printf("%-36s sizes differ: %dx%d against %dx%d\n", scene.c_str(), images[0][seed].w,
                            images[0][seed].h, images[1][seed].w, images[1][seed].h);
                ok = false;
            }
        }
        if (!ok) {
            ++failures;
            continue;
        }
        Agreement a = Compare(Average(images[0][0], images[0][1]), Average(images[1][0], images[1][1]));
        double nb = Noise(images[0][0], images[0][1]), np = Noise(images[1][0], images[1][1]);
        const double seedRatio = nb / np;
        Agreement vsRef[2];  // [renderer], against the reference
        if (o.referenceSpp > 0) {
            const std::string outR = (work / (stem + ".reference.pbrt.exr")).string();
            double tr = Run(file.parent_path().string(),
                            Quote(o.pbrt) + " --spp " + std::to_string(o.referenceSpp) + " --nthreads " +
                                std::to_string(o.threads) + " --seed 99 --cropwindow " + crop + " --outfile " +
                                Quote(outR) + " " + Quote(file.string()),
                            (work / (stem + ".reference.pbrt.log")).string());
            if (tr < 0) {
                std::printf("%-36s pbrt-v4 reference failed (log in %s)\n", scene.c_str(), work.c_str());
                ++failures;
                continue;
            }
            const Plane ref = ReadPlane(outR);
            auto rms = [&](int r) {
                return std::sqrt((Sqr(RmsDifference(images[r][0], ref)) + Sqr(RmsDifference(images[r][1], ref))) / 2);
            };
            const double refNoise2 = Sqr(np) * o.spp / o.referenceSpp;
            for (int r = 0; r < 2; ++r) vsRef[r] = Compare(Average(images[r][0], images[r][1]), ref);
            nb = std::sqrt(std::max(0.0, Sqr(rms(0)) - refNoise2));
            np = std::sqrt(std::max(0.0, Sqr(rms(1)) - refNoise2));
        }
        if (o.markdown && o.referenceSpp > 0)
            std::printf("| %s | %.1f%% / %.1f%% | %.3f | %.3f | %.2f / %.2f | %.2f | %.1f%% / %.1f%% \\| %.1f%% / %.1f%% |\n",
                        scene.c_str(), 100 * a.median, 100 * a.mean, a.chroma, a.meanRatio, seedRatio, nb / np,
                        seconds[0] / seconds[1], 100 * vsRef[0].median, 100 * vsRef[0].mean, 100 * vsRef[1].median,
                        100 * vsRef[1].mean);
        else if (o.markdown)
            std::printf("| %s | %.1f%% / %.1f%% | %.3f | %.3f | %.2f | %.2f |\n", scene.c_str(), 100 * a.median,
                        100 * a.mean, a.chroma, a.meanRatio, nb / np, seconds[0] / seconds[1]);
        else {
            std::printf("%-36s %7.2f%% %7.2f%% %7.4f %7.3f %7.3f %7.3f %7.2f %7.2f\n", scene.c_str(), 100 * a.median,
                        100 * a.mean, a.chroma, a.meanRatio, nb, np, nb / np, seconds[0] / seconds[1]);
            if (o.referenceSpp > 0)
                std::printf("%-36s %7.2f%% %7.2f%% | %.2f%% %.2f%% against the reference\n", "", 100 * vsRef[0].median,
                            100 * vsRef[0].mean, 100 * vsRef[1].median, 100 * vsRef[1].mean);
        }
        std::fflush(stdout);
    }
    if (o.keep.empty()) fs::remove_all(work);
    else std::printf("images and logs in %s\n", work.c_str());
    return failures ? 1 : 0;
}
