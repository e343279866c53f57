// The mask tools' strokes image (PNG through libpng, other formats through the on-demand
// library; labelled against a 64 x 64 material).
#include "fuzz/fuzz_input.h"
#include "renderer/edits/stroke_mask_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    bendrt::fuzz::Quiet();
    bendrt::fuzz::Expecting([&] { bendrt::ReadStrokes(bendrt::fuzz::AsFile(data, size, ".png"), 64, 64); });
    return 0;
}
