// The DFMF / FMF BTF readers (btflib's layout): the converting reader, and the memory-mapped
// loader every render and edit uses (headers first, payload offsets, finiteness check), then a
// few evaluations of what it mapped, so a payload offset that escaped the checks is read.
#include "fuzz/fuzz_input.h"
#include "materials/btf/dfmf_btf.h"
#include "materials/btf/ubo2014_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    bendrt::fuzz::Quiet();
    const std::string path = bendrt::fuzz::AsFile(data, size, ".btf");
    bendrt::fuzz::Expecting([&] { bendrt::ReadBtfFile(path); });
    bendrt::fuzz::Expecting([&] {
        auto btf = bendrt::DfmfBtf::Load(path);
        for (float s : {0.f, 0.37f, 0.999f}) {
            bendrt::Vector3f wo(0.3f * s, -0.2f, 0.93f), wi(-0.5f, 0.4f * s, 0.77f);
            (void)btf->Eval(bendrt::Point2f(s, 1 - s), wi, wo);
        }
    });
    return 0;
}
