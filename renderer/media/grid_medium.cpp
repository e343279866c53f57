// pbrt-v4's "uniformgrid" medium: a density grid scaling constant sigma_a / sigma_s, optionally
// emitting (a constant spectrum scaled by an "Lescale" grid, or a blackbody from a temperature
// grid), with a 16^3 majorant grid for delta tracking.
#include <sstream>

#include "renderer/media/medium_registry.h"
#include "renderer/media/sampled_grid.h"

namespace bendrt {

const char kGridMediumDoc[] = R"(### medium `uniformgrid`

A density grid of `nx`×`ny`×`nz` samples over the box `p0`–`p1` (in the medium's space, the
transform at `MakeNamedMedium`), interpolated trilinearly; σ = density × `sigma_a`/`sigma_s`.
Samples are cell-centred and zero outside, as pbrt-v4's. Parameters as pbrt-v4.

| parameter | type | default | meaning |
|---|---|---|---|
| `density` | float[] | — | nx·ny·nz values, x fastest (required) |
| `nx`, `ny`, `nz` | integer | 1 | grid size |
| `p0`, `p1` | point3 | 0 0 0, 1 1 1 | the grid's box |
| `sigma_a`, `sigma_s` | spectrum | 1, 1 | coefficients at density 1 |
| `scale` | float | 1 | multiplies both |
| `g` | float | 0 | Henyey–Greenstein asymmetry |
| `Le` | spectrum | 0 | emitted radiance at `Lescale` 1 (normalised as lights are) |
| `Lescale` | float[] | 1 | one value, or nx·ny·nz values scaling `Le` (or the blackbody) per sample |
| `temperature` | float[] | — | nx·ny·nz kelvin values: blackbody emission (peak 1, not normalised as lights are, as pbrt-v4) instead of `Le` |
| `temperatureoffset`, `temperaturescale` | float | 0, 1 | temperature used = (value − offset) × scale; `temperaturecutoff` is the offset's old name |
)";

namespace {

class GridMedium final : public Medium {
  public:
    GridMedium(const Bounds3f &bounds, const Transform &renderFromMedium, SpectralValue sigma_a, SpectralValue sigma_s,
               float scale, float g, SampledGrid<float> density, std::optional<SampledGrid<float>> temperature,
               float temperatureOffset, float temperatureScale, std::optional<SpectralValue> Le, SampledGrid<float> LeScale)
        : bounds_(bounds), mediumFromRender_(Inverse(renderFromMedium)), sigma_a_(std::move(sigma_a)),
          sigma_s_(std::move(sigma_s)), scale_(scale), phase_(g), density_(std::move(density)),
          temperature_(std::move(temperature)), temperatureOffset_(temperatureOffset),
          temperatureScale_(temperatureScale), Le_(std::move(Le)), LeScale_(std::move(LeScale)),
          majorants_(bounds, 16, 16, 16) {
        for (int z = 0; z < 16; ++z)
            for (int y = 0; y < 16; ++y)
                for (int x = 0; x < 16; ++x) majorants_.Set(x, y, z, density_.MaxValue(majorants_.VoxelBounds(x, y, z)));
    }
    bool IsEmissive() const override { return temperature_.has_value() || Le_.has_value(); }
    MediumProperties SamplePoint(const Point3f &pRender, const SampledWavelengths &lambda) const override {
        const Point3f p = UnitCube(mediumFromRender_.ApplyPoint(pRender));
        const float d = density_.Lookup(p) * scale_;
        SampledSpectrum Le(0.f);
        if (IsEmissive()) {
            if (const float s = LeScale_.Lookup(p); s > 0) {
                if (temperature_) {
                    const float T = (temperature_->Lookup(p) - temperatureOffset_) * temperatureScale_;
                    if (T > 100) Le = Blackbody(T, lambda) * (s * UnnormalisedEmissionScale());
                } else {
                    Le = Le_->At(lambda) * s;
                }
            }
        }
        return MediumProperties{sigma_a_.At(lambda) * d, sigma_s_.At(lambda) * d, &phase_, Le};
    }
    MajorantIterator SampleRay(const Ray &ray, float tMax, const SampledWavelengths &lambda) const override {
        const Ray r(mediumFromRender_.ApplyPoint(ray.o), mediumFromRender_.ApplyVector(ray.d));
        float t0, t1;
        if (!IntersectBounds(bounds_, r, tMax, &t0, &t1)) return {};
        return MajorantIterator(r, t0, t1, &majorants_, (sigma_a_.At(lambda) + sigma_s_.At(lambda)) * scale_);
    }
    std::string ToString() const override {
        std::ostringstream s;
        s << "uniformgrid medium [" << bounds_.pMin.x << " " << bounds_.pMin.y << " " << bounds_.pMin.z << "]-["
          << bounds_.pMax.x << " " << bounds_.pMax.y << " " << bounds_.pMax.z << "]" << (IsEmissive() ? " emissive" : "");
        return s.str();
    }

  private:
    Point3f UnitCube(const Point3f &p) const {
        return Point3f((p.x - bounds_.pMin.x) / (bounds_.pMax.x - bounds_.pMin.x),
                       (p.y - bounds_.pMin.y) / (bounds_.pMax.y - bounds_.pMin.y),
                       (p.z - bounds_.pMin.z) / (bounds_.pMax.z - bounds_.pMin.z));
    }
    // pbrt-v4's BlackbodySpectrum (peak 1) at the path's wavelengths; in the RGB basis its sRGB.
    static SampledSpectrum Blackbody(float T, const SampledWavelengths &lambda) {
        BlackbodySpectrum b(T);
        if (!lambda.IsRGB()) return b.Sample(lambda);
        return FromRGB(ClampZero(RGBColorSpace::SRGB().ToRGB(SpectrumToXYZ(b))));
    }
    Bounds3f bounds_;
    Transform mediumFromRender_;
    SpectralValue sigma_a_, sigma_s_;
    float scale_;
    HGPhaseFunction phase_;
    SampledGrid<float> density_;
    std::optional<SampledGrid<float>> temperature_;
    float temperatureOffset_, temperatureScale_;
    std::optional<SpectralValue> Le_;
    SampledGrid<float> LeScale_;
    MajorantGrid majorants_;
};

}  // namespace

std::unique_ptr<Medium> CreateGridMedium(const MediumCreateContext &ctx) {
    const ParameterDictionary &p = ctx.params;
    int nx, ny, nz;
    CheckGridSize(p, ctx.loc, &nx, &ny, &nz);
    const size_t n = size_t(nx) * ny * nz;
    auto grid = [&](const char *name, bool required) -> std::optional<SampledGrid<float>> {
        std::vector<float> v = p.GetFloatArray(name);
        if (v.empty()) {
            if (required) throw UserError(ctx.loc, std::string("uniformgrid medium: no \"") + name + "\" values");
            return std::nullopt;
        }
        if (v.size() != n)
            throw UserError(p.Find(name)->loc, "\"" + std::string(name) + "\": " + std::to_string(v.size()) +
                                                   " values; expected nx*ny*nz = " + std::to_string(n));
        return SampledGrid<float>(std::move(v), nx, ny, nz);
    };
    SampledGrid<float> density = *grid("density", true);
    std::optional<SampledGrid<float>> temperature = grid("temperature", false);
    std::optional<SpectralValue> Le = MediumEmission(p, 1);
    if (Le && temperature) throw UserError(p.Find("Le")->loc, "\"Le\" and \"temperature\" cannot both be given");
    SampledGrid<float> LeScale({1.f}, 1, 1, 1);
    if (std::vector<float> s = p.GetFloatArray("Lescale"); s.size() == 1 && n != 1) {
        LeScale = SampledGrid<float>({s[0]}, 1, 1, 1);
    } else if (!s.empty()) {
        LeScale = *grid("Lescale", false);
    }
    const Point3f p0 = p.GetOnePoint3f("p0", Point3f(0, 0, 0)), p1 = p.GetOnePoint3f("p1", Point3f(1, 1, 1));
    if (!(p0.x < p1.x && p0.y < p1.y && p0.z < p1.z))
        throw UserError(ctx.loc, "uniformgrid medium: \"p0\" must be below \"p1\" on every axis");
    const float g = p.GetOneFloat("g", 0);
    if (!(g > -1 && g < 1)) throw UserError(p.Find("g")->loc, "\"g\" must lie in (-1, 1)");
    SpectralValue sigma_a = MediumCoefficient(p, "sigma_a", 1), sigma_s = MediumCoefficient(p, "sigma_s", 1);
    const float scale = p.GetOneFloat("scale", 1);
    const float offset = p.GetOneFloat("temperatureoffset", p.GetOneFloat("temperaturecutoff", 0));
    const float tscale = p.GetOneFloat("temperaturescale", 1);
    return std::make_unique<GridMedium>(Bounds3f{p0, p1}, ctx.renderFromMedium, std::move(sigma_a), std::move(sigma_s),
                                        scale, g, std::move(density), std::move(temperature), offset, tscale,
                                        std::move(Le), std::move(LeScale));
}

void CheckGridSize(const ParameterDictionary &p, const FileLoc &loc, int *nx, int *ny, int *nz) {
    *nx = p.GetOneInt("nx", 1);
    *ny = p.GetOneInt("ny", 1);
    *nz = p.GetOneInt("nz", 1);
    if (*nx < 1 || *ny < 1 || *nz < 1 || double(*nx) * *ny * *nz > 1e9)
        throw UserError(loc, "\"nx\", \"ny\", \"nz\" must be positive (and their product at most 10^9)");
}

}  // namespace bendrt
