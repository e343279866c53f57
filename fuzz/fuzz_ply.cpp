// PLY meshes, plain and gzip-compressed (recognised by their magic bytes).
#include "fuzz/fuzz_input.h"
#include "renderer/shapes/ply_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    bendrt::fuzz::Quiet();
    bendrt::fuzz::Expecting([&] { bendrt::ReadPlyMesh(bendrt::fuzz::AsFile(data, size, ".ply")); });
    return 0;
}
