// SVBRDF parameter maps in EXR (channel names, sizes, ranges).
#include "fuzz/fuzz_input.h"
#include "materials/svbrdf_exr.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    bendrt::fuzz::Quiet();
    bendrt::fuzz::Expecting([&] { bendrt::ReadSvbrdfExr(bendrt::fuzz::AsFile(data, size, ".exr")); });
    return 0;
}
