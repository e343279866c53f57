// pbrt-v4's "nanovdb" medium: a density grid (and optionally a temperature grid) read from a
// NanoVDB file (renderer/media/nanovdb_grid), sampled trilinearly in the grid's index space,
// scaling constant sigma_a / sigma_s, a blackbody where the temperature is above 100 K, and a
// 64^3 majorant grid over the grids' world bounds as pbrt-v4 builds it.
#include <tbb/parallel_for.h>

#include "core/file_path.h"
#include "renderer/media/medium_registry.h"
#include "renderer/media/nanovdb_grid.h"

namespace bendrt {

const char kNanoVdbMediumDoc[] = R"(### medium `nanovdb`

Density (and temperature) grids from a NanoVDB file (`.nvdb`, NanoVDB 32.x, uncompressed or
ZIP), in the medium's space (the transform at `MakeNamedMedium`); the grid's own index-to-world
map places it there. σ = density × `sigma_a`/`sigma_s` × `scale`. The medium spans the grids'
world bounds. Parameters as pbrt-v4. `bendrt nanovdb` lists a file's grids and writes one from a
`uniformgrid` medium.

| parameter | type | default | meaning |
|---|---|---|---|
| `filename` | string | — | the `.nvdb` file (required), relative to the scene |
| `gridname` | string | `density` | the density grid's name |
| `temperaturename` | string | `temperature` | the temperature grid's name; emission when the file has it |
| `sigma_a`, `sigma_s` | spectrum | 1, 1 | coefficients at density 1 |
| `scale` | float | 1 | multiplies both |
| `g` | float | 0 | Henyey–Greenstein asymmetry |
| `Lescale` | float | 1 | scales the blackbody emission |
| `temperatureoffset`, `temperaturescale` | float | 0, 1 | temperature used = (value − offset) × scale (kelvin; none at or below 100 K); `temperaturecutoff` is the offset's old name |
)";

namespace {

class NanoVdbMedium final : public Medium {
  public:
    NanoVdbMedium(const Transform &mediumFromRender, NanoVdbGrid density, std::optional<NanoVdbGrid> temperature,
                  SpectralValue sigma_a, SpectralValue sigma_s, float scale, float g, float LeScale, float offset,
                  float tscale)
        : box_{density.WorldBounds(), mediumFromRender}, density_(std::move(density)), temperature_(std::move(temperature)),
          sigma_a_(std::move(sigma_a)), sigma_s_(std::move(sigma_s)), scale_(scale), phase_(g), LeScale_(LeScale),
          offset_(offset), tscale_(tscale) {
        if (temperature_) box_.bounds.Extend(temperature_->WorldBounds());
        BuildMajorants();
    }
    bool IsEmissive() const override { return temperature_.has_value() && LeScale_ > 0; }
    MediumProperties SamplePoint(const Point3f &pRender, const SampledWavelengths &lambda) const override {
        const Point3f p = box_.ToMedium(pRender);
        const float d = density_.Sample(density_.WorldToIndex(p)) * scale_;
        SampledSpectrum Le(0.f);
        if (IsEmissive())
            Le = TemperatureEmission((temperature_->Sample(temperature_->WorldToIndex(p)) - offset_) * tscale_, lambda) * LeScale_;
        return MediumProperties{sigma_a_.At(lambda) * d, sigma_s_.At(lambda) * d, &phase_, Le};
    }
    MajorantIterator SampleRay(const Ray &ray, float tMax, const SampledWavelengths &lambda) const override {
        return box_.Majorants(ray, tMax, &majorants_, (sigma_a_.At(lambda) + sigma_s_.At(lambda)) * scale_);
    }
    std::string ToString() const override {
        return "nanovdb medium \"" + density_.Name() + "\" " + box_.ToString() + (IsEmissive() ? " emissive" : "");
    }

  private:
    // pbrt-v4's: each cell's largest voxel value over the index range its world box covers,
    // widened by one voxel for the trilinear filter and clipped to the active index bounds.
    void BuildMajorants() {
        majorants_ = MajorantGrid(box_.bounds, 64, 64, 64);
        const auto &ib = density_.IndexBounds();
        const Bounds3f &b = box_.bounds;
        tbb::parallel_for(0, 64 * 64 * 64, [&](int index) {
            const int x = index % 64, y = (index / 64) % 64, z = index / (64 * 64);
            auto corner = [&](int dx, int dy, int dz) {
                return Point3f(Lerp(float(x + dx) / 64, b.pMin.x, b.pMax.x), Lerp(float(y + dy) / 64, b.pMin.y, b.pMax.y),
                               Lerp(float(z + dz) / 64, b.pMin.z, b.pMax.z));
            };
            const Point3f i0 = density_.WorldToIndex(corner(0, 0, 0)), i1 = density_.WorldToIndex(corner(1, 1, 1));
            int lo[3], hi[3];
            for (int c = 0; c < 3; ++c) {
                lo[c] = std::max(int(std::min(i0[c], i1[c]) - 1), ib[size_t(c)]);
                hi[c] = std::min(int(std::max(i0[c], i1[c]) + 1), ib[size_t(3 + c)]);
            }
            float m = 0;
            for (int k = lo[2]; k <= hi[2]; ++k)
                for (int j = lo[1]; j <= hi[1]; ++j)
                    for (int i = lo[0]; i <= hi[0]; ++i) m = std::max(m, density_.Value(i, j, k));
            majorants_.Set(x, y, z, m);
        });
    }

    MediumBox box_;
    NanoVdbGrid density_;
    std::optional<NanoVdbGrid> temperature_;
    SpectralValue sigma_a_, sigma_s_;
    float scale_;
    HGPhaseFunction phase_;
    float LeScale_, offset_, tscale_;
    MajorantGrid majorants_;
};

}  // namespace

std::unique_ptr<Medium> CreateNanoVdbMedium(const MediumCreateContext &ctx) {
    const ParameterDictionary &p = ctx.params;
    const std::string file = p.GetOneString("filename", "");
    if (file.empty()) throw UserError(ctx.loc, "nanovdb medium: \"filename\" is required");
    const std::string path = ResolveFilePath(ctx.searchDirectory, file);
    const FileLoc &at = p.Find("filename")->loc;
    auto read = [&](const std::string &name) {
        try {
            std::optional<NanoVdbGrid> g = NanoVdbGrid::Read(path, name);
            if (g && !g->IsFogVolume() && !g->IsUnknownClass())
                throw UserError(path + ": grid \"" + name + "\" is not a fog volume (a level set?)");
            return g;
        } catch (const UserError &e) {
            throw UserError(at, e.what());
        }
    };
    const std::string gridName = p.GetOneString("gridname", "density");
    std::optional<NanoVdbGrid> density = read(gridName);
    if (!density) throw UserError(at, path + ": no grid named \"" + gridName + "\"");
    std::optional<NanoVdbGrid> temperature = read(p.GetOneString("temperaturename", "temperature"));
    const float offset = p.GetOneFloat("temperatureoffset", p.GetOneFloat("temperaturecutoff", 0));
    const float tscale = p.GetOneFloat("temperaturescale", 1), LeScale = p.GetOneFloat("Lescale", 1);
    return std::make_unique<NanoVdbMedium>(Inverse(ctx.renderFromMedium), std::move(*density), std::move(temperature),
                                           MediumCoefficient(p, "sigma_a", 1), MediumCoefficient(p, "sigma_s", 1),
                                           p.GetOneFloat("scale", 1), ReadAsymmetry(p), LeScale, offset, tscale);
}

}  // namespace bendrt
