// Every registered material and texture class has a documentation block, and README.md's
// reference is exactly what those blocks generate (scripts/update-docs.sh), so docs cannot drift.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "materials/material_registry.h"
#include "materials/textures/texture_registry.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

TEST(Docs, EveryRegisteredPluginHasADocumentationBlock) {
    for (const auto &m : RegisteredMaterials()) {
        const char *doc = MaterialDoc(m);
        ASSERT_NE(doc, nullptr) << m;
        EXPECT_EQ(std::string(doc).rfind("### `" + m + "`", 0), 0u) << m;
    }
    for (const auto &t : RegisteredTextures()) {
        const char *doc = TextureDoc(t);
        ASSERT_NE(doc, nullptr) << t;
        EXPECT_EQ(std::string(doc).rfind("### texture `" + t + "`", 0), 0u) << t;
    }
    EXPECT_EQ(MaterialDoc("no-such-material"), nullptr);
}

TEST(Docs, ReadmeReferenceIsGeneratedFromTheBlocks) {
    std::ifstream in(test::SourceDir() + "/README.md");
    std::stringstream ss;
    ss << in.rdbuf();
    std::string readme = ss.str();
    size_t b = readme.find("<!-- BEGIN generated reference");
    size_t e = readme.find("<!-- END generated reference -->");
    ASSERT_NE(b, std::string::npos);
    ASSERT_NE(e, std::string::npos);
    b = readme.find('\n', b) + 1;
    std::string expected = MaterialReferenceMarkdown() + "\n" + TextureReferenceMarkdown();
    EXPECT_EQ(readme.substr(b, e - b), expected) << "README.md is out of date: run bash scripts/update-docs.sh";
}

}  // namespace
}  // namespace bendrt
