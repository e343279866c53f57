// Procedural near-regular SVBRDFs (bendrt matgen): a periodic pattern over a lattice cell,
// deformed by a smooth bulge and a fold, with a foreground and a background region whose
// Ashikhmin-Shirley parameters differ, plus noise. They stand in for the thesis' measured
// materials and come with ground truth (exact foreground mask, lattice, deformation).
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "materials/svbrdf_maps.h"

namespace bendrt {

// Mean Ashikhmin-Shirley parameters of a region.
struct RegionParams {
    RGB Rd, Rs;
    float nu, nv;
};

// What the pattern is at one point of the unit lattice cell [0,1)^2.
struct CellSample {
    bool foreground;
    float height;            // relative, in [0, 1]; scaled by the pattern's relief (mm)
    bool swapExponents = false;  // e.g. threads running along v: the lobe turns with them
};

class NearRegularPattern {
  public:
    virtual ~NearRegularPattern() = default;
    virtual CellSample Sample(float u, float v) const = 0;
    virtual RegionParams Foreground() const = 0;
    virtual RegionParams Background() const = 0;
    // Relief in mm at height 1.
    virtual float ReliefMm() const { return 0.3f; }
    // Relative amplitude of the noise on Rd and on the exponents.
    virtual float ColourNoise() const { return 0.08f; }
    virtual float ExponentNoise() const { return 0.15f; }
    // Noise anisotropy per region: > 1 stretches the noise along x (steel's brushed regions).
    virtual float NoiseStretch(bool foreground) const { return 1.f; }
    // Default lattice vectors for a map of `size` texels (a1, a2 in texels).
    virtual void DefaultLattice(int size, Vector2f *a1, Vector2f *a2) const {
        *a1 = Vector2f(size / 8.f, 0);
        *a2 = Vector2f(0, size / 8.f);
    }
};

// The smooth deformation: texel x shows the undeformed pattern at x + Displacement(x).
struct Deformation {
    Vector2f bulgeCenter;
    float bulgeSigma = 1, bulgeAmplitude = 0;  // radial push, peak amplitude in texels
    Vector2f foldNormal{1, 0};
    float foldOffset = 0, foldWidth = 1, foldAmplitude = 0;  // shear across a line, texels
    Vector2f Displacement(const Vector2f &x) const;
};

struct MatgenOptions {
    int size = 256;
    float mmPerTexel = 0.1f;
    uint32_t seed = 1;
    bool customLattice = false;
    Vector2f a1, a2;  // texels, used when customLattice
    float bulge = -1, fold = -1;  // amplitudes in texels; < 0: size / 40 and size / 64
    float noise = 1;              // scales the pattern's noise amplitudes
    // Evaluation sets that our own pipeline's assumptions do not describe (stroke_mask_eval_test):
    // independent per-texel noise of this relative deviation on every channel (R_d, R_s, the
    // exponents and the height, hence the normals); 0 = none.
    float texelNoise = 0;
    // How a boundary texel's parameters follow its coverage a: Linear mixes the two regions by
    // a (the model the boundary unmixing inverts); Shaded mixes by a smoothstep of a and darkens
    // R_d and R_s where the relief slopes (by N.z^4, a cavity/bevel falloff), so the area share
    // is no longer a linear function of the reflectance.
    enum class Boundary { Linear, Shaded } boundary = Boundary::Linear;
    // "" (default), "roughness", "specular" or "height": the two regions share every mean
    // parameter but that one (height: they share all, the relief alone tells them apart; the
    // others: no relief), so the pattern lives only in a non-colour channel.
    std::string contrastOnly;
    std::function<void(int)> progress;  // called with a number of finished rows (any thread)
};

// The --contrast-only choices ("" first).
const std::vector<std::string> &MatgenContrastChannels();

struct MatgenResult {
    std::unique_ptr<SvbrdfMaps> maps;
    std::vector<float> mask;  // foreground coverage per texel, row-major, in [0, 1]
    Vector2f a1, a2;
    Deformation deformation;
    RegionParams foreground, background;
};

// The registered patterns: mesh, knit, steel, leather, tiles, bricks.
std::vector<std::string> MatgenPatterns();
std::unique_ptr<NearRegularPattern> CreatePattern(const std::string &name);  // nullptr if unknown
// Generates the maps; deterministic for the options. Throws std::invalid_argument for bad options.
MatgenResult GenerateNearRegular(const NearRegularPattern &pattern, const MatgenOptions &options);

}  // namespace bendrt
