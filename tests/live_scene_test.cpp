// The live scene: a change through SetEdits renders exactly what the same Edit directive renders
// when the scene is loaded afresh — also where the texture is read through another texture and
// through a mix of named materials — only the changed part of a stack runs again, a failed change
// leaves the scene as it was, and render options change between renders without a reload.
#include <gtest/gtest.h>

#include "renderer/render/live_scene.h"
#include "renderer/scene/parser.h"
#include "tests/test_util.h"

namespace bendrt {
namespace {

// The matgen leather SVBRDF read directly by one quad and, on a second quad, through a `scale`
// texture (its Rd as a diffuse reflectance) inside a mix of named materials.
std::string Scene(const std::string &edits) {
    return test::SmallLitSceneHead() + R"(Texture "maps" "spectrum" "svbrdf" "string filename" ")" + test::Asset("leather.exr") + R"("
Texture "scaled" "spectrum" "scale" "texture tex" "maps" "float scale" 0.8
)" + edits + R"(
MakeNamedMaterial "measured" "string type" "svbrdf" "texture svbrdf" "maps"
MakeNamedMaterial "through" "string type" "diffuse" "texture reflectance" "scaled"
MakeNamedMaterial "both" "string type" "mix" "string materials" ["through" "measured"] "float amount" 0.5
AttributeBegin
  NamedMaterial "measured"
  Shape "bilinearmesh" "point3 P" [-2 -1 0 0 -1 0 -2 1 0 0 1 0] "point2 uv" [0 0 1 0 0 1 1 1]
AttributeEnd
NamedMaterial "both"
Shape "bilinearmesh" "point3 P" [0 -1 0 2 -1 0 0 1 0 2 1 0] "point2 uv" [0 0 1 0 0 1 1 1]
)";
}

const char kUndulate[] = R"(Edit "maps" "bend" "string band" "undulate" "float gain" 2)";
const char kThicken[] = R"(Edit "maps" "bend" "string band" "thicken" "float gain" 0.5 "string group" "Rs")";

std::vector<RGB> Pixels(LiveScene &live, RenderOptions o = {}) {
    o.quiet = true;
    return live.Render(o).film->Pixels();
}

std::vector<RGB> Fresh(const std::string &edits, RenderOptions o = {}) {
    o.quiet = true;
    LiveScene live(ParseSceneString(Scene(edits), "fresh.pbrt", "."), o);
    return Pixels(live, o);
}

// The edit entities of a directive, as the parser makes them.
std::vector<EditEntity> EditsOf(const std::string &directives) {
    return ParseSceneString(Scene(directives), "edits.pbrt", ".").edits;
}

bool Same(const std::vector<RGB> &a, const std::vector<RGB> &b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
        for (int c = 0; c < 3; ++c)
            if (a[i][c] != b[i][c]) return false;
    return true;
}

TEST(LiveScene, AnEditRendersWhatTheDirectiveRendersThroughTexturesAndMixes) {
    LiveScene live(ParseSceneString(Scene(""), "live.pbrt", "."), RenderOptions{});
    const auto plain = Pixels(live);
    live.SetEdits("maps", EditsOf(kUndulate));
    const auto edited = Pixels(live), reference = Fresh(kUndulate);
    EXPECT_TRUE(Same(edited, reference));
    EXPECT_FALSE(Same(edited, plain));
    // The quad that sees the texture only through "scaled" inside the mix changed too.
    const int w = 48;
    double changedRight = 0;
    for (int y = 0; y < 32; ++y)
        for (int x = w / 2 + 4; x < w; ++x) changedRight += std::abs(edited[y * w + x].Average() - plain[y * w + x].Average());
    EXPECT_GT(changedRight, 1e-3);
    // Back to no edits: the unedited image, bit for bit.
    live.SetEdits("maps", {});
    EXPECT_TRUE(Same(Pixels(live), plain));
}

TEST(LiveScene, OnlyTheEditsFromTheFirstChangedOneRunAgain) {
    LiveScene live(ParseSceneString(Scene(std::string(kUndulate) + "\n" + kThicken), "live.pbrt", "."), RenderOptions{});
    const TextureEditStack &stack = live.EditStack("maps");
    ASSERT_EQ(stack.results.size(), 2u);
    const Texture *first = stack.results[0].get(), *second = stack.results[1].get();
    // The same edits again (other locations): nothing runs.
    live.SetEdits("maps", EditsOf(std::string(kUndulate) + "\n" + kThicken));
    EXPECT_EQ(stack.results[0].get(), first);
    EXPECT_EQ(stack.results[1].get(), second);
    // The second changed: the first result is kept, the second made again.
    live.SetEdits("maps", EditsOf(std::string(kUndulate) + "\n" +
                                  R"(Edit "maps" "bend" "string band" "thicken" "float gain" 0.25 "string group" "Rs")"));
    EXPECT_EQ(stack.results[0].get(), first);
    EXPECT_NE(stack.results[1].get(), second);
    EXPECT_TRUE(Same(Pixels(live), Fresh(std::string(kUndulate) + "\n" +
                                         R"(Edit "maps" "bend" "string band" "thicken" "float gain" 0.25 "string group" "Rs")")));
    // A gain that differs in the last bit is a change.
    auto edits = EditsOf(kUndulate);
    std::vector<ParsedParameter> params = edits[0].params.Parameters();
    for (auto &p : params)
        if (p.name == "gain") p.numbers[0] = std::nextafter(2.0, 3.0);
    edits[0].params = ParameterDictionary(params);
    live.SetEdits("maps", edits);
    EXPECT_NE(live.EditStack("maps").results[0].get(), first);
}

TEST(LiveScene, AFailedChangeLeavesTheSceneAsItWas) {
    LiveScene live(ParseSceneString(Scene(kUndulate), "live.pbrt", "."), RenderOptions{});
    const auto before = Pixels(live);
    const Texture *result = live.EditStack("maps").results[0].get();
    auto errors = test::ErrorsOf([&] {
        live.SetEdits("maps", EditsOf(std::string(kUndulate) + "\n" + R"(Edit "maps" "bend" "string band" "nope")"));
    });
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].find("edits.pbrt:10:20"), std::string::npos) << errors[0];  // at "band"
    EXPECT_NE(errors[0].find("\"nope\""), std::string::npos) << errors[0];
    EXPECT_EQ(live.EditStack("maps").edits.size(), 1u);
    EXPECT_EQ(live.EditStack("maps").results[0].get(), result);
    EXPECT_TRUE(Same(Pixels(live), before));
    EXPECT_EQ(test::ErrorsOf([&] { live.SetEdits("scaled", {}); }),
              std::vector<std::string>{"\"scaled\": no editable texture of that name (maps)"});
}

TEST(LiveScene, MasksSetLiveReapplyTheEditsThatNameThem) {
    LiveScene live(ParseSceneString(Scene(""), "live.pbrt", "."), RenderOptions{});
    const auto plain = Pixels(live);
    MaskImage zero{256, 256, std::vector<float>(256 * 256, 0.f)}, one{256, 256, std::vector<float>(256 * 256, 1.f)};
    live.SetMask("m", zero);
    live.SetEdits("maps", EditsOf(std::string(kUndulate) + R"( "string mask" "m")"));
    EXPECT_TRUE(Same(Pixels(live), plain));  // alpha 0: the stored values
    live.SetMask("m", one);                   // the edit naming it runs again
    EXPECT_TRUE(Same(Pixels(live), Fresh(kUndulate)));
    EXPECT_FALSE(test::ErrorsOf([&] { live.SetMask("m", MaskImage{3, 3, std::vector<float>(9, 1.f)}); }).empty());
    EXPECT_TRUE(Same(Pixels(live), Fresh(kUndulate)));  // the failed mask was not kept
}

TEST(LiveScene, RenderOptionsChangeBetweenRendersAsOnTheCommandLine) {
    LiveScene live(ParseSceneString(Scene(""), "live.pbrt", "."), RenderOptions{});
    RenderOptions o;
    o.spp = 2;
    o.seed = 7;
    o.crop = std::array<float, 4>{0.25f, 0.75f, 0.5f, 1.f};
    EXPECT_TRUE(Same(Pixels(live, o), Fresh("", o)));
    EXPECT_EQ(live.Scene().GetSampler().SamplesPerPixel(), 2);
    EXPECT_TRUE(Same(Pixels(live), Fresh("")));
    EXPECT_EQ(live.Scene().GetSampler().SamplesPerPixel(), 4);
}

// The studio's preview: a resolution option renders what the scene file with that Film
// resolution renders (camera and sampler made for it), and leaving it out returns to the Film's.
TEST(LiveScene, AResolutionOptionRendersWhatThatFilmRenders) {
    LiveScene live(ParseSceneString(Scene(""), "live.pbrt", "."), RenderOptions{});
    RenderOptions o;
    o.resolution = Point2i{24, 16};
    o.spp = 2;
    std::string text = Scene("");
    const std::string film = R"(Film "rgb" "integer xresolution" 48 "integer yresolution" 32)";
    ASSERT_NE(text.find(film), std::string::npos);
    text.replace(text.find(film), film.size(), R"(Film "rgb" "integer xresolution" 24 "integer yresolution" 16)");
    RenderOptions fo;
    fo.spp = 2;
    fo.quiet = true;
    LiveScene small(ParseSceneString(text, "small.pbrt", "."), fo);
    const auto preview = Pixels(live, o);
    EXPECT_EQ(preview.size(), 24u * 16u);
    EXPECT_TRUE(Same(preview, Pixels(small, fo)));
    EXPECT_TRUE(Same(Pixels(live), Fresh("")));
    EXPECT_EQ(live.Scene().Resolution().x, 48);
    o.resolution = Point2i{0, 16};
    EXPECT_THROW(Pixels(live, o), UserError);
}

// A named diffuse material on the left quad, and an anonymous mix of it on the right one.
std::string MaterialScene(const std::string &reflectance) {
    return test::SmallLitSceneHead() + R"(MakeNamedMaterial "m" "string type" "diffuse" "rgb reflectance" )" + reflectance + R"(
MakeNamedMaterial "other" "string type" "conductor" "float roughness" 0.3
AttributeBegin
  NamedMaterial "m"
  Shape "bilinearmesh" "point3 P" [-2 -1 0 0 -1 0 -2 1 0 0 1 0]
AttributeEnd
Material "mix" "string materials" ["m" "other"] "float amount" 0.5
Shape "bilinearmesh" "point3 P" [0 -1 0 2 -1 0 0 1 0 2 1 0]
)";
}

ParsedParameter Rgb(const std::string &name, float r, float g, float b) {
    ParsedParameter p;
    p.type = "rgb";
    p.name = name;
    p.numbers = {r, g, b};
    return p;
}

TEST(LiveScene, AMaterialParameterChangeRendersWhatTheSceneFileSays) {
    LiveScene live(ParseSceneString(MaterialScene("[0.5 0.5 0.5]"), "m.pbrt", "."), RenderOptions{});
    // "Material #1" is the default material in force before any Material directive.
    EXPECT_EQ(live.Materials(), (std::vector<std::string>{"Material #1", "Material #2", "m", "other"}));
    live.SetMaterialParameters("m", {Rgb("reflectance", 0.2f, 0.4f, 0.6f)});
    LiveScene fresh(ParseSceneString(MaterialScene("[0.2 0.4 0.6]"), "f.pbrt", "."), RenderOptions{});
    const auto changed = Pixels(live), reference = Pixels(fresh);
    EXPECT_TRUE(Same(changed, reference));  // the mix on the right re-created with the new "m"
    // A misspelt parameter is the parser's error and changes nothing.
    auto errors = test::ErrorsOf([&] { live.SetMaterialParameters("m", {Rgb("reflectanse", 1, 1, 1)}); });
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].find("reflectanse"), std::string::npos) << errors[0];
    EXPECT_EQ(live.Material("m").params.Find("reflectanse"), nullptr);
    EXPECT_TRUE(Same(Pixels(live), reference));
    // The anonymous mix by its label.
    ParsedParameter amount;
    amount.type = "float";
    amount.name = "amount";
    amount.numbers = {1.0};
    live.SetMaterialParameters("Material #2", {amount});
    EXPECT_FALSE(Same(Pixels(live), reference));
    EXPECT_FALSE(test::ErrorsOf([&] { live.SetMaterialParameters("Material #1", {amount}); }).empty());
    EXPECT_FALSE(test::ErrorsOf([&] { live.SetMaterialParameters("Material #3", {amount}); }).empty());
}

}  // namespace
}  // namespace bendrt
