// Participating media as pbrt-v4 defines them: a medium answers two questions, what it is at a
// point (absorption, scattering, emission, phase function: SamplePoint) and an upper bound of
// its extinction along a ray, piecewise (SampleRay's majorant segments). Free-flight sampling
// against those majorants (SampleT_maj, below) is all an integrator needs for delta and ratio
// tracking; null collisions make up the difference between majorant and true extinction.
//
// Coefficients are per unit of render-space distance. A medium's own space (the CTM at
// MakeNamedMedium) only places its grid or bounds.
#pragma once
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/rng.h"
#include "core/sampled_spectrum.h"
#include "core/transform.h"
#include "core/vecmath.h"
#include "materials/bxdfs/hg_phase_function.h"
#include "renderer/shapes/interaction.h"

namespace bendrt {

struct MediumProperties {
    SampledSpectrum sigma_a, sigma_s;
    const HGPhaseFunction *phase = nullptr;
    SampledSpectrum Le;
};

// Over t in [tMin, tMax] of a ray, the extinction is at most sigma_maj.
struct RayMajorantSegment {
    float tMin, tMax;
    SampledSpectrum sigma_maj;
};

// Coarse upper bounds of a medium's density over its bounds (pbrt-v4's MajorantGrid): voxel
// (x, y, z) covers [x, x+1] / res of the bounds, in the medium's space.
struct MajorantGrid {
    Bounds3f bounds;
    int res[3] = {16, 16, 16};
    std::vector<float> voxels;

    MajorantGrid() = default;
    MajorantGrid(const Bounds3f &b, int rx, int ry, int rz) : bounds(b), res{rx, ry, rz}, voxels(size_t(rx) * ry * rz, 0.f) {}
    float Lookup(int x, int y, int z) const { return voxels[size_t(x + res[0] * (y + res[1] * z))]; }
    void Set(int x, int y, int z, float v) { voxels[size_t(x + res[0] * (y + res[1] * z))] = v; }
    // Voxel (x, y, z) in the unit cube of the bounds.
    Bounds3f VoxelBounds(int x, int y, int z) const {
        return Bounds3f{Point3f(float(x) / res[0], float(y) / res[1], float(z) / res[2]),
                        Point3f(float(x + 1) / res[0], float(y + 1) / res[1], float(z + 1) / res[2])};
    }
};

// The majorant segments along one ray: none, one (homogeneous media, the cloud), or a 3D-DDA walk
// through a majorant grid (Amanatides & Woo), one segment per voxel crossed.
class MajorantIterator {
  public:
    MajorantIterator() = default;  // no segments: the ray misses the medium
    static MajorantIterator Single(float tMin, float tMax, const SampledSpectrum &sigma_maj) {
        MajorantIterator it;
        it.tMin_ = tMin;
        it.tMax_ = tMax;
        it.sigma_t_ = sigma_maj;
        return it;
    }
    // `ray` in the grid's (medium) space, [tMin, tMax] its overlap with the grid's bounds;
    // each voxel's segment has majorant sigma_t times the voxel's value.
    MajorantIterator(const Ray &ray, float tMin, float tMax, const MajorantGrid *grid, const SampledSpectrum &sigma_t);

    std::optional<RayMajorantSegment> Next() {
        if (!(tMin_ < tMax_)) return std::nullopt;
        if (!grid_) {
            RayMajorantSegment seg{tMin_, tMax_, sigma_t_};
            tMin_ = tMax_;
            return seg;
        }
        return NextVoxel();
    }

  private:
    std::optional<RayMajorantSegment> NextVoxel();
    SampledSpectrum sigma_t_;
    float tMin_ = 1, tMax_ = 0;
    const MajorantGrid *grid_ = nullptr;
    float nextCrossingT_[3] = {}, deltaT_[3] = {};
    int step_[3] = {}, voxelLimit_[3] = {}, voxel_[3] = {};
};

class Medium {
  public:
    virtual ~Medium() = default;
    virtual bool IsEmissive() const = 0;
    // The medium at render-space point p.
    virtual MediumProperties SamplePoint(const Point3f &p, const SampledWavelengths &lambda) const = 0;
    // Majorant segments of `ray` (render space; t in units of ray.d) over t in [0, tMax].
    virtual MajorantIterator SampleRay(const Ray &ray, float tMax, const SampledWavelengths &lambda) const = 0;
    virtual std::string ToString() const = 0;
};

// Free-flight sampling along `ray` up to tMax (in units of ray.d) against the medium's
// majorants (pbrt-v4's SampleT_maj): distances are sampled by the hero channel's majorant,
// and at each tentative collision `callback(p, mp, sigma_maj, T_maj)` is told the medium there and
// the majorant transmittance since the previous one; it returns false to stop. Returns the
// majorant transmittance from the last collision to the end (all ones when the callback stopped).
// `u` is the first distance's sample; later ones come from rng. `hero`: the channel whose
// majorant samples distances (0, the hero wavelength; the RGB basis draws one per path).
template <typename F>
SampledSpectrum SampleT_maj(Ray ray, float tMax, float u, RNG &rng, const SampledWavelengths &lambda, int hero,
                            F callback) {
    const float len = Length(ray.d);
    tMax *= len;
    ray.d = ray.d / len;
    MajorantIterator iter = ray.medium->SampleRay(ray, tMax, lambda);
    SampledSpectrum T_maj(1.f);
    constexpr float kMaxDistance = std::numeric_limits<float>::max();
    auto transmittance = [](const SampledSpectrum &sigma, float dt) {
        if (std::isinf(dt)) dt = kMaxDistance;
        return Map(sigma, [dt](float s) { return s == 0 ? 1.f : std::exp(-s * dt); });
    };
    while (auto seg = iter.Next()) {
        if (seg->sigma_maj[hero] == 0) {
            T_maj *= transmittance(seg->sigma_maj, seg->tMax - seg->tMin);
            continue;
        }
        float tMin = seg->tMin;
        while (true) {
            const float t = tMin - std::log(1 - u) / seg->sigma_maj[hero];
            u = rng.Uniform();
            if (t < seg->tMax) {
                T_maj *= transmittance(seg->sigma_maj, t - tMin);
                const Point3f p = ray(t);
                MediumProperties mp = ray.medium->SamplePoint(p, lambda);
                if (!callback(p, mp, seg->sigma_maj, T_maj)) return SampledSpectrum(1.f);
                T_maj = SampledSpectrum(1.f);
                tMin = t;
            } else {
                T_maj *= transmittance(seg->sigma_maj, seg->tMax - tMin);
                break;
            }
        }
    }
    return T_maj;
}

// The overlap [*t0, *t1] of ray(t), t in [0, tMax], with box b; false when there is none.
bool IntersectBounds(const Bounds3f &b, const Ray &ray, float tMax, float *t0, float *t1);

// Where a medium confined to a box of its own space (the grids, the cloud) is: the box, the
// transform into that space, a ray's overlap with the box and a point's place in its unit cube.
struct MediumBox {
    Bounds3f bounds;
    Transform mediumFromRender;
    // `ray` in medium space (same t) and its overlap [*t0, *t1] with the box, t in [0, tMax];
    // false when it misses.
    bool Overlap(const Ray &ray, float tMax, Ray *local, float *t0, float *t1) const {
        *local = Ray(mediumFromRender.ApplyPoint(ray.o), mediumFromRender.ApplyVector(ray.d));
        return IntersectBounds(bounds, *local, tMax, t0, t1);
    }
    // The majorant segments of a render-space ray inside the box: a DDA through `grid` (over the
    // box, in medium space) scaling sigma_t, or one segment of sigma_t when grid is null.
    MajorantIterator Majorants(const Ray &ray, float tMax, const MajorantGrid *grid, const SampledSpectrum &sigma_t) const {
        Ray local;
        float t0, t1;
        if (!Overlap(ray, tMax, &local, &t0, &t1)) return {};
        return grid ? MajorantIterator(local, t0, t1, grid, sigma_t) : MajorantIterator::Single(t0, t1, sigma_t);
    }
    Point3f ToMedium(const Point3f &pRender) const { return mediumFromRender.ApplyPoint(pRender); }
    // A render-space point in the box's unit cube (a grid's lookup coordinates).
    Point3f ToUnitCube(const Point3f &pRender) const {
        const Point3f p = ToMedium(pRender);
        return Point3f((p.x - bounds.pMin.x) / (bounds.pMax.x - bounds.pMin.x), (p.y - bounds.pMin.y) / (bounds.pMax.y - bounds.pMin.y),
                       (p.z - bounds.pMin.z) / (bounds.pMax.z - bounds.pMin.z));
    }
    std::string ToString() const;  // "[x y z]-[x y z]"
};

}  // namespace bendrt
