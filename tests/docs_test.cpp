// Every registered plugin (material, texture, edit operator, mask type) has a documentation
// block, and README.md's reference is exactly what those blocks generate
// (scripts/update-docs.sh), so docs cannot drift.
#include <gtest/gtest.h>


#include "materials/material_registry.h"
#include "materials/textures/texture_registry.h"
#include "renderer/edits/edit_registry.h"
#include "renderer/edits/mask_registry.h"
#include "renderer/render/light_factory.h"
#include "renderer/render/reference.h"
#include "renderer/render/shape_factory.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

template <typename R>
void ExpectBlocks(const R &registry, const std::string &heading) {
    for (const auto &name : registry.Names()) {
        const auto *row = registry.Find(name);
        ASSERT_NE(row, nullptr) << name;
        ASSERT_NE(row->doc, nullptr) << name;
        EXPECT_EQ(std::string(row->doc).rfind(heading + "`" + name + "`", 0), 0u) << name;
    }
    EXPECT_EQ(registry.Find("no-such-plugin"), nullptr);
}

TEST(Docs, EveryRegisteredPluginHasADocumentationBlock) {
    ExpectBlocks(MaterialRegistry(), "### ");
    ExpectBlocks(TextureRegistry(), "### texture ");
    ExpectBlocks(EditOperatorRegistry(), "### edit ");
    ExpectBlocks(MaskTypeRegistry(), "### mask ");
    ExpectBlocks(ShapeRegistry(), "### shape ");
    ExpectBlocks(LightRegistry(), "### light ");
    ExpectBlocks(AreaLightRegistry(), "### area light ");
}

TEST(Docs, ReadmeReferenceIsGeneratedFromTheBlocks) {
    std::string readme = test::ReadFile(test::SourceDir() + "/README.md");
    size_t b = readme.find("<!-- BEGIN generated reference");
    size_t e = readme.find("<!-- END generated reference -->");
    ASSERT_NE(b, std::string::npos);
    ASSERT_NE(e, std::string::npos);
    b = readme.find('\n', b) + 1;
    EXPECT_EQ(readme.substr(b, e - b), FullReferenceMarkdown()) << "README.md is out of date: run bash scripts/update-docs.sh";
    for (const char *name : {"bend", "image"}) EXPECT_NE(readme.find(std::string("`") + name + "`"), std::string::npos);
}

TEST(Docs, HelpTopicsPrintTheRegistries) {
    for (const char *topic : {"edits", "masks", "materials", "textures", "shapes", "lights"}) {
        auto r = test::RunBendrt(std::string("help ") + topic);
        ASSERT_EQ(r.exitCode, 0) << topic << r.err;
        EXPECT_EQ(r.out, *ReferenceMarkdown(topic)) << topic;
    }
    EXPECT_NE(test::RunBendrt("help edits").out.find("### edit `bend`"), std::string::npos);
    EXPECT_NE(test::RunBendrt("help masks").out.find("### mask `image`"), std::string::npos);
    // Operator lists in --help come from the table too.
    for (const char *cmd : {"edit --help", "btf edit --help"})
        EXPECT_NE(test::RunBendrt(cmd).out.find("operator: " + EditOperatorRegistry().NameList()), std::string::npos) << cmd;
}

}  // namespace
}  // namespace bendrt
