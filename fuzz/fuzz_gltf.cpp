// glTF 2.0 (JSON with embedded buffers, or binary .glb by its magic), schema check included.
#include "fuzz/fuzz_input.h"
#include "renderer/shapes/gltf_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    bendrt::fuzz::Quiet();
    const bool glb = size >= 4 && data[0] == 'g' && data[1] == 'l' && data[2] == 'T' && data[3] == 'F';
    bendrt::fuzz::Expecting([&] { bendrt::ReadGltf(bendrt::fuzz::AsFile(data, size, glb ? ".glb" : ".gltf")); });
    return 0;
}
