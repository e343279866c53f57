// pbrt-v4's path regularization ("bool regularize" on the Integrator): after a non-specular bounce,
// microfacet lobes widen (alpha doubled into [0.1, 0.3]) so light paths through mirrors and glass
// become samplable by light sampling. The converged image is biased on purpose; what the tests can
// hold is the rule itself and where it applies.
#include <gtest/gtest.h>

#include "materials/material_registry.h"
#include "materials/microfacet.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

TEST(Regularize, DoublesSmallRoughnessIntoPointOneToPointThree) {
    auto regularized = [](float a) {
        TrowbridgeReitzDistribution d(a, a);
        d.Regularize();
        return d.alphaX();
    };
    EXPECT_FLOAT_EQ(regularized(0), 0.1f);
    EXPECT_FLOAT_EQ(regularized(0.04f), 0.1f);
    EXPECT_FLOAT_EQ(regularized(0.12f), 0.24f);
    EXPECT_FLOAT_EQ(regularized(0.2f), 0.3f);
    EXPECT_FLOAT_EQ(regularized(0.5f), 0.5f);  // rough lobes are left alone
}

TEST(Regularize, ASmoothMirrorBecomesGlossyOnlyWhenThePathAsks) {
    NamedTextures textures;
    std::string dir = ".";
    ParameterDictionary params;
    auto mirror = CreateMaterial("conductor", MaterialCreateContext{params, FileLoc{}, textures, dir});
    ScratchBuffer scratch;
    MaterialEvalContext ctx{TextureEvalContext{}, Vector3f(0, 0, 1), Frame()};
    EXPECT_TRUE(mirror->GetBxDF(ctx, scratch)->IsSpecular());
    ctx.regularize = true;
    const BxDF *glossy = mirror->GetBxDF(ctx, scratch);
    EXPECT_FALSE(glossy->IsSpecular());
    // Alpha 0.1: reflection 10 degrees off the mirror direction is still likely.
    const Vector3f wo = Normalize(Vector3f(0.3f, 0, 1)), wi = Normalize(Vector3f(-0.3f, 0.05f, 1));
    EXPECT_GT(glossy->PDF(wo, wi), 0.1f);
}

TEST(Regularize, IsReadFromTheIntegrator) {
    const std::string scene = "Integrator \"volpath\" \"bool regularize\" true\nWorldBegin\nShape \"sphere\"\n";
    test::CaptureDiagnostics diagnostics;
    RenderScene s(ParseSceneString(scene, "r.pbrt"), RenderOptions{});
    EXPECT_TRUE(s.Integrator().regularize);
    EXPECT_TRUE(diagnostics.lines.empty()) << ::testing::PrintToString(diagnostics.lines);
}

}  // namespace
}  // namespace bendrt
