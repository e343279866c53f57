// Scene parser: every directive, exact error text with locations (1-based columns).
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/test_util.h"

namespace bendrt {
namespace {

using test::ErrorsOf;

SceneDescription Parse(const std::string &text, const std::string &dir = ".") {
    return ParseSceneString(text, "t.pbrt", dir);
}

TEST(Tokenizer, TokensCommentsStringsAndBrackets) {
    auto t = Tokenizer::FromString("Shape \"sphere\"# comment\n[1 2]\"a\\\"b\"", "x");
    std::vector<std::string> toks;
    std::vector<int> cols;
    while (auto tok = t->Next()) {
        toks.emplace_back(tok->text);
        cols.push_back(tok->loc.column);
    }
    ASSERT_EQ(toks, (std::vector<std::string>{"Shape", "\"sphere\"", "[", "1", "2", "]", "\"a\\\"b\""}));
    EXPECT_EQ(cols, (std::vector<int>{1, 7, 1, 2, 4, 5, 6}));
    Token q{"\"a\\\"b\\n\"", {}};
    EXPECT_EQ(q.Dequoted(), "a\"b\n");
}

TEST(Parser, OptionsBlockEntities) {
    auto s = Parse(R"(
LookAt 0 0 -5  0 0 0  0 1 0
Camera "perspective" "float fov" [ 30 ]
Sampler "independent" "integer pixelsamples" 8
Integrator "path" "integer maxdepth" [ 3 ]
PixelFilter "triangle"
Film "rgb" "integer xresolution" [ 64 ] "integer yresolution" 32 "string filename" "x.exr"
    "float cropwindow" [0 0.5 0 1]
WorldBegin
)");
    EXPECT_EQ(s.camera.type, "perspective");
    EXPECT_FLOAT_EQ(s.camera.params.GetOneFloat("fov", 0), 30);
    EXPECT_EQ(s.sampler.type, "independent");
    EXPECT_EQ(s.integrator.params.GetOneInt("maxdepth", 0), 3);
    EXPECT_EQ(s.filter.type, "triangle");
    EXPECT_EQ(s.film.params.GetOneInt("yresolution", 0), 32);
    EXPECT_EQ(s.film.params.GetFloatArray("cropwindow").size(), 4u);
    // LookAt from -5 z towards the origin: the world origin is 5 units ahead on +z.
    Point3f o = s.camera.cameraFromWorld.ApplyPoint(Point3f(0, 0, 0));
    EXPECT_NEAR(o.z, 5, 1e-5);
    Point3f right = s.camera.cameraFromWorld.ApplyPoint(Point3f(1, 0, -5));
    EXPECT_NEAR(right.x, 1, 1e-5);  // left-handed: world +x is camera +x (image right)
}

TEST(Parser, DefaultsMatchPbrtV4) {
    auto s = Parse("WorldBegin\n");
    EXPECT_EQ(s.camera.type, "perspective");
    EXPECT_EQ(s.sampler.type, "zsobol");
    EXPECT_EQ(s.filter.type, "gaussian");
    EXPECT_EQ(s.integrator.type, "volpath");
    EXPECT_EQ(s.film.type, "rgb");
}

TEST(Parser, TransformsComposeLikePbrt) {
    auto s = Parse(R"(WorldBegin
Translate 1 2 3
Scale 2 2 2
Rotate 90 0 0 1
Shape "sphere"
Identity
ConcatTransform [1 0 0 0  0 1 0 0  0 0 1 0  5 6 7 1]
Shape "sphere"
Transform [2 0 0 0  0 2 0 0  0 0 2 0  0 0 0 1]
CoordinateSystem "mine"
Identity
CoordSysTransform "mine"
Shape "sphere"
)");
    ASSERT_EQ(s.shapes.size(), 3u);
    // CTM = T * S * R applied to (1,0,0): R -> (0,1,0), S -> (0,2,0), T -> (1,4,3).
    Point3f p = s.shapes[0].renderFromObject.ApplyPoint(Point3f(1, 0, 0));
    EXPECT_NEAR(p.x, 1, 1e-5);
    EXPECT_NEAR(p.y, 4, 1e-5);
    EXPECT_NEAR(p.z, 3, 1e-5);
    // Column-major 16 numbers: translation in elements 12..14.
    Point3f q = s.shapes[1].renderFromObject.ApplyPoint(Point3f(0, 0, 0));
    EXPECT_NEAR(q.x, 5, 1e-5);
    EXPECT_NEAR(q.z, 7, 1e-5);
    Point3f r = s.shapes[2].renderFromObject.ApplyPoint(Point3f(1, 1, 1));
    EXPECT_NEAR(r.y, 2, 1e-5);
}

TEST(Parser, AttributesMaterialsLightsTexturesAndInstances) {
    auto s = Parse(R"(WorldBegin
Texture "checks" "spectrum" "checkerboard" "float uscale" 4
Texture "r" "float" "constant" "float value" 0.2
MakeNamedMaterial "red" "string type" "diffuse" "rgb reflectance" [0.5 0 0]
AttributeBegin
  AreaLightSource "diffuse" "rgb L" [4 4 4] "bool twosided" true
  Material "conductor" "texture roughness" "r"
  ReverseOrientation
  Translate 0 1 0
  Shape "sphere" "float radius" 2
AttributeEnd
NamedMaterial "red"
Shape "trianglemesh" "point3 P" [0 0 0 1 0 0 0 1 0]
LightSource "point" "rgb I" [1 1 1]
ObjectBegin "thing"
  Shape "sphere"
ObjectEnd
Translate 3 0 0
ObjectInstance "thing"
Attribute "shape" "float radius" 7
Shape "sphere"
)");
    ASSERT_EQ(s.textures.size(), 2u);
    EXPECT_TRUE(s.textures[1].isFloat);
    ASSERT_EQ(s.shapes.size(), 3u);
    EXPECT_EQ(s.shapes[0].areaLight, 0);
    EXPECT_TRUE(s.shapes[0].reverseOrientation);
    EXPECT_EQ(s.materials[s.shapes[0].material.index].type, "conductor");
    EXPECT_EQ(s.shapes[1].areaLight, -1);  // AttributeEnd restored the state
    EXPECT_FALSE(s.shapes[1].reverseOrientation);
    EXPECT_EQ(s.shapes[1].material.named, "red");
    EXPECT_FLOAT_EQ(s.shapes[2].params.GetOneFloat("radius", 0), 7);
    ASSERT_EQ(s.instances.count("thing"), 1u);
    EXPECT_EQ(s.instances["thing"].shapes.size(), 1u);
    ASSERT_EQ(s.instanceUses.size(), 1u);
    EXPECT_NEAR(s.instanceUses[0].renderFromInstance.ApplyPoint(Point3f()).x, 3, 1e-6);
    EXPECT_EQ(s.lights.size(), 1u);
    EXPECT_EQ(s.areaLights[0].params.GetOneBool("twosided", false), true);
}

TEST(Parser, CameraCoordinateSystemIsRecorded) {
    auto s = Parse(R"(LookAt 1 2 3  1 2 10  0 1 0
Camera "perspective"
WorldBegin
CoordSysTransform "camera"
Shape "sphere"
)");
    // The shape sits at the camera: its object origin maps to the eye point.
    Point3f p = s.shapes[0].renderFromObject.ApplyPoint(Point3f(0, 0, 0));
    EXPECT_NEAR(p.x, 1, 1e-5);
    EXPECT_NEAR(p.y, 2, 1e-5);
    EXPECT_NEAR(p.z, 3, 1e-5);
    EXPECT_EQ(ErrorsOf([] { Parse("WorldBegin\nCoordSysTransform \"nowhere\"\n"); }),
              (std::vector<std::string>{"t.pbrt:2:1: Couldn't find named coordinate system \"nowhere\""}));
}

TEST(Parser, ParameterTypes) {
    auto s = Parse(R"(WorldBegin
Shape "x" "integer i" [1 2] "float f" 1.5 "point2 p2" [1 2] "point3 p3" [1 2 3] "vector3 v" [0 0 1]
  "normal n" [0 1 0] "normal3 n3" [1 0 0] "bool b" true "bool qb" "false" "string s" "hi" "texture t" "tex"
  "rgb c" [0.1 0.2 0.3] "blackbody bb" 6500 "spectrum sp" [400 0.5 700 0.5] "spectrum named" "metal-Cu-eta"
)");
    const auto &p = s.shapes[0].params;
    EXPECT_EQ(p.GetIntArray("i"), (std::vector<int>{1, 2}));
    EXPECT_FLOAT_EQ(p.GetOneFloat("f", 0), 1.5f);
    EXPECT_FLOAT_EQ(p.GetOnePoint2f("p2", {}).y, 2);
    EXPECT_FLOAT_EQ(p.GetOnePoint3f("p3", {}).z, 3);
    EXPECT_FLOAT_EQ(p.GetOneVector3f("v", {}).z, 1);
    EXPECT_FLOAT_EQ(p.GetNormal3fArray("n")[0].y, 1);
    EXPECT_FLOAT_EQ(p.GetNormal3fArray("n3")[0].x, 1);
    EXPECT_TRUE(p.GetOneBool("b", false));
    EXPECT_FALSE(p.GetOneBool("qb", true));
    EXPECT_EQ(p.GetOneString("s", ""), "hi");
    EXPECT_EQ(p.GetTexture("t"), "tex");
    EXPECT_FLOAT_EQ(p.GetOneRGB("c", {}).g, 0.2f);
    EXPECT_NEAR(p.GetOneRGB("bb", {}).Luminance(), 1, 1e-4);
    RGB flat = p.GetOneRGB("sp", {});  // a constant spectrum maps to grey
    EXPECT_NEAR(flat.r, 0.5, 1e-3);
    EXPECT_NEAR(flat.b, 0.5, 1e-3);
    EXPECT_NEAR(p.GetOneRGB("named", {}).r, 0.2004, 1e-3);
    EXPECT_NO_THROW(p.ReportUnused());
}

TEST(Parser, IncludeIsTextualAndImportDoesNotLeakState) {
    std::string dir = test::TempDir("include");
    test::WriteFile(dir + "/inc.pbrt", "Material \"conductor\"\nShape \"sphere\"\n");
    test::WriteFile(dir + "/imp.pbrt", "Material \"dielectric\"\nTranslate 5 0 0\nShape \"sphere\"\n");
    auto s = Parse("WorldBegin\nInclude \"inc.pbrt\"\nShape \"sphere\"\nImport \"imp.pbrt\"\nShape \"sphere\"\n", dir);
    ASSERT_EQ(s.shapes.size(), 4u);
    EXPECT_EQ(s.materials[s.shapes[1].material.index].type, "conductor");  // Include shares state
    EXPECT_EQ(s.materials[s.shapes[2].material.index].type, "dielectric");
    EXPECT_EQ(s.materials[s.shapes[3].material.index].type, "conductor");  // Import does not leak
    EXPECT_NEAR(s.shapes[3].renderFromObject.ApplyPoint(Point3f()).x, 0, 1e-6);
}

TEST(ParserErrors, UnknownDirective) {
    auto e = ErrorsOf([] { Parse("WorldBegin\n  Shpae \"sphere\"\n"); });
    EXPECT_EQ(e, (std::vector<std::string>{"t.pbrt:2:3: Unknown directive: Shpae"}));
}

TEST(ParserErrors, MisspeltParameterIsUnusedAtItsLocation) {
    auto desc = Parse("WorldBegin\nShape \"sphere\" \"float radiuss\" [1]\n");
    auto e = ErrorsOf([&] { RenderScene scene(desc, RenderOptions{}); });
    EXPECT_EQ(e, (std::vector<std::string>{"t.pbrt:2:16: \"radiuss\": unused parameter."}));
}

TEST(ParserErrors, WrongParameterTypes) {
    EXPECT_EQ(ErrorsOf([] { Parse("WorldBegin\nShape \"sphere\" \"float radius\" \"big\"\n"); }),
              (std::vector<std::string>{"t.pbrt:2:16: \"radius\": non-numeric values provided for numeric-valued parameter"}));
    EXPECT_EQ(ErrorsOf([] { Parse("WorldBegin\nShape \"sphere\" \"floot radius\" 1\n"); }),
              (std::vector<std::string>{"t.pbrt:2:16: \"floot\": unknown parameter type"}));
    EXPECT_EQ(ErrorsOf([] { Parse("WorldBegin\nShape \"sphere\" \"radius\" 1\n"); }),
              (std::vector<std::string>{"t.pbrt:2:16: Unable to find parameter name from \"radius\""}));
    auto desc = Parse("WorldBegin\nShape \"sphere\" \"integer radius\" 1\n");
    EXPECT_EQ(ErrorsOf([&] { RenderScene scene(desc, RenderOptions{}); }),
              (std::vector<std::string>{"t.pbrt:2:16: \"radius\": parameter has type \"integer\" but \"float\" is expected"}));
}

TEST(ParserErrors, IntegersOutsideTheIntRangeAreErrors) {
    // Found by fuzzing: converting 1e51 to int was undefined behaviour.
    for (const char *v : {"1e51", "-3e9", "2147483648", "1.5"}) {
        auto desc = Parse(std::string("Film \"rgb\" \"integer xresolution\" ") + v + "\nWorldBegin\n");
        EXPECT_EQ(ErrorsOf([&] { RenderScene scene(desc, RenderOptions{}); }),
                  (std::vector<std::string>{"t.pbrt:1:12: \"xresolution\": value is not an integer"}))
            << v;
        auto arrays = Parse(std::string("WorldBegin\nShape \"trianglemesh\" \"point3 P\" [0 0 0 1 0 0 0 1 0] \"integer indices\" [0 1 ") + v + "]\n");
        EXPECT_EQ(ErrorsOf([&] { RenderScene scene(arrays, RenderOptions{}); }),
                  (std::vector<std::string>{"t.pbrt:2:53: \"indices\": value is not an integer"}))
            << v;
    }
}

TEST(ParserErrors, MissingIncludeNamesTheDirective) {
    auto e = ErrorsOf([] { Parse("WorldBegin\nInclude \"nope/missing.pbrt\"\n", "/nonexistent-dir"); });
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0], "t.pbrt:2:1: nope/missing.pbrt: cannot open file");
}

TEST(ParserErrors, AllErrorsOfAFileInOneRun) {
    auto e = ErrorsOf([] {
        Parse("Camera \"perspective\" \"float fov\" \"x\"\nWorldBegin\nShpae\nMakeNamedMaterial \"nope\"\n"
              "Shape \"sphere\" \"float r\" [1\n");
    });
    ASSERT_EQ(e.size(), 4u) << ::testing::PrintToString(e);
    EXPECT_EQ(e[0], "t.pbrt:1:22: \"fov\": non-numeric values provided for numeric-valued parameter");
    EXPECT_EQ(e[1], "t.pbrt:3:1: Unknown directive: Shpae");
    EXPECT_EQ(e[2], "t.pbrt:4:1: \"string type\" not provided in named material's parameters.");
    EXPECT_EQ(e[3], "t.pbrt:5:16: premature end of file");
}

// pbrt-v4 resolves NamedMaterial when the scene is created, so it may come before its
// MakeNamedMaterial; `Material ""` (or "none") is no surface: rays pass through it.
TEST(Parser, NamedMaterialsResolveLateAndAnEmptyMaterialIsNoSurface) {
    RenderScene scene(Parse("WorldBegin\nNamedMaterial \"late\"\nAttributeBegin\nTranslate 0 0 5\nShape \"sphere\"\n"
                            "AttributeEnd\nMakeNamedMaterial \"late\" \"string type\" \"conductor\"\n"
                            "Material \"\"\nTranslate 10 0 0\nShape \"sphere\"\n"),
                      RenderOptions{});
    auto hit = scene.Intersect(Ray({0, 0, 0}, {0, 0, 1}));
    ASSERT_TRUE(hit);
    ASSERT_NE(hit->material, nullptr);
    EXPECT_NE(hit->material->ToString().find("conductor"), std::string::npos) << hit->material->ToString();
    ScratchBuffer scratch;
    MaterialEvalContext ctx{TextureEvalContext{Point3f(), Point2f()}, Vector3f(0, 0, 1), Frame()};
    auto outer = scene.Intersect(Ray({0, 0, 0}, {1, 0, 0}));  // the sphere at x = 10
    ASSERT_TRUE(outer);
    EXPECT_EQ(outer->material->GetBxDF(ctx, scratch), nullptr);  // an interface: no BxDF
    auto e = ErrorsOf([] { RenderScene s(Parse("WorldBegin\nNamedMaterial \"nope\"\nShape \"sphere\"\n"), RenderOptions{}); });
    EXPECT_EQ(e, (std::vector<std::string>{"t.pbrt:2:1: \"nope\": no named material defined."}));
}

TEST(ParserErrors, BlockAndStructureErrors) {
    EXPECT_EQ(ErrorsOf([] { Parse("WorldBegin\nWorldEnd\n"); }),
              (std::vector<std::string>{"t.pbrt:2:1: Unknown directive: WorldEnd"}));
    EXPECT_EQ(ErrorsOf([] { Parse("WorldBegin\nAttributeBegin\n"); }),
              (std::vector<std::string>{"t.pbrt:2:1: Missing end to AttributeBegin"}));
    EXPECT_EQ(ErrorsOf([] { Parse("Shape \"sphere\"\n"); }),
              (std::vector<std::string>{
                  "t.pbrt:1:1: Scene description must be inside world block; \"Shape\" not allowed."}));
    EXPECT_EQ(ErrorsOf([] { Parse("WorldBegin\nCamera \"perspective\"\n"); }),
              (std::vector<std::string>{
                  "t.pbrt:2:1: Options cannot be set inside world block; \"Camera\" not allowed."}));
    EXPECT_EQ(ErrorsOf([] { Parse("WorldBegin\nShape \"sphere\" \"string s\" \"abc\n"); }),
              (std::vector<std::string>{"t.pbrt:2:27: unterminated string"}));
    EXPECT_EQ(ErrorsOf([] { Parse("Import \"x.pbrt\"\n"); }),
              (std::vector<std::string>{"t.pbrt:1:1: Import statement only allowed inside world definition block."}));
}

TEST(ParserErrors, UnknownShapeAndMaterialTypes) {
    auto desc = Parse("WorldBegin\nMaterial \"velvet\"\nShape \"spheer\"\n");
    auto e = ErrorsOf([&] { RenderScene scene(desc, RenderOptions{}); });
    EXPECT_EQ(e, (std::vector<std::string>{"t.pbrt:2:1: \"velvet\": material type unknown (diffuse, conductor, dielectric, interface, svbrdf, btf, mix, coateddiffuse, coatedconductor, diffusetransmission, hair, measured, subsurface, thindielectric)",
                                           "t.pbrt:3:1: \"spheer\": shape type unknown (trianglemesh, plymesh, sphere, disk, cylinder, curve, loopsubdiv, bilinearmesh, gltf)"}));
}

TEST(ParserErrors, CoatedMaterialParameters) {
    auto errorsOf = [](const std::string &material) {
        auto desc = Parse("WorldBegin\n" + material + "\nShape \"sphere\"\n");
        return ErrorsOf([&] { RenderScene scene(desc, RenderOptions{}); });
    };
    EXPECT_EQ(errorsOf("Material \"coateddiffuse\" \"integer maxdepth\" 0"),
              (std::vector<std::string>{"t.pbrt:2:26: \"maxdepth\": must be at least 1"}));
    EXPECT_EQ(errorsOf("Material \"coateddiffuse\" \"float eta\" -1"),
              (std::vector<std::string>{"t.pbrt:2:26: \"eta\": must be positive"}));
    EXPECT_EQ(errorsOf("Material \"coatedconductor\" \"rgb reflectance\" [1 1 1] \"float conductor.eta\" 2"),
              (std::vector<std::string>{"t.pbrt:2:1: give either \"reflectance\" or \"conductor.eta\"/\"conductor.k\", not both"}));
    // pbrt-v4's full parameter sets are read (none reported unused).
    test::CaptureDiagnostics diagnostics;
    EXPECT_TRUE(errorsOf("Material \"coateddiffuse\" \"rgb reflectance\" [0.5 0.4 0.3] \"float roughness\" 0.1 "
                         "\"float thickness\" 0.05 \"rgb albedo\" [0.2 0.2 0.2] \"float g\" 0.3 \"integer maxdepth\" 5 "
                         "\"integer nsamples\" 2 \"float eta\" 1.4 \"bool remaproughness\" false")
                    .empty());
    EXPECT_TRUE(errorsOf("Material \"coatedconductor\" \"float interface.roughness\" 0.1 \"float interface.eta\" 1.3 "
                         "\"spectrum conductor.eta\" \"metal-Au-eta\" \"spectrum conductor.k\" \"metal-Au-k\" "
                         "\"float conductor.uroughness\" 0.2 \"float conductor.vroughness\" 0.05")
                    .empty());
    EXPECT_TRUE(errorsOf("Material \"diffusetransmission\" \"rgb reflectance\" [0.2 0.3 0.1] \"rgb transmittance\" [0.5 0.4 0.1] \"float scale\" 1.2")
                    .empty());
    for (const auto &l : diagnostics.lines) EXPECT_EQ(l.find("unused"), std::string::npos) << l;
}

// pbrt-v4 reads "spectrum NAME" "file" as wavelength/value pairs when it is not a named
// spectrum, relative to the scene; the file's pairs give what the same pairs inline give.
TEST(Parser, SpectrumFilesAreWavelengthValuePairs) {
    const std::string dir = test::TempDir("spd");
    std::filesystem::create_directories(dir + "/spds");
    test::WriteFile(dir + "/spds/Au.eta.spd", "# gold, eta\n400 1.47\n500 0.97 # a comment\n600 0.25\n700 0.16\n");
    auto desc = ParseSceneString("WorldBegin\nMaterial \"conductor\" \"spectrum eta\" \"spds/Au.eta.spd\"\n"
                                 "Material \"conductor\" \"spectrum eta\" [400 1.47 500 0.97 600 0.25 700 0.16]\n",
                                 "t.pbrt", dir);
    ASSERT_GE(desc.materials.size(), 2u);  // after the default material
    const size_t n = desc.materials.size();
    RGB fromFile = desc.materials[n - 2].params.GetOneRGB("eta", RGB(0.f));
    RGB inlined = desc.materials[n - 1].params.GetOneRGB("eta", RGB(0.f));
    EXPECT_EQ(fromFile, inlined);
    EXPECT_GT(fromFile.b, fromFile.r);  // gold's eta falls with wavelength
    test::WriteFile(dir + "/odd.spd", "400 1 500\n");
    test::WriteFile(dir + "/bad.spd", "400 1\n500 x\n");
    auto errorsOf = [&](const std::string &file) {
        return ErrorsOf([&] { Parse("WorldBegin\nMaterial \"conductor\" \"spectrum k\" \"" + file + "\"\n", dir); });
    };
    EXPECT_EQ(errorsOf("odd.spd"),
              (std::vector<std::string>{"t.pbrt:2:22: \"k\": spectrum file \"odd.spd\" has 3 numbers; expected wavelength/value pairs"}));
    EXPECT_EQ(errorsOf("bad.spd"), (std::vector<std::string>{dir + "/bad.spd:2: \"x\": not a number (spectrum file for \"k\" at t.pbrt:2:22)"}));
    auto missing = errorsOf("nope.spd");
    ASSERT_EQ(missing.size(), 1u);
    EXPECT_NE(missing[0].find("t.pbrt:2:22: \"k\": \"nope.spd\" is neither a named spectrum nor a readable spectrum file"),
              std::string::npos) << missing[0];
}

// A parameter given twice: the later value is used, as in pbrt-v4, with a warning at the other.
TEST(Parser, RepeatedParameterTakesTheLaterValue) {
    test::CaptureDiagnostics diagnostics;
    auto desc = Parse("WorldBegin\nMaterial \"diffuse\" \"rgb reflectance\" [0.1 0.1 0.1]\n"
                      "  \"rgb reflectance\" [0.7 0.6 0.5]\nShape \"sphere\"\n");
    const auto &params = desc.materials.back().params;
    EXPECT_EQ(params.GetOneRGB("reflectance", RGB(0.f)), RGB(0.7f, 0.6f, 0.5f));
    EXPECT_NO_THROW(params.ReportUnused());
    ASSERT_EQ(diagnostics.lines.size(), 1u);
    EXPECT_NE(diagnostics.lines[0].find("t.pbrt:2:20: \"reflectance\": given again at line 3; the later value is used"),
              std::string::npos) << diagnostics.lines[0];
}

TEST(Parser, EveryProjectSceneParsesAndLoads) {
    namespace fs = std::filesystem;
    int n = 0;
    for (const auto &entry : fs::recursive_directory_iterator(test::SourceDir() + "/scenes")) {
        if (entry.path().extension() != ".pbrt") continue;
        SCOPED_TRACE(entry.path().string());
        test::CaptureDiagnostics quiet;
        auto desc = ParseSceneFile(entry.path().string());
        EXPECT_NO_THROW(RenderScene scene(desc, RenderOptions{}));
        ++n;
    }
    EXPECT_GE(n, 3);
}

}  // namespace
}  // namespace bendrt
