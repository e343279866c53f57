// The DFMF / FMF BTF reader (btflib's layout).
#include "fuzz/fuzz_input.h"
#include "materials/btf/ubo2014_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    bendrt::fuzz::Quiet();
    bendrt::fuzz::Expecting([&] { bendrt::ReadBtfFile(bendrt::fuzz::AsFile(data, size, ".btf")); });
    return 0;
}
