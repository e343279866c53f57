// Spectra as pbrt-v4's scene files give them, evaluated at any wavelength (nm): constants,
// piecewise-linear tables (named spectra, "spectrum" parameters, .spd files), blackbodies, and
// RGB lifted to spectra through a colour space's sigmoid-polynomial table: albedos (in [0, 1]),
// unbounded values (a scaled albedo) and illuminants (an unbounded value times the space's
// illuminant).
#pragma once
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/color_space.h"
#include "core/sampled_spectrum.h"

namespace bendrt {

class Spectrum {
  public:
    virtual ~Spectrum() = default;
    virtual float operator()(float lambda) const = 0;
    virtual float MaxValue() const = 0;
    SampledSpectrum Sample(const SampledWavelengths &lambda) const {
        SampledSpectrum s;
        for (int i = 0; i < kSpectrumSamples; ++i) s[i] = (*this)(lambda[i]);
        return s;
    }
};

class ConstantSpectrum final : public Spectrum {
  public:
    explicit ConstantSpectrum(float c) : c_(c) {}
    float operator()(float) const override { return c_; }
    float MaxValue() const override { return c_; }

  private:
    float c_;
};

// Linear between (lambda, value) nodes, zero outside them (pbrt-v4).
class PiecewiseLinearSpectrum final : public Spectrum {
  public:
    // Interleaved pairs with increasing wavelengths; throws std::invalid_argument otherwise.
    // `normalize`: scaled to CIE Y = 1 (pbrt-v4 does so for its named illuminants).
    explicit PiecewiseLinearSpectrum(std::span<const float> lambdaValuePairs, bool normalize = false);
    float operator()(float lambda) const override;
    float MaxValue() const override;

  private:
    std::vector<float> lambda_, value_;
};

// Planck's law at temperature T, divided by its peak (so its maximum is 1, as pbrt-v4).
class BlackbodySpectrum final : public Spectrum {
  public:
    explicit BlackbodySpectrum(float kelvin);
    float operator()(float lambda) const override;
    float MaxValue() const override { return 1; }
    static double Planck(double lambdaNm, double kelvin);

  private:
    float T_, normalization_;
};

class RGBAlbedoSpectrum final : public Spectrum {
  public:
    RGBAlbedoSpectrum(const RGBColorSpace &cs, const RGB &rgb);
    float operator()(float lambda) const override { return rsp_(lambda); }
    float MaxValue() const override { return rsp_.MaxValue(); }

  private:
    RGBSigmoidPolynomial rsp_;
};

class RGBUnboundedSpectrum final : public Spectrum {
  public:
    RGBUnboundedSpectrum(const RGBColorSpace &cs, const RGB &rgb);
    float operator()(float lambda) const override { return scale_ * rsp_(lambda); }
    float MaxValue() const override { return scale_ * rsp_.MaxValue(); }

  private:
    float scale_;
    RGBSigmoidPolynomial rsp_;
};

class RGBIlluminantSpectrum final : public Spectrum {
  public:
    RGBIlluminantSpectrum(const RGBColorSpace &cs, const RGB &rgb);
    float operator()(float lambda) const override {
        return scale_ * rsp_(lambda) * float(cs_->Illuminant(lambda));
    }
    float MaxValue() const override;

  private:
    float scale_;
    RGBSigmoidPolynomial rsp_;
    const RGBColorSpace *cs_;
};

class ScaledSpectrum final : public Spectrum {
  public:
    ScaledSpectrum(std::shared_ptr<const Spectrum> s, float scale) : s_(std::move(s)), scale_(scale) {}
    float operator()(float lambda) const override { return scale_ * (*s_)(lambda); }
    float MaxValue() const override { return scale_ * s_->MaxValue(); }

  private:
    std::shared_ptr<const Spectrum> s_;
    float scale_;
};

// How an RGB value becomes a spectrum: a reflectance in [0, 1] (clamped), an unbounded
// non-negative value (an IOR, an absorption), or an illuminant (times the colour space's own).
enum class SpectrumKind { Albedo, Unbounded, Illuminant };
// The RGB value (of colour space `cs`) at the path's wavelengths, by cs's table; in the RGB
// basis, FromRGB of it in linear sRGB, the basis' primaries (clamped for albedos, in cs).
SampledSpectrum LiftRGB(const RGB &rgb, SpectrumKind kind, const SampledWavelengths &lambda,
                        const RGBColorSpace &cs = RGBColorSpace::SRGB());

// LiftRGB of one fixed colour, its three sigmoid polynomials looked up once: a constant
// texture's reflectance is lifted at every hit, and the table lookup was 3% of a render.
class LiftedRGB {
  public:
    LiftedRGB(const RGB &rgb, const RGBColorSpace &cs);
    // The same values as LiftRGB(rgb, kind, lambda, cs).
    SampledSpectrum Sample(SpectrumKind kind, const SampledWavelengths &lambda) const;

  private:
    RGB rgb_;
    const RGBColorSpace *cs_;
    RGBAlbedoSpectrum albedo_;
    RGBUnboundedSpectrum unbounded_;
    RGBIlluminantSpectrum illuminant_;
};

// A spectrum given in the scene file (named, blackbody, wavelength-value pairs) together with
// its RGB, which the RGB basis uses.
struct SpectralValue {
    std::shared_ptr<const Spectrum> spectrum;
    RGB rgb;
    SampledSpectrum At(const SampledWavelengths &lambda) const {
        return lambda.IsRGB() || !spectrum ? FromRGB(rgb) : spectrum->Sample(lambda);
    }
};

// pbrt-v4's named spectra that bendrt has spectral data for: the D65, D50 and A illuminants, the
// metals Ag, Al, Au, Cu (eta, k), the seven glasses and the camera sensors' responses; nullptr for the others (metal-CuZn,
// the other illuminants), whose RGB (NamedSpectrumRGB) is lifted instead.
std::shared_ptr<const Spectrum> NamedSpectrum(const std::string &name);
// The measured tables among them (core/named_spectra_data.cpp).
std::shared_ptr<const Spectrum> MeasuredNamedSpectrum(const std::string &name);

// pbrt-v4's Spectra::D: the CIE D illuminant of correlated colour temperature T (kelvin, after
// pbrt-v4's correction of T for the revised radiation constant c2, so D(6500) is D65 and D(5000)
// D50), relative power (S0 + M1 S1 + M2 S2) / 100; below 4000 K, where the CIE daylight locus is
// undefined, the blackbody of that temperature.
std::shared_ptr<const Spectrum> CieIlluminantD(float kelvin);

// The table of a colour space (only sRGB has one: other spaces are an error where used).
const RGBToSpectrumTable &SpectrumTableOf(const RGBColorSpace &cs);

// CIE XYZ of a spectrum (1 nm sums over 360-830 nm, divided by the y-bar integral: a spectrum
// of constant 1 has Y = 1).
std::array<double, 3> SpectrumToXYZ(const Spectrum &s);
// Its Y alone.
double SpectrumToY(const Spectrum &s);

}  // namespace bendrt
