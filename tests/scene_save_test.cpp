// Writing a live scene back: the saved file, loaded afresh, renders the live scene's image bit for
// bit — its edit stacks (also a Python "number" parameter and a masked edit), a mask set live
// (written beside it) and a material changed live — and holds each edit once.
#include <gtest/gtest.h>

#include <filesystem>

#include "renderer/render/live_scene.h"
#include "renderer/render/scene_save.h"
#include "renderer/scene/parser.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

std::string SceneText() {
    return test::SmallLitSceneHead() + R"(Texture "maps" "spectrum" "svbrdf" "string filename" ")" + test::Asset("leather.exr") + R"("
Edit "maps" "bend" "string band" "undulate"
    "float gain" 2   # continues on a second line
MakeNamedMaterial "m" "string type" "diffuse" "rgb reflectance" [0.5 0.5 0.5]
AttributeBegin
  Material "svbrdf" "texture svbrdf" "maps"
  Shape "bilinearmesh" "point3 P" [-2 -1 0 0 -1 0 -2 1 0 0 1 0] "point2 uv" [0 0 1 0 0 1 1 1]
AttributeEnd
NamedMaterial "m"
Shape "bilinearmesh" "point3 P" [0 -1 0 2 -1 0 0 1 0 2 1 0]
)";
}

ParsedParameter Param(const std::string &type, const std::string &name, std::vector<double> numbers,
                      std::vector<std::string> strings = {}) {
    ParsedParameter p;
    p.type = type;
    p.name = name;
    p.numbers = std::move(numbers);
    p.strings = std::move(strings);
    return p;
}

std::vector<RGB> Render(LiveScene &live) {
    RenderOptions o;
    o.quiet = true;
    return live.Render(o).film->Pixels();
}

TEST(SceneSave, TheSavedFileRendersTheLiveScene) {
    const std::string dir = test::TempDir("scene-save");
    test::WriteFile(dir + "/scene.pbrt", SceneText());
    LiveScene live(ParseSceneFile(dir + "/scene.pbrt"), RenderOptions{});
    EditEntity bend, masked;
    bend.type = "bend";
    bend.params = ParameterDictionary({Param("string", "band", {}, {"undulate"}), Param("number", "gain", {3})});
    masked.type = "bend";
    masked.params = ParameterDictionary({Param("string", "band", {}, {"thicken"}), Param("float", "gain", {0.1 + 0.2}),
                                         Param("string", "group", {}, {"Rs"}), Param("string", "mask", {}, {"half"})});
    MaskImage half{256, 256, std::vector<float>(256 * 256)};
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x) half.alpha[size_t(y) * 256 + x] = x < 128 ? 1.f : 0.25f;
    live.SetMask("half", half);
    live.SetEdits("maps", {bend, masked});
    live.SetMaterialParameters("m", {Param("rgb", "reflectance", {0.2, 0.4, 0.6})});
    const auto expected = Render(live);

    auto files = SaveLiveScene(live, dir + "/saved.pbrt");
    ASSERT_EQ(files.size(), 2u);  // the scene and the mask
    EXPECT_TRUE(std::filesystem::exists(dir + "/saved.half.exr"));
    LiveScene saved(ParseSceneFile(dir + "/saved.pbrt"), RenderOptions{});
    ASSERT_EQ(saved.EditStack("maps").edits.size(), 2u);  // the file's own Edit replaced, not kept
    auto got = Render(saved);
    ASSERT_EQ(got.size(), expected.size());
    size_t differ = 0;
    for (size_t i = 0; i < got.size(); ++i)
        for (int c = 0; c < 3; ++c) differ += got[i][c] != expected[i][c];
    EXPECT_EQ(differ, 0u);
    const std::string text = test::ReadFile(dir + "/saved.pbrt");
    EXPECT_NE(text.find("\"float gain\" [ 3 ]"), std::string::npos) << text;  // the number as the operator read it
    EXPECT_NE(text.find("\"float gain\" [ 0.30000000000000004 ]"), std::string::npos) << text;
    EXPECT_EQ(text.find("\"float gain\" 2 "), std::string::npos) << text;  // the file's own Edit is gone
    EXPECT_NE(text.find("# continues on a second line"), std::string::npos);  // comments stay
}

TEST(SceneSave, RefusesWhatItCannotWriteFaithfully) {
    const std::string dir = test::TempDir("scene-save-errors");
    test::WriteFile(dir + "/scene.pbrt", SceneText());
    LiveScene live(ParseSceneFile(dir + "/scene.pbrt"), RenderOptions{});
    auto other = test::ErrorsOf([&] { SaveLiveScene(live, test::TempDir("scene-save-elsewhere") + "/x.pbrt"); });
    ASSERT_EQ(other.size(), 1u);
    EXPECT_NE(other[0].find("save it there"), std::string::npos) << other[0];
    EXPECT_FALSE(test::ErrorsOf([&] { SaveLiveScene(live, dir + "/scene.pbrt"); }).empty());
    LiveScene text(ParseSceneString(SceneText(), "text.pbrt", dir), RenderOptions{});
    EXPECT_FALSE(test::ErrorsOf([&] { SaveLiveScene(text, dir + "/y.pbrt"); }).empty());
    live.SetMaterialParameters("Material #1", {Param("rgb", "reflectance", {0.1, 0.1, 0.1})});
    auto def = test::ErrorsOf([&] { SaveLiveScene(live, dir + "/z.pbrt"); });
    ASSERT_EQ(def.size(), 1u);
    EXPECT_NE(def[0].find("default material"), std::string::npos) << def[0];
    EXPECT_FALSE(std::filesystem::exists(dir + "/z.pbrt"));
}

}  // namespace
}  // namespace bendrt
