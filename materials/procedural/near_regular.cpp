#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <tbb/parallel_for.h>

#include "materials/procedural/near_regular_pattern.h"
#include "materials/procedural/value_noise.h"

namespace bendrt {

Vector2f Deformation::Displacement(const Vector2f &x) const {
    Vector2f d(0, 0);
    Vector2f r = x - bulgeCenter;
    float g = std::exp(-(r.x * r.x + r.y * r.y) / (2 * bulgeSigma * bulgeSigma));
    d = d + r * (bulgeAmplitude * g / bulgeSigma);
    float s = x.x * foldNormal.x + x.y * foldNormal.y - foldOffset;
    float step = 0.5f * (1 + std::tanh(s / foldWidth));
    Vector2f along(-foldNormal.y, foldNormal.x);
    return d + along * (foldAmplitude * step);
}

namespace {
constexpr int kSuper = 8;  // 8 x 8 subsamples per texel for coverage and height

float Frac(float v) { return v - std::floor(v); }

// An independent standard normal deviate per (texel, channel) for the seed (Box-Muller on two
// hashed uniforms): the per-texel noise of --texel-noise.
float TexelGauss(uint32_t seed, size_t texel, int channel) {
    uint64_t h1 = MixBits(Hash(int(texel), channel, seed)), h2 = MixBits(h1 ^ 0x5bd1e9955bd1e995ull);
    float u1 = (float(h1 >> 40) + 0.5f) * 0x1p-24f, u2 = float(h2 >> 40) * 0x1p-24f;
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * Pi * u2);
}
// The bulge and the fold, placed at random by the seed (amplitudes from the options when given).
Deformation RandomDeformation(float n, const MatgenOptions &o) {
    Deformation def;
    RNG rng(o.seed, 0x9e3779b97f4a7c15ull);
    def.bulgeCenter = Vector2f(n * (0.3f + 0.4f * rng.Uniform()), n * (0.3f + 0.4f * rng.Uniform()));
    def.bulgeSigma = n * 0.15f;
    def.bulgeAmplitude = o.bulge >= 0 ? o.bulge : n / 40;
    float angle = Pi * (0.2f + 0.6f * rng.Uniform());
    def.foldNormal = Vector2f(std::cos(angle), std::sin(angle));
    def.foldOffset = n * (0.4f + 0.2f * rng.Uniform()) * (def.foldNormal.x + def.foldNormal.y);
    def.foldWidth = n * 0.05f;
    def.foldAmplitude = o.fold >= 0 ? o.fold : n / 64;
    return def;
}

// Foreground coverage, relief height (mm) and exponent-swap share per texel, 8 x 8 subsamples of
// the deformed lattice each.
void SampleCells(const NearRegularPattern &pattern, MatgenResult &res, const MatgenOptions &o, float det, float reliefMm,
                 std::vector<float> &height, std::vector<float> &swapFrac) {
    const int w = o.size;
    const Deformation &def = res.deformation;
    // Inverse lattice: cell coordinates (u, v) of a texel-space point.
    const float i00 = res.a2.y / det, i01 = -res.a2.x / det, i10 = -res.a1.y / det, i11 = res.a1.x / det;
    // Rows are independent: parallel, and deterministic whatever the thread count.
    tbb::parallel_for(0, w, [&](int y) {
        for (int x = 0; x < w; ++x) {
            int fg = 0, swaps = 0;
            float h = 0;
            for (int sy = 0; sy < kSuper; ++sy)
                for (int sx = 0; sx < kSuper; ++sx) {
                    Vector2f p(x + (sx + 0.5f) / kSuper, y + (sy + 0.5f) / kSuper);
                    Vector2f q = p + def.Displacement(p);
                    float u = Frac(i00 * q.x + i01 * q.y), v = Frac(i10 * q.x + i11 * q.y);
                    CellSample c = pattern.Sample(u, v);
                    fg += c.foreground;
                    swaps += c.swapExponents;
                    h += c.height;
                }
            size_t i = size_t(y) * w + x;
            res.mask[i] = float(fg) / (kSuper * kSuper);
            height[i] = h / (kSuper * kSuper) * reliefMm;
            swapFrac[i] = float(swaps) / (kSuper * kSuper);
        }
        if (o.progress) o.progress(1);
    });

}

// The Ashikhmin-Shirley parameters (planes Rd.RGB, Rs.RGB, nu, nv) mixed by coverage (linearly,
// or for Boundary::Shaded by a smoothstep and darkened by the relief's slope: planes[10] = N.z),
// with the pattern's colour and exponent noise and the per-texel noise.
void MixRegionParameters(const NearRegularPattern &pattern, const MatgenResult &res, const MatgenOptions &o,
                         const std::vector<float> &swapFrac, std::vector<float> *planes) {
    const int w = o.size;
    ValueNoise colourNoise(o.seed * 7919u + 1), expNoiseFg(o.seed * 7919u + 2), expNoiseBg(o.seed * 7919u + 3);
    const float noiseScale = std::max(2.f, std::min(Length(Vector3f(res.a1.x, res.a1.y, 0)),
                                                    Length(Vector3f(res.a2.x, res.a2.y, 0))) / 4);
    const bool shaded = o.boundary == MatgenOptions::Boundary::Shaded;
    const uint32_t texelSeed = o.seed * 7919u + 4;
    for (int y = 0; y < w; ++y)
        for (int x = 0; x < w; ++x) {
            size_t i = size_t(y) * w + x;
            const float cover = res.mask[i];
            const float a = shaded ? cover * cover * (3 - 2 * cover) : cover;
            const float shade = shaded ? std::pow(std::max(planes[10][i], 0.f), 4.f) : 1.f;
            // Per-texel noise: a multiplicative factor per channel (0: R, G, B of R_d, 3-5: R_s, 6-7: exponents).
            auto texel = [&](int channel) {
                return o.texelNoise > 0 ? std::max(0.f, 1 + o.texelNoise * TexelGauss(texelSeed, i, channel)) : 1.f;
            };
            const RegionParams &F = res.foreground, &B = res.background;
            float cn = o.noise * pattern.ColourNoise() * colourNoise.Fbm(x / noiseScale, y / noiseScale);
            // Exponent noise per region; a stretch > 1 elongates it along x (anisotropic noise).
            auto expNoise = [&](const ValueNoise &nz, bool fgRegion) {
                float s = pattern.NoiseStretch(fgRegion);
                return o.noise * pattern.ExponentNoise() * nz.Fbm(x / (noiseScale * s), y / noiseScale);
            };
            float enF = expNoise(expNoiseFg, true), enB = expNoise(expNoiseBg, false);
            float sw = std::min(1.f, swapFrac[i] / std::max(cover, 1e-6f));
            float nuF = (1 - sw) * F.nu + sw * F.nv;
            float nvF = (1 - sw) * F.nv + sw * F.nu;
            float nu = (a * nuF * std::exp(enF) + (1 - a) * B.nu * std::exp(enB)) * texel(6);
            float nv = (a * nvF * std::exp(enF) + (1 - a) * B.nv * std::exp(enB)) * texel(7);
            for (int c = 0; c < 3; ++c) {
                float rs = std::min(0.95f, (a * F.Rs[c] + (1 - a) * B.Rs[c]) * shade * texel(3 + c));
                float rd = (a * F.Rd[c] + (1 - a) * B.Rd[c]) * (1 + cn) * shade * texel(c);
                planes[c][i] = std::clamp(rd, 0.f, 1 - rs);
                planes[3 + c][i] = rs;
            }
            planes[6][i] = std::max(nu, 0.f);
            planes[7][i] = std::max(nv, 0.f);
        }
}

// Planes N.X, N.Y, N.Z and H from the height field (central differences, wrap-around).
void NormalsFromHeight(const std::vector<float> &height, int w, float mm, std::vector<float> *planes) {
    for (int y = 0; y < w; ++y)
        for (int x = 0; x < w; ++x) {
            auto H = [&](int xx, int yy) { return height[size_t((yy + w) % w) * w + (xx + w) % w]; };
            float dx = (H(x + 1, y) - H(x - 1, y)) / (2 * mm), dy = (H(x, y + 1) - H(x, y - 1)) / (2 * mm);
            Vector3f nrm = Normalize(Vector3f(-dx, -dy, 1));
            size_t i = size_t(y) * w + x;
            planes[8][i] = nrm.x;
            planes[9][i] = nrm.y;
            planes[10][i] = nrm.z;
            planes[11][i] = height[i];
        }
}

}  // namespace

const std::vector<std::string> &MatgenContrastChannels() {
    static const std::vector<std::string> k = {"", "roughness", "specular", "height"};
    return k;
}

MatgenResult GenerateNearRegular(const NearRegularPattern &pattern, const MatgenOptions &o) {
    if (o.size < 8 || o.size > 8192) throw std::invalid_argument("--size must lie in [8, 8192]");
    if (!(o.mmPerTexel > 0)) throw std::invalid_argument("--mm-per-texel must be positive");
    if (!(o.texelNoise >= 0 && o.texelNoise <= 1)) throw std::invalid_argument("--texel-noise must lie in [0, 1]");
    const auto &channels = MatgenContrastChannels();
    if (std::find(channels.begin(), channels.end(), o.contrastOnly) == channels.end())
        throw std::invalid_argument("--contrast-only must be roughness, specular or height, not \"" + o.contrastOnly + "\"");
    MatgenResult res;
    if (o.customLattice) {
        res.a1 = o.a1;
        res.a2 = o.a2;
    } else {
        pattern.DefaultLattice(o.size, &res.a1, &res.a2);
    }
    float det = res.a1.x * res.a2.y - res.a1.y * res.a2.x;
    if (std::abs(det) < 1) throw std::invalid_argument("lattice vectors are (nearly) parallel or shorter than a texel");
    const float n = float(o.size);
    res.deformation = RandomDeformation(n, o);
    res.foreground = pattern.Foreground();
    res.background = pattern.Background();
    float reliefMm = pattern.ReliefMm();
    if (!o.contrastOnly.empty()) {
        RegionParams &F = res.foreground, &B = res.background;
        const RegionParams b = B;
        B = F;
        if (o.contrastOnly == "roughness") B.nu = b.nu, B.nv = b.nv;
        if (o.contrastOnly == "specular") B.Rs = b.Rs;
        if (o.contrastOnly == "height" && !(reliefMm > 0))
            throw std::invalid_argument("--contrast-only height: this pattern has no relief");
        if (o.contrastOnly != "height") reliefMm = 0;
        if (o.contrastOnly == "roughness" && F.nu == b.nu && F.nv == b.nv)
            throw std::invalid_argument("--contrast-only roughness: this pattern's regions share their roughness");
        if (o.contrastOnly == "specular" && F.Rs.r == b.Rs.r && F.Rs.g == b.Rs.g && F.Rs.b == b.Rs.b)
            throw std::invalid_argument("--contrast-only specular: this pattern's regions share their R_s");
    }

    const int w = o.size;
    const size_t texels = size_t(w) * w;
    std::vector<float> planes[12];
    for (auto &p : planes) p.resize(texels);
    res.mask.resize(texels);
    std::vector<float> height(texels), swapFrac(texels);
    SampleCells(pattern, res, o, det, reliefMm, height, swapFrac);
    if (o.texelNoise > 0)  // the height's noise: a tenth of the relief (it is differentiated into the normals)
        for (size_t i = 0; i < texels; ++i) height[i] += o.texelNoise * 0.1f * reliefMm * TexelGauss(o.seed * 7919u + 5, i, 0);
    NormalsFromHeight(height, w, o.mmPerTexel, planes);
    MixRegionParameters(pattern, res, o, swapFrac, planes);
    TextureStack stack(w, w, o.mmPerTexel);
    const char *names[12] = {"Rd.R", "Rd.G", "Rd.B", "Rs.R", "Rs.G", "Rs.B", "nu", "nv", "N.X", "N.Y", "N.Z", "H"};
    for (int k = 0; k < 12; ++k) stack.AddPlane(names[k], std::move(planes[k]));
    res.maps = std::make_unique<SvbrdfMaps>(std::move(stack));
    return res;
}

}  // namespace bendrt
