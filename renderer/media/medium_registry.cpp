#include "renderer/media/medium_registry.h"

#include "renderer/render/light_factory.h"

namespace bendrt {

namespace {
const MediumType kMedia[] = {
    {"homogeneous", CreateHomogeneousMedium, kHomogeneousMediumDoc},
    {"uniformgrid", CreateGridMedium, kGridMediumDoc},
    {"rgbgrid", CreateRGBGridMedium, kRGBGridMediumDoc},
    {"cloud", CreateCloudMedium, kCloudMediumDoc},
};
}  // namespace

const Registry<MediumType> &MediumRegistry() {
    static const Registry<MediumType> r(kMedia, "medium type");
    return r;
}

std::unique_ptr<Medium> CreateMedium(const std::string &type, const MediumCreateContext &ctx) {
    if (type == "nanovdb")
        throw UserError(ctx.loc, "\"nanovdb\": medium type not supported (Debian 12 packages no NanoVDB headers; "
                                 "convert the grid to a \"uniformgrid\" medium's \"density\" values)",
                        {ErrorKind::UnknownType, "medium \"nanovdb\""});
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
    return {std::make_shared<RGBUnboundedSpectrum>(RGBColorSpace::SRGB(), rgb), rgb};
}

std::optional<SpectralValue> MediumEmission(const ParameterDictionary &p, float scale) {
    if (!p.HasRGB("Le")) return std::nullopt;
    SpectralValue Le = EmissionSpectrum(p, "Le", scale);
    if (Le.spectrum->MaxValue() <= 0 && Le.rgb.MaxComponent() <= 0) return std::nullopt;
    return Le;
}

}  // namespace bendrt
