// pbrt-v4's "uniformgrid" medium: a density grid scaling constant sigma_a / sigma_s, optionally
// emitting (a constant spectrum scaled by an "Lescale" grid, or a blackbody from a temperature
// grid), with a 16^3 majorant grid for delta tracking.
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
    GridMedium(const MediumBox &box, SpectralValue sigma_a, SpectralValue sigma_s,
               float scale, float g, SampledGrid<float> density, std::optional<SampledGrid<float>> temperature,
               float temperatureOffset, float temperatureScale, std::optional<SpectralValue> Le, SampledGrid<float> LeScale)
        : box_(box), sigma_a_(std::move(sigma_a)),
          sigma_s_(std::move(sigma_s)), scale_(scale), phase_(g), density_(std::move(density)),
          temperature_(std::move(temperature)), temperatureOffset_(temperatureOffset),
          temperatureScale_(temperatureScale), Le_(std::move(Le)), LeScale_(std::move(LeScale)),
          majorants_(box.bounds, 16, 16, 16) {
        for (int z = 0; z < 16; ++z)
            for (int y = 0; y < 16; ++y)
                for (int x = 0; x < 16; ++x) majorants_.Set(x, y, z, density_.MaxValue(majorants_.VoxelBounds(x, y, z)));
    }
    bool IsEmissive() const override { return temperature_.has_value() || Le_.has_value(); }
    MediumProperties SamplePoint(const Point3f &pRender, const SampledWavelengths &lambda) const override {
        const Point3f p = box_.ToUnitCube(pRender);
        const float d = density_.Lookup(p) * scale_;
        SampledSpectrum Le(0.f);
        if (IsEmissive()) {
            if (const float s = LeScale_.Lookup(p); s > 0) {
                if (temperature_) {
                    Le = TemperatureEmission((temperature_->Lookup(p) - temperatureOffset_) * temperatureScale_, lambda) * s;
                } else {
                    Le = Le_->At(lambda) * s;
                }
            }
        }
        return MediumProperties{sigma_a_.At(lambda) * d, sigma_s_.At(lambda) * d, &phase_, Le};
    }
    MajorantIterator SampleRay(const Ray &ray, float tMax, const SampledWavelengths &lambda) const override {
        return box_.Majorants(ray, tMax, &majorants_, (sigma_a_.At(lambda) + sigma_s_.At(lambda)) * scale_);
    }
    std::string ToString() const override {
        return "uniformgrid medium " + box_.ToString() + (IsEmissive() ? " emissive" : "");
    }

  private:
    MediumBox box_;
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
        std::vector<float> v = GridValues(p, name, n);
        if (v.empty()) {
            if (required) throw UserError(ctx.loc, std::string("uniformgrid medium: no \"") + name + "\" values");
            return std::nullopt;
        }
        return SampledGrid<float>(std::move(v), nx, ny, nz);
    };
    SampledGrid<float> density = *grid("density", true);
    std::optional<SampledGrid<float>> temperature = grid("temperature", false);
    std::optional<SpectralValue> Le = MediumEmission(p, 1);
    if (Le && temperature) throw UserError(p.Find("Le")->loc, "\"Le\" and \"temperature\" cannot both be given");
    SampledGrid<float> LeScale({1.f}, 1, 1, 1);
    if (std::vector<float> s = p.GetFloatArray("Lescale"); s.size() == 1) {  // one value: everywhere
        LeScale = SampledGrid<float>({s[0]}, 1, 1, 1);
    } else if (!s.empty()) {
        LeScale = *grid("Lescale", false);
    }
    const MediumBox box = ReadMediumBox(ctx, "uniformgrid");
    const float g = ReadAsymmetry(p);
    SpectralValue sigma_a = MediumCoefficient(p, "sigma_a", 1), sigma_s = MediumCoefficient(p, "sigma_s", 1);
    const float scale = p.GetOneFloat("scale", 1);
    const float offset = p.GetOneFloat("temperatureoffset", p.GetOneFloat("temperaturecutoff", 0));
    const float tscale = p.GetOneFloat("temperaturescale", 1);
    return std::make_unique<GridMedium>(box, std::move(sigma_a), std::move(sigma_s),
                                        scale, g, std::move(density), std::move(temperature), offset, tscale,
                                        std::move(Le), std::move(LeScale));
}

std::vector<float> GridValues(const ParameterDictionary &p, const std::string &name, size_t count) {
    std::vector<float> v = p.GetFloatArray(name);
    if (!v.empty() && v.size() != count)
        throw UserError(p.Find(name)->loc, "\"" + name + "\": " + std::to_string(v.size()) +
                                               " values; expected nx*ny*nz = " + std::to_string(count));
    return v;
}

void CheckGridSize(const ParameterDictionary &p, const FileLoc &loc, int *nx, int *ny, int *nz) {
    *nx = p.GetOneInt("nx", 1);
    *ny = p.GetOneInt("ny", 1);
    *nz = p.GetOneInt("nz", 1);
    if (*nx < 1 || *ny < 1 || *nz < 1 || double(*nx) * *ny * *nz > 1e9)
        throw UserError(loc, "\"nx\", \"ny\", \"nz\" must be positive (and their product at most 10^9)");
}

}  // namespace bendrt
