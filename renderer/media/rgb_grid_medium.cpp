// pbrt-v4's "rgbgrid" medium: per-sample RGB absorption, scattering and emission, each sample
// lifted to a spectrum once (sigmoid polynomials) and interpolated at the path's wavelengths.
#include "renderer/media/medium_registry.h"
#include "renderer/media/sampled_grid.h"

namespace bendrt {

const char kRGBGridMediumDoc[] = R"(### medium `rgbgrid`

RGB coefficients per sample of an `nx`×`ny`×`nz` grid over `p0`–`p1`, interpolated
trilinearly (cell-centred samples, zero outside). A missing `sigma_a` or `sigma_s` is 1
everywhere. Parameters as pbrt-v4.

| parameter | type | default | meaning |
|---|---|---|---|
| `sigma_a`, `sigma_s` | rgb[] | — | nx·ny·nz values each; at least one of the two |
| `nx`, `ny`, `nz` | integer | 1 | grid size |
| `p0`, `p1` | point3 | 0 0 0, 1 1 1 | the grid's box (medium space) |
| `scale` | float | 1 | multiplies `sigma_a` and `sigma_s` |
| `g` | float | 0 | Henyey–Greenstein asymmetry |
| `Le` | rgb[] | — | nx·ny·nz emitted radiances (RGB illuminants, *not* normalised as lights are: pbrt-v4 uses them as they are, so 1 is 106.857 times a light's 1); needs `sigma_a` |
| `Lescale` | float | 1 | multiplies `Le` |
)";

namespace {

// One grid sample: its RGB (the RGB basis) and its spectrum (nullptr: outside the grid, zero).
template <typename S>
struct LiftedSample {
    const S *spectrum = nullptr;
    RGB rgb;
};

template <typename S>
struct LiftedGrid {
    std::vector<S> spectra;  // kept whole: the samples point into it
    SampledGrid<LiftedSample<S>> grid;

    LiftedGrid(const std::vector<RGB> &rgb, const RGBColorSpace &cs, int nx, int ny, int nz) {
        spectra.reserve(rgb.size());
        for (const RGB &c : rgb) spectra.emplace_back(cs, c);
        std::vector<LiftedSample<S>> samples;
        for (size_t i = 0; i < rgb.size(); ++i) samples.push_back({&spectra[i], cs.Convert(rgb[i], RGBColorSpace::SRGB())});
        grid = SampledGrid<LiftedSample<S>>(std::move(samples), nx, ny, nz);
    }
    SampledSpectrum Lookup(const Point3f &p, const SampledWavelengths &lambda) const {
        return grid.Lookup(p, [&](const LiftedSample<S> &s) {
            if (!s.spectrum) return SampledSpectrum(0.f);
            return lambda.IsRGB() ? FromRGB(s.rgb) : s.spectrum->Sample(lambda);
        });
    }
    float MaxValue(const Bounds3f &b) const {
        return grid.MaxValue(b, [](const LiftedSample<S> &s) { return s.spectrum ? std::max(s.spectrum->MaxValue(), s.rgb.MaxComponent()) : 0.f; });
    }
};

class RGBGridMedium final : public Medium {
  public:
    RGBGridMedium(const MediumBox &box, float g,
                  std::optional<LiftedGrid<RGBUnboundedSpectrum>> sigma_a,
                  std::optional<LiftedGrid<RGBUnboundedSpectrum>> sigma_s, float scale,
                  std::optional<LiftedGrid<RGBIlluminantSpectrum>> Le, float LeScale)
        : box_(box), phase_(g), sigma_a_(std::move(sigma_a)), sigma_s_(std::move(sigma_s)), scale_(scale), Le_(std::move(Le)),
          LeScale_(LeScale), majorants_(box.bounds, 16, 16, 16) {
        for (int z = 0; z < 16; ++z)
            for (int y = 0; y < 16; ++y)
                for (int x = 0; x < 16; ++x) {
                    const Bounds3f b = majorants_.VoxelBounds(x, y, z);
                    const float m = (sigma_a_ ? sigma_a_->MaxValue(b) : 1.f) + (sigma_s_ ? sigma_s_->MaxValue(b) : 1.f);
                    majorants_.Set(x, y, z, scale_ * m);
                }
    }
    bool IsEmissive() const override { return Le_ && LeScale_ > 0; }
    MediumProperties SamplePoint(const Point3f &pRender, const SampledWavelengths &lambda) const override {
        const Point3f p = box_.ToUnitCube(pRender);
        const SampledSpectrum sa = sigma_a_ ? sigma_a_->Lookup(p, lambda) : SampledSpectrum(1.f);
        const SampledSpectrum ss = sigma_s_ ? sigma_s_->Lookup(p, lambda) : SampledSpectrum(1.f);
        SampledSpectrum Le(0.f);
        if (IsEmissive()) Le = Le_->Lookup(p, lambda) * LeScale_;
        return MediumProperties{sa * scale_, ss * scale_, &phase_, Le};
    }
    MajorantIterator SampleRay(const Ray &ray, float tMax, const SampledWavelengths &) const override {
        return box_.Majorants(ray, tMax, &majorants_, SampledSpectrum(1.f));
    }
    std::string ToString() const override { return "rgbgrid medium " + box_.ToString() + (IsEmissive() ? " emissive" : ""); }

  private:
    MediumBox box_;
    HGPhaseFunction phase_;
    std::optional<LiftedGrid<RGBUnboundedSpectrum>> sigma_a_, sigma_s_;
    float scale_;
    std::optional<LiftedGrid<RGBIlluminantSpectrum>> Le_;
    float LeScale_;
    MajorantGrid majorants_;
};

}  // namespace

std::unique_ptr<Medium> CreateRGBGridMedium(const MediumCreateContext &ctx) {
    const ParameterDictionary &p = ctx.params;
    int nx, ny, nz;
    CheckGridSize(p, ctx.loc, &nx, &ny, &nz);
    const size_t n = size_t(nx) * ny * nz;
    const std::vector<RGB> sa = p.GetRGBArray("sigma_a"), ss = p.GetRGBArray("sigma_s"), Le = p.GetRGBArray("Le");
    if (sa.empty() && ss.empty()) throw UserError(ctx.loc, "rgbgrid medium: needs \"sigma_a\" and/or \"sigma_s\" values");
    if (!Le.empty() && sa.empty()) throw UserError(p.Find("Le")->loc, "rgbgrid medium: \"Le\" needs \"sigma_a\" values");
    for (const char *name : {"sigma_a", "sigma_s", "Le"}) {
        const std::vector<RGB> &v = name[0] == 'L' ? Le : (name[6] == 'a' ? sa : ss);
        if (!v.empty() && v.size() != n)
            throw UserError(p.Find(name)->loc, "\"" + std::string(name) + "\": " + std::to_string(v.size()) +
                                                   " rgb values; expected nx*ny*nz = " + std::to_string(n));
        for (const RGB &c : v)
            if (!(c.r >= 0 && c.g >= 0 && c.b >= 0))
                throw UserError(p.Find(name)->loc, "\"" + std::string(name) + "\": values must be non-negative");
    }
    std::optional<LiftedGrid<RGBUnboundedSpectrum>> gridA, gridS;
    std::optional<LiftedGrid<RGBIlluminantSpectrum>> gridLe;
    if (!sa.empty()) gridA.emplace(sa, ctx.params.ColorSpace(), nx, ny, nz);
    if (!ss.empty()) gridS.emplace(ss, ctx.params.ColorSpace(), nx, ny, nz);
    if (!Le.empty()) gridLe.emplace(Le, ctx.params.ColorSpace(), nx, ny, nz);
    const MediumBox box = ReadMediumBox(ctx, "rgbgrid");
    return std::make_unique<RGBGridMedium>(box, ReadAsymmetry(p), std::move(gridA), std::move(gridS),
                                           p.GetOneFloat("scale", 1), std::move(gridLe), p.GetOneFloat("Lescale", 1) * UnnormalisedEmissionScale());
}

}  // namespace bendrt
