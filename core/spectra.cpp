#include "core/spectra.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/camera_responses.h"

namespace bendrt {

PiecewiseLinearSpectrum::PiecewiseLinearSpectrum(std::span<const float> p, bool normalize) {
    if (p.size() < 2 || p.size() % 2) throw std::invalid_argument("spectrum needs (wavelength, value) pairs");
    for (size_t i = 0; i < p.size(); i += 2) {
        if (i > 0 && p[i] <= p[i - 2]) throw std::invalid_argument("spectrum wavelengths must increase");
        lambda_.push_back(p[i]);
        value_.push_back(p[i + 1]);
    }
    if (normalize) {
        double y = SpectrumToY(*this);
        if (y > 0)
            for (float &v : value_) v = float(v / y);
    }
}

float PiecewiseLinearSpectrum::operator()(float l) const {
    if (lambda_.empty() || l < lambda_.front() || l > lambda_.back()) return 0;
    size_t i = size_t(std::upper_bound(lambda_.begin(), lambda_.end(), l) - lambda_.begin());
    if (i >= lambda_.size()) return value_.back();
    i = std::max<size_t>(i, 1) - 1;
    float t = (l - lambda_[i]) / (lambda_[i + 1] - lambda_[i]);
    return value_[i] + t * (value_[i + 1] - value_[i]);
}

float PiecewiseLinearSpectrum::MaxValue() const { return *std::max_element(value_.begin(), value_.end()); }

double BlackbodySpectrum::Planck(double lambdaNm, double T) {
    if (T <= 0) return 0;
    const double c = 299792458., h = 6.62606957e-34, kb = 1.3806488e-23;
    double l = lambdaNm * 1e-9;
    return (2 * h * c * c) / (std::pow(l, 5) * (std::exp((h * c) / (l * kb * T)) - 1));
}

BlackbodySpectrum::BlackbodySpectrum(float kelvin) : T_(kelvin) {
    if (!(kelvin > 0)) throw std::invalid_argument("blackbody temperature must be positive");
    // Wien's displacement law gives the peak.
    double peak = 2.8977721e-3 / kelvin * 1e9;
    normalization_ = float(1 / Planck(peak, kelvin));
}

float BlackbodySpectrum::operator()(float lambda) const { return float(Planck(lambda, T_)) * normalization_; }

const RGBToSpectrumTable &SpectrumTableOf(const RGBColorSpace &cs) {
    if (cs.Index() < 0) throw std::invalid_argument("colour space \"" + cs.Name() + "\" has no spectrum table");
    return RGBToSpectrumTable::Embedded(cs.Index());
}

RGBAlbedoSpectrum::RGBAlbedoSpectrum(const RGBColorSpace &cs, const RGB &rgb) : rsp_(SpectrumTableOf(cs)(rgb)) {}

namespace {
// An unbounded colour as scale x albedo: twice the largest component maps it to a half-bright
// albedo, where the table's spectra are smoothest (pbrt-v4). Negative components count as 0.
void HalfBrightAlbedo(const RGBColorSpace &cs, const RGB &rgb, float *scale, RGBSigmoidPolynomial *rsp) {
    RGB c = ClampZero(rgb);
    *scale = 2 * std::max({c.r, c.g, c.b});
    *rsp = SpectrumTableOf(cs)(*scale > 0 ? c / *scale : RGB(0.f));
}
}  // namespace

RGBUnboundedSpectrum::RGBUnboundedSpectrum(const RGBColorSpace &cs, const RGB &rgb) {
    HalfBrightAlbedo(cs, rgb, &scale_, &rsp_);
}

RGBIlluminantSpectrum::RGBIlluminantSpectrum(const RGBColorSpace &cs, const RGB &rgb) : cs_(&cs) {
    HalfBrightAlbedo(cs, rgb, &scale_, &rsp_);
}

float RGBIlluminantSpectrum::MaxValue() const {
    float m = 0;
    for (int l = int(kLambdaMin); l <= int(kLambdaMax); ++l) m = std::max(m, (*this)(float(l)));
    return m;
}

namespace {
// LiftRGB in the RGB basis: the basis' primaries are linear sRGB's.
SampledSpectrum LiftToRGBBasis(const RGB &rgb, SpectrumKind kind, const RGBColorSpace &cs) {
    const RGBColorSpace &srgb = RGBColorSpace::SRGB();
    if (kind != SpectrumKind::Albedo) return FromRGB(cs.Convert(rgb, srgb));
    const RGB clamped(std::clamp(rgb.r, 0.f, 1.f), std::clamp(rgb.g, 0.f, 1.f), std::clamp(rgb.b, 0.f, 1.f));
    return FromRGB(cs.Convert(clamped, srgb));
}
}  // namespace

SampledSpectrum LiftRGB(const RGB &rgb, SpectrumKind kind, const SampledWavelengths &lambda, const RGBColorSpace &cs) {
    if (lambda.IsRGB()) return LiftToRGBBasis(rgb, kind, cs);
    switch (kind) {
    case SpectrumKind::Albedo: return RGBAlbedoSpectrum(cs, rgb).Sample(lambda);
    case SpectrumKind::Unbounded: return RGBUnboundedSpectrum(cs, rgb).Sample(lambda);
    case SpectrumKind::Illuminant: return RGBIlluminantSpectrum(cs, rgb).Sample(lambda);
    }
    return SampledSpectrum(0.f);
}

LiftedRGB::LiftedRGB(const RGB &rgb, const RGBColorSpace &cs)
    : rgb_(rgb), cs_(&cs), albedo_(cs, rgb), unbounded_(cs, rgb), illuminant_(cs, rgb) {}

SampledSpectrum LiftedRGB::Sample(SpectrumKind kind, const SampledWavelengths &lambda) const {
    if (lambda.IsRGB()) return LiftToRGBBasis(rgb_, kind, *cs_);
    switch (kind) {
    case SpectrumKind::Albedo: return albedo_.Sample(lambda);
    case SpectrumKind::Unbounded: return unbounded_.Sample(lambda);
    case SpectrumKind::Illuminant: return illuminant_.Sample(lambda);
    }
    return SampledSpectrum(0.f);
}

namespace {
class FunctionSpectrum final : public Spectrum {
  public:
    FunctionSpectrum(float (*f)(float), float scale) : f_(f), scale_(scale) {}
    float operator()(float l) const override { return f_(l) * scale_; }
    float MaxValue() const override {
        float m = 0;
        for (int l = int(kLambdaMin); l <= int(kLambdaMax); ++l) m = std::max(m, (*this)(float(l)));
        return m;
    }

  private:
    float (*f_)(float);
    float scale_;
};
}  // namespace

std::shared_ptr<const Spectrum> NamedSpectrum(const std::string &name) {
    if (auto measured = MeasuredNamedSpectrum(name)) return measured;
    if (name == "stdillum-D65") {
        FunctionSpectrum d65(&CieD65, 1);
        return std::make_shared<FunctionSpectrum>(&CieD65, float(1 / SpectrumToY(d65)));
    }
    if (name == "stdillum-D50") {
        auto d50 = CieIlluminantD(5000);
        return std::make_shared<ScaledSpectrum>(d50, float(1 / SpectrumToY(*d50)));
    }
    if (auto camera = CameraResponseNamedSpectrum(name)) return camera;
    if (name == "stdillum-A") {
        return std::make_shared<BlackbodySpectrum>(2856);
    }
    return nullptr;
}

std::shared_ptr<const Spectrum> CieIlluminantD(float kelvin) {
    const double cct = double(kelvin) * 1.4388 / 1.4380;
    if (cct < 4000) return std::make_shared<BlackbodySpectrum>(float(cct));
    // The daylight locus' chromaticity for this CCT, then the basis weights (CIE 015).
    const double t = cct, t2 = t * t, t3 = t2 * t;
    const double x = t <= 7000 ? -4.6070e9 / t3 + 2.9678e6 / t2 + 0.09911e3 / t + 0.244063
                               : -2.0064e9 / t3 + 1.9018e6 / t2 + 0.24748e3 / t + 0.237040;
    const double y = -3 * x * x + 2.870 * x - 0.275;
    std::vector<float> pairs;
    for (int l = 300; l <= 830; l += 5) {
        pairs.push_back(float(l));
        pairs.push_back(float(CieDaylight(x, y, float(l))));
    }
    return std::make_shared<PiecewiseLinearSpectrum>(pairs);
}

std::array<double, 3> SpectrumToXYZ(const Spectrum &s) {
    double X = 0, Y = 0, Z = 0;
    for (int l = int(kLambdaMin); l <= int(kLambdaMax); ++l) {
        double v = s(float(l));
        X += CieX(float(l)) * v;
        Y += CieY(float(l)) * v;
        Z += CieZ(float(l)) * v;
    }
    double n = CieYIntegral();
    return {X / n, Y / n, Z / n};
}

double SpectrumToY(const Spectrum &s) { return SpectrumToXYZ(s)[1]; }

}  // namespace bendrt
