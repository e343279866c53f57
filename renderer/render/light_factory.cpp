#include "renderer/render/light_factory.h"

#include "materials/textures/image.h"
#include "core/file_path.h"
#include "renderer/lights/diffuse_area_light.h"
#include "renderer/lights/infinite_lights.h"
#include "renderer/lights/point_lights.h"

namespace bendrt {

SpectralValue EmissionSpectrum(const ParameterDictionary &p, const std::string &name, float scale) {
    RGB rgb = p.GetOneRGB(name, RGB(1.f));
    if (auto s = p.GetOneSpectrum(name)) {
        double y = SpectrumToY(*s);
        auto scaled = std::make_shared<ScaledSpectrum>(s, y > 0 ? float(scale / y) : 0.f);
        return {scaled, ClampZero(RGBColorSpace::SRGB().ToRGB(SpectrumToXYZ(*scaled)))};
    }
    const RGBColorSpace &cs = p.ColorSpace();
    return {std::make_shared<RGBIlluminantSpectrum>(cs, rgb * scale), cs.Convert(rgb * scale, RGBColorSpace::SRGB())};
}

namespace {

const char kPointDoc[] = R"(### light `point`

An isotropic point light. Parameters as pbrt-v4.

| parameter | type | default | meaning |
|---|---|---|---|
| `I` | spectrum | 1 | radiant intensity |
| `from` | point3 | 0 0 0 | position (in the light's coordinate system) |
| `power` | float | — | if given, `I` is scaled so the total power is this (W) |
| `scale` | float | 1 | multiplies `I` |
)";

const char kSpotDoc[] = R"(### light `spot`

A spot light from `from` towards `to`, full intensity inside `coneangle` − `conedeltaangle`,
falling off smoothly to 0 at `coneangle` (pbrt-v4's smoothstep).

| parameter | type | default | meaning |
|---|---|---|---|
| `I` | spectrum | 1 | radiant intensity on the axis |
| `from`, `to` | point3 | 0 0 0, 0 0 1 | position and aim |
| `coneangle` | float | 30 | half-angle of the cone (degrees) |
| `conedeltaangle` | float | 5 | width of the fall-off (degrees); `conedelta` is accepted too |
| `power` | float | — | if given, `I` is scaled so the total power is this (W) |
| `scale` | float | 1 | multiplies `I` |
)";

const char kDistantDoc[] = R"(### light `distant`

A directional light arriving along `to` − `from`.

| parameter | type | default | meaning |
|---|---|---|---|
| `L` | spectrum | 1 | radiance (irradiance at normal incidence) |
| `from`, `to` | point3 | 0 0 0, 0 0 1 | the direction the light travels |
| `power` | float | — | if given, the irradiance at normal incidence |
| `scale` | float | 1 | multiplies `L` |
)";

const char kInfiniteDoc[] = R"(### light `infinite`

An environment at infinity: uniform radiance `L`, or an image `filename` (a 2:1 image is an
equirectangular map, +z up in light space, row 0 at +z; a square one pbrt-v4's equal-area
octahedral map) importance-sampled by its luminance.

| parameter | type | default | meaning |
|---|---|---|---|
| `L` | spectrum | 1 | uniform radiance (not with `filename`) |
| `filename` | string | — | environment image (EXR, HDR, PNG …; 8-bit decoded from sRGB) |
| `portal` | point3[4] | — | pbrt-v4's portal: the 4 corners p0…p3 of a rectangle (a window). Light arrives only along directions d with d·n > 0, n = (p3 − p0) × (p1 − p0), as in pbrt-v4; bendrt samples the environment's hemisphere rather than the window's solid angle, so it converges more slowly for small windows but agrees in expectation |
| `scale` | float | 1 | multiplies the radiance |
)";

const char kDiffuseAreaDoc[] = R"(### area light `diffuse`

`AreaLightSource "diffuse"` makes every following shape emit `L` from its front side (both with
`twosided`).

| parameter | type | default | meaning |
|---|---|---|---|
| `L` | spectrum | 1 | emitted radiance |
| `twosided` | bool | false | emit from both sides |
| `power` | float | — | if given, `L` is scaled so the shape emits this power (W) |
| `scale` | float | 1 | multiplies `L` |
)";

std::unique_ptr<Light> CreatePoint(const LightCreateContext &c) {
    const auto &p = c.params;
    float scale = c.scale, power = p.GetOneFloat("power", -1);
    if (power > 0) scale *= power / (4 * Pi);
    Point3f from = p.GetOnePoint3f("from", Point3f(0, 0, 0));
    return std::make_unique<PointLight>(c.renderFromLight.ApplyPoint(from), EmissionSpectrum(p, "I", scale));
}

std::unique_ptr<Light> CreateSpot(const LightCreateContext &c) {
    const auto &p = c.params;
    float cone = p.GetOneFloat("coneangle", 30);
    float delta = p.Find("conedeltaangle") ? p.GetOneFloat("conedeltaangle", 5) : p.GetOneFloat("conedelta", 5);
    Point3f from = p.GetOnePoint3f("from", Point3f(0, 0, 0)), to = p.GetOnePoint3f("to", Point3f(0, 0, 1));
    float scale = c.scale, power = p.GetOneFloat("power", -1);
    if (power > 0) {
        float cosEnd = std::cos(Radians(cone)), cosStart = std::cos(Radians(cone - delta));
        scale *= power / (2 * Pi * ((1 - cosStart) + (cosStart - cosEnd) / 2));
    }
    Point3f pr = c.renderFromLight.ApplyPoint(from);
    return std::make_unique<SpotLight>(pr, c.renderFromLight.ApplyPoint(to) - pr, EmissionSpectrum(p, "I", scale), cone,
                                       delta);
}

std::unique_ptr<Light> CreateDistant(const LightCreateContext &c) {
    const auto &p = c.params;
    Point3f from = p.GetOnePoint3f("from", Point3f(0, 0, 0)), to = p.GetOnePoint3f("to", Point3f(0, 0, 1));
    float scale = c.scale, power = p.GetOneFloat("power", -1);
    if (power > 0) scale *= power;  // pbrt-v4: "power" is the illuminance at normal incidence
    return std::make_unique<DistantLight>(c.renderFromLight.ApplyVector(from - to), EmissionSpectrum(p, "L", scale));
}

std::unique_ptr<Light> CreateInfinite(const LightCreateContext &c) {
    const auto &p = c.params;
    std::string filename = p.GetOneString("filename", "");
    std::optional<Vector3f> portal;
    if (const ParsedParameter *pp = p.Find("portal")) {
        std::vector<Point3f> corners;
        for (const Point3f &q : p.GetPoint3fArray("portal")) corners.push_back(c.renderFromLight.ApplyPoint(q));
        try {
            portal = PortalNormal(corners);
        } catch (const std::invalid_argument &err) {
            throw UserError(pp->loc, std::string("\"portal\": ") + err.what());
        }
    }
    if (filename.empty()) return std::make_unique<UniformInfiniteLight>(EmissionSpectrum(p, "L", c.scale), portal);
    if (p.Find("L")) throw UserError(c.loc, "infinite: give either \"L\" or \"filename\", not both");
    std::string path = ResolveFilePath(c.searchDirectory, filename);
    std::shared_ptr<const Image> img;
    try {
        img = ReadImageCached(path, ColorEncoding::SRGB);
    } catch (const UserError &err) {
        throw err.At(c.loc);
    }
    return std::make_unique<ImageInfiniteLight>(c.renderFromLight, img, c.scale, filename, portal);
}

std::unique_ptr<Light> CreateDiffuseArea(const ParameterDictionary &p, const FileLoc &, const Shape *s) {
    RGB L = p.GetOneRGB("L", RGB(1.f));
    float scale = p.GetOneFloat("scale", 1);
    bool twoSided = p.GetOneBool("twosided", false);
    float power = p.GetOneFloat("power", -1);
    if (power > 0) scale *= power / (Pi * (twoSided ? 2 : 1) * s->Area() * std::max(L.Average(), 1e-9f));
    return std::make_unique<DiffuseAreaLight>(s, EmissionSpectrum(p, "L", scale), twoSided);
}

const LightSourceType kLights[] = {
    {"point", CreatePoint, kPointDoc},
    {"spot", CreateSpot, kSpotDoc},
    {"distant", CreateDistant, kDistantDoc},
    {"infinite", CreateInfinite, kInfiniteDoc},
};

const AreaLightType kAreaLights[] = {
    {"diffuse", CreateDiffuseArea, kDiffuseAreaDoc},
};

}  // namespace

const Registry<LightSourceType> &LightRegistry() {
    static const Registry<LightSourceType> r(kLights, "light type");
    return r;
}

const Registry<AreaLightType> &AreaLightRegistry() {
    static const Registry<AreaLightType> r(kAreaLights, "area light type");
    return r;
}

std::unique_ptr<Light> CreateLight(const TransformedEntity &e, const std::string &searchDirectory) {
    const LightSourceType &t = LightRegistry().Get(e.type, e.loc);
    float scale = e.params.GetOneFloat("scale", 1);
    auto light = t.create(LightCreateContext{e.params, e.loc, e.renderFromObject, searchDirectory, scale});
    e.params.ReportUnused();
    return light;
}

std::unique_ptr<Light> CreateAreaLight(const SceneEntity &e, const Shape *shape) {
    auto light = AreaLightRegistry().Get(e.type, e.loc).create(e.params, e.loc, shape);
    e.params.ReportUnused();
    return light;
}

}  // namespace bendrt
