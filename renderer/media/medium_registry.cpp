#include "renderer/media/medium_registry.h"

#include "renderer/render/light_factory.h"

namespace bendrt {

namespace {
const MediumType kMedia[] = {
    {"homogeneous", CreateHomogeneousMedium, kHomogeneousMediumDoc},
    {"uniformgrid", CreateGridMedium, kGridMediumDoc},
    {"rgbgrid", CreateRGBGridMedium, kRGBGridMediumDoc},
    {"cloud", CreateCloudMedium, kCloudMediumDoc},
    {"nanovdb", CreateNanoVdbMedium, kNanoVdbMediumDoc},
};
}  // namespace

const Registry<MediumType> &MediumRegistry() {
    static const Registry<MediumType> r(kMedia, "medium type");
    return r;
}

std::unique_ptr<Medium> CreateMedium(const std::string &type, const MediumCreateContext &ctx) {
    const MediumType &t = MediumRegistry().Get(type, ctx.loc);
    ctx.params.GetOneString("type", "");  // MakeNamedMedium's own parameter
    auto m = t.create(ctx);
    ctx.params.ReportUnused();
    return m;
}

SpectralValue MediumCoefficient(const ParameterDictionary &p, const std::string &name, float def) {
    if (!p.HasRGB(name)) {
        p.GetOneRGB(name, RGB(def));  // a parameter of another type is an error at it
        return {std::make_shared<ConstantSpectrum>(def), RGB(def)};
    }
    RGB rgb = p.GetOneRGB(name, RGB(def));
    if (auto s = p.GetOneSpectrum(name)) return {s, rgb};
    if (rgb.r < 0 || rgb.g < 0 || rgb.b < 0) throw UserError(p.Find(name)->loc, "\"" + name + "\": must be non-negative");
    const RGBColorSpace &cs = p.ColorSpace();
    return {std::make_shared<RGBUnboundedSpectrum>(cs, rgb), cs.Convert(rgb, RGBColorSpace::SRGB())};
}

MediumBox ReadMediumBox(const MediumCreateContext &ctx, const char *type) {
    const Point3f p0 = ctx.params.GetOnePoint3f("p0", Point3f(0, 0, 0)), p1 = ctx.params.GetOnePoint3f("p1", Point3f(1, 1, 1));
    if (!(p0.x < p1.x && p0.y < p1.y && p0.z < p1.z))
        throw UserError(ctx.loc, std::string(type) + " medium: \"p0\" must be below \"p1\" on every axis");
    return MediumBox{Bounds3f{p0, p1}, Inverse(ctx.renderFromMedium)};
}

float ReadAsymmetry(const ParameterDictionary &p) {
    const float g = p.GetOneFloat("g", 0);
    if (!(g > -1 && g < 1)) throw UserError(p.Find("g")->loc, "\"g\" must lie in (-1, 1)");
    return g;
}

SampledSpectrum TemperatureEmission(float kelvin, const SampledWavelengths &lambda) {
    if (!(kelvin > 100)) return SampledSpectrum(0.f);
    const BlackbodySpectrum b(kelvin);
    if (!lambda.IsRGB()) return b.Sample(lambda) * UnnormalisedEmissionScale();
    return FromRGB(ClampZero(RGBColorSpace::SRGB().ToRGB(SpectrumToXYZ(b)))) * UnnormalisedEmissionScale();
}

std::optional<SpectralValue> MediumEmission(const ParameterDictionary &p, float scale) {
    if (!p.HasRGB("Le")) return std::nullopt;
    SpectralValue Le = EmissionSpectrum(p, "Le", scale);
    if (Le.spectrum->MaxValue() <= 0 && Le.rgb.MaxComponent() <= 0) return std::nullopt;
    return Le;
}

}  // namespace bendrt
