// Every registered plugin (material, texture, edit operator, mask type) has a documentation
// block, and README.md's reference is exactly what those blocks generate
// (scripts/update-docs.sh), so docs cannot drift.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <sstream>

#include <unistd.h>

#include "materials/material_registry.h"
#include "materials/textures/texture_registry.h"
#include "renderer/edits/edit_registry.h"
#include "renderer/edits/mask_registry.h"
#include "renderer/integrators/integrator.h"
#include "renderer/media/medium_registry.h"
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
    ExpectBlocks(MediumRegistry(), "### medium ");
    ExpectBlocks(IntegratorRegistry(), "### integrator ");
}

// The "| `type name` |" rows of a markdown block's parameter table.
std::set<std::string> TableParameters(const std::string &doc) {
    std::set<std::string> names;
    std::istringstream in(doc);
    for (std::string line; std::getline(in, line);)
        if (line.rfind("| `", 0) == 0) names.insert(line.substr(3, line.find('`', 3) - 3));
    return names;
}

std::set<std::string> SpecParameters(std::span<const EditParamSpec> specs) {
    std::set<std::string> names;
    for (const auto &p : specs) {
        EXPECT_TRUE(std::string(p.type) == "float" || std::string(p.type) == "integer" || std::string(p.type) == "string") << p.name;
        EXPECT_TRUE(p.min <= p.max) << p.name;
        names.insert(std::string(p.type) + " " + p.name);
    }
    return names;
}

// The studio makes its controls from the rows' parameter specs; they must be the documented ones.
TEST(Docs, EditOperatorParameterRowsAreTheDocumentedOnes) {
    for (const EditOperator *op : EditOperators()) {
        EXPECT_FALSE(op->params.empty()) << op->name;
        EXPECT_EQ(SpecParameters(op->params), TableParameters(op->doc)) << op->name;
    }
    EXPECT_EQ(SpecParameters(EditCommonParams()), TableParameters(kEditCommonDoc));
    EXPECT_EQ(TableParameters("| `float gain` | 1 |\n| x |\n"), std::set<std::string>{"float gain"});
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

std::vector<std::string> Lines(const std::string &text) {
    std::vector<std::string> v;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);)
        if (!l.empty()) v.push_back(l);
    return v;
}

// The measured-BTF table is timings, which no test may assert; but its generator
// (bench/btf_figures.py) must read benchmarks that exist, and the README's rows must be its rows,
// so that renaming a benchmark or hand-editing the table shows here.
TEST(Docs, BtfFiguresComeFromBenchmarksThatExist) {
    const std::string bench = (std::filesystem::path(BENDRT_BINARY).parent_path() / "bendrt_bench").string();
    if (access(bench.c_str(), X_OK) != 0) GTEST_SKIP() << "no " << bench << " in this tree";
    auto listed = test::RunCommand(bench + " --benchmark_list_tests");
    ASSERT_EQ(listed.exitCode, 0) << listed.err;
    const std::vector<std::string> existing = Lines(listed.out);
    const std::string script = "/usr/bin/python3 " + std::string(BENDRT_SOURCE_DIR) + "/bench/btf_figures.py";
    auto used = test::RunCommand(script + " --benchmarks");
    ASSERT_EQ(used.exitCode, 0) << used.err;
    ASSERT_FALSE(Lines(used.out).empty());
    for (const std::string &name : Lines(used.out))
        EXPECT_NE(std::find(existing.begin(), existing.end(), name), existing.end())
            << "bench/btf_figures.py reads " << name << ", which bendrt_bench does not have";
    auto labels = test::RunCommand(script + " --labels");
    ASSERT_EQ(labels.exitCode, 0) << labels.err;
    std::vector<std::string> readme;  // the first cells, the header's left out
    const auto table = test::ReadmeTable("btf-figures");
    for (size_t i = 1; i < table.size(); ++i)
        if (!table[i].empty()) readme.push_back(table[i][0]);
    EXPECT_EQ(readme, Lines(labels.out)) << "README.md's btf-figures rows: run scripts/readme-tables.sh --bench";
}

}  // namespace
}  // namespace bendrt
