// bendrt mask and the scene's stroke-mask rows as a user meets them: outputs and stage images,
// one-line errors for bad input with no output file left behind, the SVM fallback with a
// warning on a material without repetition, the scene row equal to the CLI's mask (through an
// "image" mask of the CLI's output) and served from the disk cache the second time.
#include <gtest/gtest.h>

#include <cstdio>

#include <filesystem>

#include "materials/svbrdf_maps.h"
#include "renderer/edits/stroke_mask_input.h"
#include "renderer/render/render_scene.h"
#include "renderer/scene/parser.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

namespace fs = std::filesystem;

using test::Asset;

TEST(MaskCli, WritesTheMaskAndEveryStageImage) {
    const std::string dir = test::TempDir("mask-cli");
    auto r = test::RunBendrt("mask pushpins " + Asset("mesh.exr") + " --strokes " + Asset("mesh.strokes.png") + " -o " + dir +
                             "/m.exr --stages " + dir + "/stages --truth " + Asset("mesh.mask.png"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const char *stage : {"descriptors", "svm", "periods", "pushpin", "lattice", "flow+tps", "boundary"})
        EXPECT_NE(r.err.find(std::string("  ") + stage), std::string::npos) << stage << " missing from:\n" << r.err;
    // The reported figures, parsed, against the same figures computed here from the written mask
    // and the truth image (IoU of alpha >= 0.5 against truth > 0.5, texels of truth exactly 1/2
    // skipped; mean absolute difference), and against what the pipeline measures on mesh (0.993).
    double iou = -1, mae = -1;
    const size_t at = r.err.find(": IoU ");
    ASSERT_NE(at, std::string::npos) << r.err;
    ASSERT_EQ(std::sscanf(r.err.c_str() + at, ": IoU %lf, mean |alpha - truth| %lf", &iou, &mae), 2) << r.err;
    for (const char *f : {"svm-alpha.png", "pushpin-response.png", "lattice-input.png", "lattice.png", "model-tile.png",
                          "average-tile-mask.png", "alpha.png", "error.png"})
        EXPECT_TRUE(fs::exists(dir + "/stages/" + f)) << f;
    auto px = test::ReadImagePixels(dir + "/m.exr");
    ASSERT_EQ(px.size(), 256u * 256u);
    size_t fg = 0;
    for (float a : px) {
        EXPECT_TRUE(a >= 0 && a <= 1);
        fg += a >= 0.5f;
    }
    EXPECT_GT(fg, px.size() / 4);  // the threads are about half the mesh
    auto truth = test::ReadImagePixels(Asset("mesh.mask.png"));
    ASSERT_EQ(truth.size(), px.size());
    size_t inter = 0, uni = 0;
    double err = 0;
    for (size_t i = 0; i < px.size(); ++i) {
        err += std::abs(px[i] - truth[i]);
        if (truth[i] == 0.5f) continue;
        const bool a = px[i] >= 0.5f, t = truth[i] > 0.5f;
        inter += a && t;
        uni += a || t;
    }
    EXPECT_NEAR(iou, double(inter) / double(uni), 5e-5);  // printed with 4 decimals
    EXPECT_NEAR(mae, err / double(px.size()), 5e-5);
    EXPECT_GT(iou, 0.98);
    EXPECT_LT(fg, px.size() * 3 / 4);
    // Deterministic for a seed: a second run writes the same mask.
    auto again = test::RunBendrt("mask pushpins " + Asset("mesh.exr") + " --strokes " + Asset("mesh.strokes.png") + " -o " +
                                 dir + "/again.exr --quiet");
    ASSERT_EQ(again.exitCode, 0) << again.err;
    EXPECT_EQ(test::ReadImagePixels(dir + "/again.exr"), px);
}

TEST(MaskCli, BadInputIsAOneLineErrorAndLeavesNoOutput) {
    const std::string dir = test::TempDir("mask-bad");
    const int n = 256;
    std::vector<float> none(size_t(n) * n * 3, 0.f), fgOnly = none, wrong(64 * 64 * 3, 0.f);
    for (int i = 0; i < 50; ++i) fgOnly[size_t(i) * 3] = 1;
    test::WriteImagePixels(dir + "/none.png", n, n, 3, none);
    test::WriteImagePixels(dir + "/fg-only.png", n, n, 3, fgOnly);
    test::WriteImagePixels(dir + "/small.png", 64, 64, 3, wrong);
    test::WriteFile(dir + "/garbage.png", "not a png");
    const std::string mesh = Asset("mesh.exr");
    const std::pair<std::string, std::string> cases[] = {
        {"mask pushpins " + mesh + " --strokes " + dir + "/small.png", "small.png: strokes are 64x64, the material 256x256"},
        {"mask pushpins " + mesh + " --strokes " + dir + "/none.png", "none.png: strokes: no foreground stroke"},
        {"mask svm " + mesh + " --strokes " + dir + "/fg-only.png", "fg-only.png: strokes: no background stroke"},
        {"mask appprop " + mesh + " --strokes " + dir + "/garbage.png", "garbage.png: cannot read strokes"},
        {"mask pushpins " + dir + "/missing.exr --strokes " + Asset("mesh.strokes.png"), "missing.exr"},
        {"mask lasso " + mesh + " --strokes " + Asset("mesh.strokes.png"),
         "unknown method \"lasso\" (methods: pushpins, svm, appprop)"},
        // A mask type that is not computed from strokes is no method of `bendrt mask`.
        {"mask image " + mesh + " --strokes " + Asset("mesh.strokes.png"), "unknown method \"image\""},
    };
    for (const auto &[args, message] : cases) {
        auto r = test::RunBendrt(args + " -o " + dir + "/out.png");
        EXPECT_EQ(r.exitCode, 1) << args;
        EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
        EXPECT_FALSE(fs::exists(dir + "/out.png")) << args;
    }
    auto r = test::RunBendrt("mask svm " + mesh + " --strokes " + Asset("mesh.strokes.png") + " -o " + dir + "/out.tif");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.err.find("-o must name a .png"), std::string::npos) << r.err;
}

TEST(MaskCli, NoLatticeIsAnErrorUnlessTheSvmFallbackIsAskedFor) {
    // Steel's regions share every mean parameter: no plane has a pattern to find.
    const std::string dir = test::TempDir("mask-steel");
    const std::string args = "mask pushpins " + Asset("steel.exr") + " --strokes " + Asset("steel.strokes.png") + " -o " + dir;
    auto refused = test::RunBendrt(args + "/p.exr --quiet");
    EXPECT_EQ(refused.exitCode, 1);
    EXPECT_NE(refused.err.find("Error: mask: pushpins could not build a tile mask: no repetition found in any of its 14 planes "
                               "(the lightness, every feature, the height, their PCA, the SVM's alpha); nothing written "
                               "(--fallback svm writes the SVM mask instead)"),
              std::string::npos)
        << refused.err;
    EXPECT_FALSE(fs::exists(dir + "/p.exr"));
    auto p = test::RunBendrt(args + "/p.exr --quiet --fallback svm");
    auto s = test::RunBendrt("mask svm " + Asset("steel.exr") + " --strokes " + Asset("steel.strokes.png") + " -o " + dir +
                             "/s.exr --quiet");
    ASSERT_EQ(p.exitCode, 0) << p.err;
    ASSERT_EQ(s.exitCode, 0) << s.err;
    EXPECT_NE(p.err.find("Warning: pushpins: no repetition found in any of its 14 planes (the lightness, every feature, "
                         "the height, their PCA, the SVM's alpha); the mask is the SVM classification"),
              std::string::npos)
        << p.err;
    EXPECT_EQ(test::ReadImagePixels(dir + "/p.exr"), test::ReadImagePixels(dir + "/s.exr"));
    auto bad = test::RunBendrt(args + "/q.exr --quiet --fallback appprop");
    EXPECT_EQ(bad.exitCode, 2) << bad.err;
    // A pattern plane the material does not have: an error listing those it has, nothing written.
    auto plane = test::RunBendrt(args + "/q.exr --quiet --pattern Rx.Q");
    EXPECT_EQ(plane.exitCode, 1) << plane.err;
    EXPECT_NE(plane.err.find("Error: mask: pushpins: pattern \"Rx.Q\": no such plane (auto, lightness, Rd.R, Rd.G, Rd.B, Rs.R, "
                             "Rs.G, Rs.B, ln1p.nu, ln1p.nv, N.X, N.Y, H, pca, svm)"),
              std::string::npos)
        << plane.err;
    EXPECT_FALSE(fs::exists(dir + "/q.exr"));
    // A material with a lattice needs no fallback: the flag changes nothing there.
    auto mesh = test::RunBendrt("mask pushpins " + Asset("mesh.exr") + " --strokes " + Asset("mesh.strokes.png") + " -o " + dir +
                                "/m.exr --quiet --fallback svm");
    ASSERT_EQ(mesh.exitCode, 0) << mesh.err;
    EXPECT_EQ(mesh.err.find("Warning"), std::string::npos) << mesh.err;
}

TEST(MaskScene, PushpinsRowEqualsTheCliMaskAndIsCachedOnDisk) {
    const std::string dir = test::TempDir("mask-scene"), cache = dir + "/cache";
    setenv("BENDRT_CACHE_DIR", cache.c_str(), 1);
    fs::copy_file(Asset("leather.exr"), dir + "/leather.exr");
    fs::copy_file(Asset("leather.strokes.png"), dir + "/strokes.png");
    auto cli = test::RunBendrt("mask pushpins " + dir + "/leather.exr --strokes " + dir + "/strokes.png -o " + dir +
                               "/cli.exr --quiet");
    ASSERT_EQ(cli.exitCode, 0) << cli.err;
    const std::string head = "WorldBegin\nTexture \"t\" \"spectrum\" \"svbrdf\" \"string filename\" \"leather.exr\"\n";
    const std::string edit = "Edit \"t\" \"bend\" \"string band\" \"roughen\" \"float gain\" 3 \"string mask\" \"m\"\n";
    auto planes = [&](const std::string &mask) {
        RenderScene s(ParseSceneString(head + mask + edit, "m.pbrt", dir), RenderOptions{});
        auto maps = std::dynamic_pointer_cast<const SvbrdfMaps>(s.FindTexture("t")->EditData());
        std::vector<float> all;
        for (int p = 0; p < maps->Stack().NumPlanes(); ++p) {
            auto v = maps->Stack().Plane(p);
            all.insert(all.end(), v.begin(), v.end());
        }
        return all;
    };
    const std::string row = "Mask \"m\" \"pushpins\" \"string texture\" \"t\" \"string strokes\" \"strokes.png\"\n";
    auto viaRow = planes(row);
    auto count = [&] { return std::distance(fs::directory_iterator(cache + "/masks"), fs::directory_iterator{}); };
    EXPECT_EQ(count(), 1);
    EXPECT_EQ(planes("Mask \"m\" \"image\" \"string filename\" \"cli.exr\"\n"), viaRow);
    EXPECT_EQ(planes(row), viaRow);  // the second load: the same edit, no new cache entry
    EXPECT_EQ(count(), 1);
    // The cache answers for the same inputs (and only for them).
    MaskMaterial m = LoadMaskMaterial(dir + "/leather.exr");
    StrokeLabels s = ReadStrokes(dir + "/strokes.png", m.features.Width(), m.features.Height());
    bool cached = false;
    CachedStrokeMask(StrokeMaskMethod::Pushpins, m, s, StrokeMaskOptions{}, &cached);
    EXPECT_TRUE(cached);
    CachedStrokeMask(StrokeMaskMethod::Svm, m, s, StrokeMaskOptions{}, &cached);
    EXPECT_FALSE(cached);
    // A fallback (steel: no repetition) is never cached: the second call computes again.
    MaskMaterial steel = LoadMaskMaterial(Asset("steel.exr"));
    StrokeLabels ss = ReadStrokes(Asset("steel.strokes.png"), 256, 256);
    const auto entries = count();
    auto first = CachedStrokeMask(StrokeMaskMethod::Pushpins, steel, ss, StrokeMaskOptions{}, &cached);
    EXPECT_FALSE(cached);
    ASSERT_TRUE(first.fallback);
    auto again = CachedStrokeMask(StrokeMaskMethod::Pushpins, steel, ss, StrokeMaskOptions{}, &cached);
    EXPECT_FALSE(cached);
    EXPECT_EQ(count(), entries);
    ASSERT_EQ(first.warnings.size(), 1u);
    EXPECT_EQ(again.warnings, first.warnings);
    EXPECT_EQ(again.alpha, first.alpha);
    // In a scene the fallback renders, warned at its Mask directive.
    {
        fs::copy_file(Asset("steel.exr"), dir + "/steel.exr");
        fs::copy_file(Asset("steel.strokes.png"), dir + "/steel-strokes.png");
        test::CaptureDiagnostics diag;
        RenderScene sc(ParseSceneString("WorldBegin\nTexture \"s\" \"spectrum\" \"svbrdf\" \"string filename\" \"steel.exr\"\n"
                                        "Mask \"m\" \"pushpins\" \"string texture\" \"s\" \"string strokes\" \"steel-strokes.png\"\n"
                                        "Edit \"s\" \"bend\" \"string band\" \"roughen\" \"float gain\" 2 \"string mask\" \"m\" \"string group\" \"Rs\"\n",
                                        "steel.pbrt", dir),
                       RenderOptions{});
        bool warned = false;
        for (const auto &line : diag.lines)
            warned |= line.find("steel.pbrt:3:1: pushpins: no repetition found") != std::string::npos;
        EXPECT_TRUE(warned);
    }
    // Errors point at the parameter.
    auto e = test::ErrorsOf([&] {
        RenderScene sc(ParseSceneString(head + "Mask \"m\" \"pushpins\" \"string texture\" \"nope\" \"string strokes\" \"strokes.png\"\n" + edit,
                                        "m.pbrt", dir),
                       RenderOptions{});
    });
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0].rfind("m.pbrt:3:21: pushpins mask: \"nope\": no texture of that name defined before the Mask", 0), 0u)
        << "[" << e[0] << "]";
    // The pattern plane and the boundary step as parameters: their own errors, at them; the other
    // methods have neither (an unused parameter is an error).
    auto errorsOf = [&](const std::string &params, const std::string &method = "pushpins") {
        return test::ErrorsOf([&] {
            RenderScene sc(ParseSceneString(head + "Mask \"m\" \"" + method + "\" \"string texture\" \"t\" \"string strokes\" \"strokes.png\" " +
                                                params + "\n" + edit,
                                            "m.pbrt", dir),
                           RenderOptions{});
        });
    };
    e = errorsOf("\"string boundary\" \"soft\"");
    ASSERT_EQ(e.size(), 1u);
    EXPECT_NE(e[0].find("m.pbrt:3:"), std::string::npos) << e[0];
    EXPECT_NE(e[0].find("pushpins mask: \"boundary\" must be \"area-share\" or \"recombined\", not \"soft\""), std::string::npos) << e[0];
    e = errorsOf("\"string pattern\" \"Rx.Q\"");
    ASSERT_EQ(e.size(), 1u);
    EXPECT_NE(e[0].find("pattern \"Rx.Q\": no such plane (auto, lightness, Rd.R"), std::string::npos) << e[0];
    e = errorsOf("\"string pattern\" \"svm\"", "svm");
    ASSERT_EQ(e.size(), 1u);
    EXPECT_NE(e[0].find("\"pattern\""), std::string::npos) << e[0];
    // A named plane is used: the lightness of the leather gives a mask of its own, not the auto one.
    EXPECT_TRUE(errorsOf("\"string pattern\" \"lightness\" \"string boundary\" \"recombined\"").empty());
    setenv("BENDRT_CACHE_DIR", (test::TempRoot() + "/cache").c_str(), 1);
}

}  // namespace
}  // namespace bendrt
