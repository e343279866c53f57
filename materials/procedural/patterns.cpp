// The matgen patterns: one class each, one row each in the table at the end. Each is a
// periodic in/out test over the unit lattice cell with a relief, and the mean
// Ashikhmin-Shirley parameters of its foreground and background.
#include <algorithm>
#include <cmath>

#include "materials/procedural/near_regular_pattern.h"

namespace bendrt {

namespace {

float Smooth(float e0, float e1, float x) {
    float t = std::clamp((x - e0) / (e1 - e0), 0.f, 1.f);
    return t * t * (3 - 2 * t);
}

// Woven wire mesh (the thesis' grey mesh): threads along u and v over square holes, woven
// over/under; the specular lobe runs along each thread.
class MeshPattern final : public NearRegularPattern {
  public:
    CellSample Sample(float u, float v) const override {
        const float half = 0.18f;
        float du = std::abs(u - 0.5f), dv = std::abs(v - 0.5f);
        bool horizontal = dv < half, vertical = du < half;
        if (!horizontal && !vertical) return {false, 0.f};
        // Over/under: the horizontal thread lies on top in one diagonal pair of crossings.
        float hh = horizontal ? std::sqrt(1 - Sqr(dv / half)) * (0.6f + 0.4f * std::cos(2 * Pi * u)) : 0;
        float hv = vertical ? std::sqrt(1 - Sqr(du / half)) * (0.6f - 0.4f * std::cos(2 * Pi * v)) : 0;
        return {true, std::max(hh, hv), hv > hh};
    }
    RegionParams Foreground() const override { return {RGB(0.30f), RGB(0.35f), 400, 20}; }
    RegionParams Background() const override { return {RGB(0.02f), RGB(0.01f), 5, 5}; }
    float ReliefMm() const override { return 0.4f; }
};

// Knitted wool: a "V" of two slanted loops per cell, stacked in columns.
class KnitPattern final : public NearRegularPattern {
  public:
    CellSample Sample(float u, float v) const override {
        // Two ellipses, leaning left and right, meeting at the bottom of the cell.
        auto loop = [&](float cx, float tilt) {
            float x = u - cx, y = v - 0.5f;
            float c = std::cos(tilt), s = std::sin(tilt);
            float a = (c * x + s * y) / 0.16f, b = (-s * x + c * y) / 0.42f;
            return a * a + b * b;
        };
        float l = loop(0.30f, -0.45f), r = loop(0.70f, 0.45f);
        float d = std::min(l, r);
        if (d >= 1) return {false, 0.f};
        return {true, std::sqrt(1 - d), r < l};
    }
    RegionParams Foreground() const override { return {RGB(0.55f, 0.12f, 0.10f), RGB(0.04f), 8, 3}; }
    RegionParams Background() const override { return {RGB(0.15f, 0.03f, 0.03f), RGB(0.02f), 2, 2}; }
    float ColourNoise() const override { return 0.12f; }
    void DefaultLattice(int size, Vector2f *a1, Vector2f *a2) const override {
        *a1 = Vector2f(size / 10.f, 0);
        *a2 = Vector2f(0, size / 7.f);
    }
};

// Structured steel: tilted ellipses (semi-axes 0.33 and 0.11 of the cell, rotated 0.6 rad) in a
// diamond lattice that differ from their surroundings only in the anisotropy of the exponent
// noise (brushed, stretched along x, on the ellipses; isotropic
// around them). Every mean parameter is shared (R_d = 0) and there is no relief, so only the
// texture of the noise tells the regions apart: the hard case for masks.
class SteelPattern final : public NearRegularPattern {
  public:
    CellSample Sample(float u, float v) const override {
        float x = u - 0.5f, y = v - 0.5f;
        float c = std::cos(0.6f), s = std::sin(0.6f);
        float a = (c * x + s * y) / 0.33f, b = (-s * x + c * y) / 0.11f;
        float d = a * a + b * b;
        return {d < 1, 0.f};
    }
    RegionParams Foreground() const override { return {RGB(0.f), RGB(0.6f, 0.6f, 0.62f), 150, 150}; }
    RegionParams Background() const override { return Foreground(); }
    float ColourNoise() const override { return 0.f; }
    float ExponentNoise() const override { return 0.6f; }
    float NoiseStretch(bool foreground) const override { return foreground ? 8.f : 1.f; }
    float ReliefMm() const override { return 0.f; }
    void DefaultLattice(int size, Vector2f *a1, Vector2f *a2) const override {
        *a1 = Vector2f(size / 8.f, 0);
        *a2 = Vector2f(size / 16.f, size / 8.f);
    }
};

// Leather grain: rounded cells (the foreground) separated by creases, on a sheared lattice.
class LeatherPattern final : public NearRegularPattern {
  public:
    CellSample Sample(float u, float v) const override {
        float x = u - 0.5f, y = v - 0.5f;
        float d = std::pow(std::pow(std::abs(x), 3.f) + std::pow(std::abs(y), 3.f), 1 / 3.f);  // rounded square
        if (d >= 0.40f) return {false, 0.f};
        return {true, Smooth(0.40f, 0.25f, d) * (0.8f + 0.2f * std::cos(2 * Pi * (u + v)))};
    }
    RegionParams Foreground() const override { return {RGB(0.35f, 0.18f, 0.08f), RGB(0.08f), 20, 20}; }
    RegionParams Background() const override { return {RGB(0.12f, 0.06f, 0.03f), RGB(0.03f), 5, 5}; }
    float ColourNoise() const override { return 0.15f; }
    float ReliefMm() const override { return 0.2f; }
    void DefaultLattice(int size, Vector2f *a1, Vector2f *a2) const override {
        *a1 = Vector2f(size / 12.f, 0);
        *a2 = Vector2f(size / 40.f, size / 11.f);
    }
};

// Glazed tiles (foreground) in rough grout.
class TilesPattern final : public NearRegularPattern {
  public:
    CellSample Sample(float u, float v) const override {
        const float half = 0.42f, corner = 0.06f;
        float x = std::max(std::abs(u - 0.5f) - (half - corner), 0.f);
        float y = std::max(std::abs(v - 0.5f) - (half - corner), 0.f);
        bool tile = x * x + y * y < corner * corner;
        if (!tile) return {false, 0.f};
        float edge = std::min(half - std::abs(u - 0.5f), half - std::abs(v - 0.5f));
        return {true, Smooth(0.f, 0.05f, edge)};
    }
    RegionParams Foreground() const override { return {RGB(0.55f, 0.60f, 0.65f), RGB(0.25f), 800, 800}; }
    RegionParams Background() const override { return {RGB(0.35f, 0.33f, 0.30f), RGB(0.02f), 3, 3}; }
    float ReliefMm() const override { return 1.0f; }
};

// Running-bond bricks (the foreground) in mortar on the primitive lattice of the bond: a1 along
// a course, a2 = a1 / 2 + one course up, so each cell holds one brick whose vertical joints stay
// vertical (they lie at u + v / 2 = 0 mod 1). The bricks differ from the mortar in roughness,
// specular level and relief; their diffuse colours are within 3% of each other, under a colour
// noise of twice that: a pattern the lightness of R_d barely shows.
class BricksPattern final : public NearRegularPattern {
  public:
    CellSample Sample(float u, float v) const override {
        const float ju = 0.07f, jv = 0.15f, aspect = 0.455f;  // half joints (cell units); course height / a1
        float col = u + 0.5f * v;
        col -= std::floor(col);
        float edge = std::min({col - ju, 1 - ju - col, (v - jv) * aspect, (1 - jv - v) * aspect});
        if (edge <= 0) return {false, 0.f};
        return {true, Smooth(0.f, 0.04f, edge)};
    }
    RegionParams Foreground() const override { return {RGB(0.40f, 0.23f, 0.17f), RGB(0.03f), 4, 4}; }
    RegionParams Background() const override { return {RGB(0.412f, 0.237f, 0.175f), RGB(0.10f), 60, 60}; }
    float ColourNoise() const override { return 0.06f; }
    float ReliefMm() const override { return 0.8f; }
    void DefaultLattice(int size, Vector2f *a1, Vector2f *a2) const override {
        *a1 = Vector2f(size / 5.f, 0);
        *a2 = Vector2f(size / 10.f, 0.455f * size / 5.f);
    }
};

struct Entry {
    const char *name;
    std::unique_ptr<NearRegularPattern> (*create)();
};
template <typename T> std::unique_ptr<NearRegularPattern> Make() { return std::make_unique<T>(); }
const Entry kPatterns[] = {
    {"mesh", Make<MeshPattern>},
    {"knit", Make<KnitPattern>},
    {"steel", Make<SteelPattern>},
    {"leather", Make<LeatherPattern>},
    {"tiles", Make<TilesPattern>},
    {"bricks", Make<BricksPattern>},
};

}  // namespace

std::vector<std::string> MatgenPatterns() {
    std::vector<std::string> r;
    for (const auto &e : kPatterns) r.push_back(e.name);
    return r;
}

std::unique_ptr<NearRegularPattern> CreatePattern(const std::string &name) {
    for (const auto &e : kPatterns)
        if (name == e.name) return e.create();
    return nullptr;
}

}  // namespace bendrt
