// The RGL tensor-file reader and the measured BRDF built from it; a file that loads is also
// evaluated and sampled once (its warps must stay finite on whatever data passed validation).
#include "fuzz/fuzz_input.h"
#include "materials/bxdfs/measured_bxdf.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    bendrt::fuzz::Quiet();
    bendrt::fuzz::Expecting([&] {
        auto brdf = bendrt::ReadMeasuredBrdf(bendrt::fuzz::AsFile(data, size, ".bsdf"));
        // Spectral, so the lift of the measured RGB is exercised too.
        bendrt::MeasuredBxDF bxdf(brdf.get(), bendrt::SampledWavelengths::SampleVisibleHero(0.5f));
        bendrt::Vector3f wo = bendrt::Normalize(bendrt::Vector3f(0.3f, 0.2f, 0.9f));
        auto s = bxdf.Sample_f(wo, 0.5f, {0.3f, 0.7f});
        if (s) (void)bxdf.f(wo, s->wi), (void)bxdf.PDF(wo, s->wi);
    });
    return 0;
}
