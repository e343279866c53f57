// Material "mix" (pbrt-v4's MixMaterial): a frontal quad under a distant light, direct light
// only, renders (1 - amount) f_0 + amount f_1 — here against a single diffuse of the mixed
// albedo (0.75 * 0.2 + 0.25 * 0.8 = 0.35) — amount 0 and 1 are exactly the first and second
// material, mixes nest and may name materials defined later, and bad references are errors
// at the parameter.
#include <gtest/gtest.h>

#include "renderer/render/render_scene.h"
#include "renderer/scene/parser.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

const char kHead[] =
    "LookAt 0 0 5  0 0 0  0 1 0\nCamera \"orthographic\" \"float screenwindow\" [-1 1 -1 1]\n"
    "Sampler \"zsobol\" \"integer pixelsamples\" 64\nIntegrator \"path\" \"integer maxdepth\" 1\nPixelFilter \"box\"\n"
    "Film \"rgb\" \"integer xresolution\" 32 \"integer yresolution\" 32\nWorldBegin\n"
    "LightSource \"distant\" \"point3 from\" [0 0 5] \"point3 to\" [0 0 0] \"rgb L\" [1 1 1]\n"
    "MakeNamedMaterial \"dark\" \"string type\" \"diffuse\" \"rgb reflectance\" [0.2 0.2 0.2]\n"
    "MakeNamedMaterial \"bright\" \"string type\" \"diffuse\" \"rgb reflectance\" [0.8 0.8 0.8]\n";
const char kQuad[] = "Shape \"trianglemesh\" \"point3 P\" [-2 -2 0 2 -2 0 2 2 0 -2 2 0] \"integer indices\" [0 1 2 0 2 3]\n";

double Mean(const std::string &material) {
    auto img = test::RenderSceneText(std::string(kHead) + material + kQuad);
    return img.Mean(0, 0, img.width, img.height).g;
}

TEST(MixMaterial, ConvergesToTheMixedReflectance) {
    const double mixed = Mean("Material \"mix\" \"string materials\" [\"dark\" \"bright\"] \"float amount\" 0.25\n");
    const double single = Mean("Material \"diffuse\" \"rgb reflectance\" [0.35 0.35 0.35]\n");
    EXPECT_NEAR(mixed / single, 1.0, 0.015);
    EXPECT_NEAR(single, 0.35 / Pi, 0.002);  // R / pi at unit irradiance
    EXPECT_EQ(Mean("Material \"mix\" \"string materials\" [\"dark\" \"bright\"] \"float amount\" 0\n"),
              Mean("NamedMaterial \"dark\"\n"));
    EXPECT_EQ(Mean("Material \"mix\" \"string materials\" [\"dark\" \"bright\"] \"float amount\" 1\n"),
              Mean("NamedMaterial \"bright\"\n"));
    // Nested and defined after use: mix(dark, mix(dark, bright, 0.5), 0.5) = 0.75 dark + 0.25 bright.
    const double nested = Mean("MakeNamedMaterial \"outer\" \"string type\" \"mix\" \"string materials\" [\"dark\" \"inner\"]\n"
                               "MakeNamedMaterial \"inner\" \"string type\" \"mix\" \"string materials\" [\"dark\" \"bright\"]\n"
                               "NamedMaterial \"outer\"\n");
    EXPECT_NEAR(nested / single, 1.0, 0.02);
}

TEST(MixMaterial, BadReferencesAreErrorsAtTheParameter) {
    auto errors = [](const std::string &material) {
        return test::ErrorsOf([&] { RenderScene s(ParseSceneString(std::string(kHead) + material + kQuad, "m.pbrt", "."), RenderOptions{}); });
    };
    auto e = errors("Material \"mix\" \"string materials\" [\"dark\"]\n");
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0], "m.pbrt:11:16: mix: \"materials\" must name exactly two named materials");
    e = errors("Material \"mix\" \"string materials\" [\"dark\" \"nope\"]\n");
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0], "m.pbrt:11:16: mix: \"nope\": no named material of that name");
    e = errors("MakeNamedMaterial \"loop\" \"string type\" \"mix\" \"string materials\" [\"dark\" \"loop\"]\nNamedMaterial \"loop\"\n");
    ASSERT_GE(e.size(), 1u);
    EXPECT_NE(e[0].find("named material \"loop\" contains itself"), std::string::npos) << e[0];
}

}  // namespace
}  // namespace bendrt
