// bendrt bsdf SCENE --material NAME --uv U V --wi X Y Z --wo X Y Z [--pdf | --albedo]
// Prints one line: the BSDF value f(wo, wi) as "R G B" (no cosine), or with --pdf the density
// of sampling wi given wo (per steradian), or with --albedo the directional albedo of wo
// estimated by Monte Carlo. Directions are in the local shading frame (+Z = shading normal,
// +X = tangent dP/du) before any normal map of the material; they need not be unit length.
#include <iomanip>
#include <iostream>

#include "cli/commands.h"
#include "core/error.h"
#include "core/rng.h"
#include "renderer/render/render_scene.h"
#include "renderer/scene/parser.h"

namespace bendrt {

namespace {

struct BsdfArgs {
    std::string scene, material;
    std::vector<float> uv{0.5f, 0.5f}, wi, wo{0, 0, 1};
    bool pdf = false, albedo = false;
    int samples = 1000000;
};

Vector3f Direction(const std::vector<float> &v, const char *name) {
    Vector3f d(v[0], v[1], v[2]);
    if (!(Length(d) > 0) || !IsFinite(d)) throw UserError(std::string("--") + name + ": direction must be non-zero");
    return Normalize(d);
}

int RunBsdf(const BsdfArgs &a) {
    if (a.pdf && a.albedo) throw UserError("--pdf and --albedo: choose one");
    if (!a.albedo && a.wi.empty()) throw UserError("--wi X Y Z is required (except with --albedo)");
    SceneDescription desc = ParseSceneFile(a.scene);
    RenderOptions opt;
    opt.quiet = true;
    RenderScene scene(desc, opt);
    const Material *m = scene.FindNamedMaterial(a.material);
    if (!m) {
        std::string names;
        for (const auto &n : scene.NamedMaterials()) names += (names.empty() ? "" : ", ") + n;
        throw UserError(a.scene + ": no named material \"" + a.material + "\" (defined: " +
                        (names.empty() ? "none" : names) + ")");
    }
    MaterialEvalContext ctx{TextureEvalContext{Point3f(), Point2f(a.uv[0], a.uv[1])}, Vector3f(0, 0, 1), Frame()};
    ScratchBuffer scratch;
    const BxDF *bxdf = m->GetBxDF(ctx, scratch);
    if (!bxdf) throw UserError("material \"" + a.material + "\" has no surface (interface)");
    // The material may have tilted its frame (normal map): express the directions in it.
    Vector3f wo = ctx.shading.ToLocal(Direction(a.wo, "wo"));
    std::cout << std::setprecision(7);
    if (a.albedo) {
        RNG rng(1);
        RGB sum(0.f);
        for (int i = 0; i < a.samples; ++i) {
            auto s = bxdf->Sample_f(wo, rng.Uniform(), {rng.Uniform(), rng.Uniform()});
            if (!s || s->pdf == 0) continue;
            sum += ToRGB(s->f) * (std::abs(s->wi.z) / s->pdf);  // the RGB basis
        }
        RGB r = sum / float(a.samples);
        std::cout << r.r << " " << r.g << " " << r.b << "\n";
        return 0;
    }
    Vector3f wi = ctx.shading.ToLocal(Direction(a.wi, "wi"));
    if (a.pdf) {
        std::cout << bxdf->PDF(wo, wi) << "\n";
    } else {
        RGB f = ToRGB(bxdf->f(wo, wi));  // the RGB basis
        std::cout << f.r << " " << f.g << " " << f.b << "\n";
    }
    return 0;
}

}  // namespace

void AddBsdfCommand(CLI::App &app, int *exitCode) {
    auto a = std::make_shared<BsdfArgs>();
    CLI::App *cmd = app.add_subcommand("bsdf", "Print a named material's BSDF value, pdf or albedo at a texture position");
    cmd->add_option("scene", a->scene, "scene file defining the material (MakeNamedMaterial)")->required();
    cmd->add_option("--material", a->material, "the named material")->required();
    cmd->add_option("--uv", a->uv, "texture position U V (default 0.5 0.5)")->expected(2)->allow_extra_args(false);
    cmd->add_option("--wi", a->wi, "incident direction X Y Z in the shading frame")->expected(3)->allow_extra_args(false);
    cmd->add_option("--wo", a->wo, "outgoing direction X Y Z (default 0 0 1)")->expected(3)->allow_extra_args(false);
    cmd->add_flag("--pdf", a->pdf, "print the sampling density of wi given wo instead of f");
    cmd->add_flag("--albedo", a->albedo, "print the directional albedo of wo (Monte Carlo) instead of f");
    cmd->add_option("--samples", a->samples, "Monte Carlo samples for --albedo (default 1e6)")->check(CLI::PositiveNumber);
    cmd->callback(GuardedCallback(exitCode, [a] { return RunBsdf(*a); }));
}

}  // namespace bendrt
