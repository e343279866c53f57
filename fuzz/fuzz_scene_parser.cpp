// Scene text: tokenizer, parser, scene builder, and the creation of every scene object.
#include "fuzz/fuzz_input.h"
#include "renderer/render/render_scene.h"
#include "renderer/scene/parser.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    using namespace bendrt;
    fuzz::Quiet();
    fuzz::Expecting([&] {
        SceneDescription desc = ParseSceneString(std::string(reinterpret_cast<const char *>(data), size), "fuzz.pbrt", "/nonexistent");
        RenderOptions options;
        options.quiet = true;
        RenderScene scene(desc, options);
    });
    return 0;
}
