// A path's spectral quantities: values at the path's four wavelengths (pbrt-v4's
// SampledSpectrum) and the wavelengths themselves with their sampling densities
// (SampledWavelengths: a hero wavelength and three rotations of it, importance-sampled over the
// visible range, so the four are stratified and XYZ estimates have low variance).
//
// The same types also carry RGB: SampledWavelengths::RGB() stands for the three primaries
// (values R, G, B and their mean in the fourth slot), and every lift from RGB is then the identity.
// Renders are spectral; the tools that produce RGB data from BSDFs (bendrt bsdf, the BTF
// baker, BSDF tests) evaluate the same BxDFs in this RGB basis, as bendrt did before spectra.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>

#include "core/cie_data.h"
#include "core/color.h"

namespace bendrt {

inline constexpr int kSpectrumSamples = 4;

class SampledSpectrum {
  public:
    SampledSpectrum() { v_.fill(0.f); }
    explicit SampledSpectrum(float c) { v_.fill(c); }
    float operator[](int i) const { return v_[size_t(i)]; }
    float &operator[](int i) { return v_[size_t(i)]; }

#define BENDRT_SPECTRUM_OP(op)                                                       \
    SampledSpectrum operator op(const SampledSpectrum &o) const {                    \
        SampledSpectrum r;                                                           \
        for (int i = 0; i < kSpectrumSamples; ++i) r.v_[size_t(i)] = v_[size_t(i)] op o.v_[size_t(i)]; \
        return r;                                                                    \
    }                                                                                \
    SampledSpectrum &operator op##=(const SampledSpectrum &o) {                      \
        for (int i = 0; i < kSpectrumSamples; ++i) v_[size_t(i)] op## = o.v_[size_t(i)]; \
        return *this;                                                                \
    }
    BENDRT_SPECTRUM_OP(+)
    BENDRT_SPECTRUM_OP(-)
    BENDRT_SPECTRUM_OP(*)
#undef BENDRT_SPECTRUM_OP
    // Division by zero gives zero (pbrt-v4's SafeDiv; a zero-density wavelength carries nothing).
    SampledSpectrum operator/(const SampledSpectrum &o) const {
        SampledSpectrum r;
        for (int i = 0; i < kSpectrumSamples; ++i) r.v_[size_t(i)] = o.v_[size_t(i)] != 0 ? v_[size_t(i)] / o.v_[size_t(i)] : 0;
        return r;
    }
    SampledSpectrum &operator/=(const SampledSpectrum &o) { return *this = *this / o; }
    SampledSpectrum operator*(float s) const {
        SampledSpectrum r = *this;
        for (float &x : r.v_) x *= s;
        return r;
    }
    SampledSpectrum operator/(float s) const { return *this * (1 / s); }
    SampledSpectrum &operator*=(float s) { return *this = *this * s; }
    SampledSpectrum &operator/=(float s) { return *this = *this / s; }
    SampledSpectrum operator-() const { return *this * -1.f; }
    bool operator==(const SampledSpectrum &) const = default;

    bool IsBlack() const {
        return std::all_of(v_.begin(), v_.end(), [](float x) { return x == 0; });
    }
    float MaxComponent() const { return *std::max_element(v_.begin(), v_.end()); }
    float MinComponent() const { return *std::min_element(v_.begin(), v_.end()); }
    float Average() const { return (v_[0] + v_[1] + v_[2] + v_[3]) / kSpectrumSamples; }
    bool IsFinite() const {
        return std::all_of(v_.begin(), v_.end(), [](float x) { return std::isfinite(x); });
    }

  private:
    std::array<float, kSpectrumSamples> v_;
};
inline SampledSpectrum operator*(float s, const SampledSpectrum &c) { return c * s; }
// An RGB value in the RGB basis (SampledWavelengths::RGB()): R, G, B and their mean, so that
// Average() (lobe and light choices) is RGB's.
inline SampledSpectrum FromRGB(const RGB &c) {
    SampledSpectrum s;
    s[0] = c.r, s[1] = c.g, s[2] = c.b, s[3] = c.Average();
    return s;
}
// The RGB of a value in the RGB basis.
inline RGB ToRGB(const SampledSpectrum &s) { return RGB(s[0], s[1], s[2]); }
template <typename F> SampledSpectrum Map(const SampledSpectrum &s, F f) {
    SampledSpectrum r;
    for (int i = 0; i < kSpectrumSamples; ++i) r[i] = f(s[i]);
    return r;
}
inline SampledSpectrum Sqrt(const SampledSpectrum &s) { return Map(s, [](float x) { return std::sqrt(x); }); }
inline SampledSpectrum Exp(const SampledSpectrum &s) { return Map(s, [](float x) { return std::exp(x); }); }
inline SampledSpectrum ClampZero(const SampledSpectrum &s) { return Map(s, [](float x) { return std::max(0.f, x); }); }

class SampledWavelengths {
  public:
    // pbrt-v4's visible-wavelength density, 0.0039398042 / cosh^2(0.0072 (lambda - 538)) over
    // 360-830 nm: close to the sum of the colour-matching functions, so XYZ estimates are good.
    static float VisiblePdf(float lambda) {
        if (lambda < kLambdaMin || lambda > kLambdaMax) return 0;
        return 0.0039398042f / Sqr(std::cosh(0.0072f * (lambda - 538)));
    }
    static float SampleVisible(float u) { return VisibleAt(VisibleCdfArgument(u)); }
    // The hero wavelength from u and three more from u + k/4 (mod 1).
    static SampledWavelengths SampleVisibleHero(float u) {
        SampledWavelengths w;
        for (int i = 0; i < kSpectrumSamples; ++i) {
            float up = u + float(i) / kSpectrumSamples;
            if (up > 1) up -= 1;
            // SampleVisible inverts the CDF at x; as 0.0072 * 138.888889 = 1, the density there is
            // 0.0039398042 / cosh^2(atanh x) = 0.0039398042 (1 - x^2), without the cosh (which
            // took 3% of a simple scene's time).
            const float x = VisibleCdfArgument(up), lambda = VisibleAt(x);
            w.lambda_[size_t(i)] = lambda;
            w.pdf_[size_t(i)] = lambda < kLambdaMin || lambda > kLambdaMax ? 0 : 0.0039398042f * (1 - x * x);
        }
        return w;
    }
    // The RGB basis (see the top of this file).
    static SampledWavelengths RGB() {
        SampledWavelengths w;
        w.lambda_.fill(0.f);
        w.pdf_.fill(1.f);
        return w;
    }
    bool IsRGB() const { return lambda_[0] == 0; }
    // Fixed wavelengths with unit densities (tests, projections).
    static SampledWavelengths At(const std::array<float, kSpectrumSamples> &lambda) {
        SampledWavelengths w;
        w.lambda_ = lambda;
        w.pdf_.fill(1.f);
        return w;
    }
    float operator[](int i) const { return lambda_[size_t(i)]; }
    SampledSpectrum PDF() const {
        SampledSpectrum p;
        for (int i = 0; i < kSpectrumSamples; ++i) p[i] = pdf_[size_t(i)];
        return p;
    }
    // Wavelength-dependent refraction: only the hero wavelength goes on, with all the density
    // (pbrt-v4 terminates the others).
    void TerminateSecondary() {
        if (SecondaryTerminated()) return;
        for (int i = 1; i < kSpectrumSamples; ++i) pdf_[size_t(i)] = 0;
        pdf_[0] /= kSpectrumSamples;
    }
    bool SecondaryTerminated() const {
        for (int i = 1; i < kSpectrumSamples; ++i)
            if (pdf_[size_t(i)] != 0) return false;
        return true;
    }

  private:
    static float Sqr(float x) { return x * x; }
    // SampleVisible(u) = VisibleAt(VisibleCdfArgument(u)): pbrt-v4's inverted CDF, in two steps
    // so that SampleVisibleHero keeps x for the density.
    static float VisibleCdfArgument(float u) { return 0.85691062f - 1.82750197f * u; }
    // atanh x as log((1 + x) / (1 - x)) / 2: glibc's atanhf goes through log1pf at three times
    // logf's cost, four times per camera sample. x lies in [-0.971, 0.857], where neither
    // quotient term cancels.
    static float VisibleAt(float x) { return 538 - 69.4444444f * std::log((1 + x) / (1 - x)); }
    std::array<float, kSpectrumSamples> lambda_{}, pdf_{};
};

}  // namespace bendrt
