// bendrt envmap sky -o OUT.exr [--width W] [--sun-elevation DEG] [--sun-azimuth DEG] [--sun-size DEG]
// Writes an equirectangular environment map (2:1; +z up in light space, row 0 = zenith, as
// LightSource "infinite" reads it) of a simple analytic sky: a zenith-to-horizon gradient, a
// darker ground and a sun disk. It stands in for measured HDR skies when none is installed.

#include <filesystem>
#include <iostream>

#include "materials/textures/image.h"
#include "cli/commands.h"
#include "core/color.h"
#include "core/error.h"
#include "core/file_path.h"
#include "core/vecmath.h"

namespace bendrt {

namespace {

struct SkyArgs {
    std::string kind, output;
    int width = 512;
    float sunElevation = 35, sunAzimuth = 60, sunSize = 1.5f;
};

int RunEnvmap(const SkyArgs &a) {
    if (a.kind != "sky") throw UserError("envmap: unknown kind \"" + a.kind + "\" (kinds: sky)");
    if (a.width < 8 || a.width > 16384 || a.width % 2) throw UserError("envmap: --width must be even, in [8, 16384]");
    const int w = a.width, h = w / 2;
    Vector3f sun = SphericalDirection(std::cos(Radians(a.sunElevation)), std::sin(Radians(a.sunElevation)),
                                      Radians(a.sunAzimuth));
    const float cosSun = std::cos(Radians(a.sunSize / 2));
    std::vector<float> px(size_t(w) * h * 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float theta = (y + 0.5f) / h * Pi, phi = (x + 0.5f) / w * 2 * Pi;
            Vector3f d = SphericalDirection(std::sin(theta), std::cos(theta), phi);
            RGB c;
            if (d.z >= 0) {
                float t = std::pow(1 - d.z, 3.f);
                c = RGB(0.25f, 0.45f, 0.95f) * (1 - t) + RGB(0.95f, 0.95f, 1.f) * t;
                c += RGB(1.f, 0.9f, 0.7f) * (0.4f * std::pow(std::max(0.f, Dot(d, sun)), 8.f));  // glow
                if (Dot(d, sun) >= cosSun) c = RGB(3000.f, 2800.f, 2500.f) * (1.f / Sqr(a.sunSize));
            } else {
                c = RGB(0.22f, 0.2f, 0.18f) * (0.6f + 0.4f * (1 + d.z));
            }
            for (int k = 0; k < 3; ++k) px[(size_t(y) * w + x) * 3 + k] = c[k];
        }
    WriteFloatImage(a.output, w, h, 3, px.data());
    return 0;
}

}  // namespace

void AddEnvmapCommand(CLI::App &app, int *exitCode) {
    auto a = std::make_shared<SkyArgs>();
    CLI::App *cmd = app.add_subcommand("envmap", "Write an analytic environment map (equirect EXR)");
    cmd->add_option("kind", a->kind, "sky")->required();
    cmd->add_option("-o,--output", a->output, "output EXR")->required();
    cmd->add_option("--width", a->width, "width in pixels (height = width / 2; default 512)");
    cmd->add_option("--sun-elevation", a->sunElevation, "degrees above the horizon (default 35)");
    cmd->add_option("--sun-azimuth", a->sunAzimuth, "degrees from +x towards +y (default 60)");
    cmd->add_option("--sun-size", a->sunSize, "angular diameter in degrees (default 1.5)");
    cmd->callback(GuardedCallback(exitCode, [a] { return RunEnvmap(*a); }));
}

}  // namespace bendrt
