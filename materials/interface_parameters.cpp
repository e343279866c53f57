#include "materials/interface_parameters.h"

#include "materials/material.h"
#include "core/error.h"
#include "core/spectrum.h"

namespace bendrt {

float GetScalarIOR(const ParameterDictionary &params, const std::string &name, float def) {
    const ParsedParameter *e = params.Find(name);
    if (!e) return def;
    float eta = e->type == "float" ? params.GetOneFloat(name, def) : params.GetOneRGB(name, RGB(def)).Average();
    if (!(eta > 0)) throw UserError(e->loc, "\"" + name + "\": must be positive");
    return eta;
}

std::shared_ptr<const Spectrum> GetDispersiveIOR(const ParameterDictionary &params, const std::string &name) {
    const ParsedParameter *p = params.Find(name);
    if (!p || p->type != "spectrum") return nullptr;
    std::shared_ptr<const Spectrum> s = params.GetOneSpectrum(name);
    // A constant spectrum is no dispersion (pbrt-v4 tests for ConstantSpectrum the same way).
    if (s && s->MaxValue() == (*s)(550.f) && (*s)(400.f) == (*s)(700.f)) return nullptr;
    return s;
}

float IORAt(float eta, const Spectrum *spectral, SampledWavelengths &lambda) {
    if (!spectral || lambda.IsRGB()) return eta;
    lambda.TerminateSecondary();
    const float e = (*spectral)(lambda[0]);
    return e > 0 ? e : 1.f;  // outside the spectrum's data: no interface, as pbrt-v4
}

TrowbridgeReitzDistribution MicrofacetRoughness::Evaluate(const MaterialEvalContext &mctx) const {
    const TextureEvalContext &ctx = mctx.tex;
    float au = u->EvaluateFloat(ctx), av = v->EvaluateFloat(ctx);
    if (remap) {
        au = TrowbridgeReitzDistribution::RoughnessToAlpha(au);
        av = TrowbridgeReitzDistribution::RoughnessToAlpha(av);
    }
    TrowbridgeReitzDistribution d(au, av);
    if (mctx.regularize) d.Regularize();
    return d;
}

std::string MicrofacetRoughness::ToString() const {
    return "uroughness=" + u->ToString() + " vroughness=" + v->ToString();
}

MicrofacetRoughness GetMicrofacetRoughness(const ParameterDictionary &params, const std::string &prefix,
                                           const NamedTextures &textures) {
    auto rough = GetFloatTexture(params, prefix + "roughness", 0.f, textures);
    auto u = GetFloatTexture(params, prefix + "uroughness", std::nullopt, textures);
    auto v = GetFloatTexture(params, prefix + "vroughness", std::nullopt, textures);
    return {u ? u : rough, v ? v : rough, params.GetOneBool("remaproughness", true)};
}

void ConductorSpectra::Evaluate(const TextureEvalContext &ctx, const SampledWavelengths &lambda, SampledSpectrum *eta,
                                SampledSpectrum *k) const {
    if (reflectance) {
        // pbrt-v4: eta = 1 and k = 2 sqrt(r) / sqrt(1 - r) reproduce reflectance r at normal incidence.
        SampledSpectrum r = reflectance->EvaluateSpectrum(ctx, SpectrumKind::Albedo, lambda);
        *eta = SampledSpectrum(1.f);
        for (int c = 0; c < kSpectrumSamples; ++c) {
            float rc = std::clamp(r[c], 0.f, 0.9999f);
            (*k)[c] = 2 * std::sqrt(rc) / std::sqrt(1 - rc);
        }
    } else {
        *eta = this->eta->EvaluateSpectrum(ctx, SpectrumKind::Unbounded, lambda);
        *k = this->k->EvaluateSpectrum(ctx, SpectrumKind::Unbounded, lambda);
    }
}

std::string ConductorSpectra::ToString() const {
    return reflectance ? "reflectance=" + reflectance->ToString() : "eta=" + eta->ToString() + " k=" + k->ToString();
}

ConductorSpectra GetConductorSpectra(const MaterialCreateContext &ctx, const std::string &prefix) {
    const auto &p = ctx.params;
    ConductorSpectra s;
    s.reflectance = GetSpectrumTexture(p, "reflectance", std::nullopt, ctx.textures, true);
    if (s.reflectance) {
        if (p.Find(prefix + "eta") || p.Find(prefix + "k"))
            throw UserError(ctx.loc, "give either \"reflectance\" or \"" + prefix + "eta\"/\"" + prefix +
                                         "k\", not both");
    } else {
        s.eta = GetSpectrumTexture(p, prefix + "eta", *NamedSpectrumRGB("metal-Cu-eta"), ctx.textures, false);
        s.k = GetSpectrumTexture(p, prefix + "k", *NamedSpectrumRGB("metal-Cu-k"), ctx.textures, false);
    }
    return s;
}

LayerSlab CoatingSlab::Evaluate(const TextureEvalContext &ctx, const SampledWavelengths &lambda) const {
    LayerSlab s;
    s.thickness = std::max(thickness->EvaluateFloat(ctx), 0.f);
    s.albedo = Map(albedo->EvaluateSpectrum(ctx, SpectrumKind::Albedo, lambda),
                   [](float a) { return std::clamp(a, 0.f, 1.f); });
    s.g = std::clamp(g->EvaluateFloat(ctx), -1.f, 1.f);
    s.maxDepth = maxDepth;
    s.nSamples = nSamples;
    return s;
}

std::string CoatingSlab::ToString() const {
    return "thickness=" + thickness->ToString() + " albedo=" + albedo->ToString() + " g=" + g->ToString() +
           " maxdepth=" + std::to_string(maxDepth) + " nsamples=" + std::to_string(nSamples);
}

CoatingSlab GetCoatingSlab(const MaterialCreateContext &ctx) {
    const auto &p = ctx.params;
    CoatingSlab s;
    s.thickness = GetFloatTexture(p, "thickness", 0.01f, ctx.textures);
    s.albedo = GetSpectrumTexture(p, "albedo", RGB(0.f), ctx.textures, true);
    s.g = GetFloatTexture(p, "g", 0.f, ctx.textures);
    for (auto [name, value] : {std::pair{"maxdepth", &s.maxDepth}, std::pair{"nsamples", &s.nSamples}}) {
        *value = p.GetOneInt(name, *value);
        if (*value < 1) throw UserError(p.Find(name)->loc, std::string("\"") + name + "\": must be at least 1");
    }
    return s;
}

}  // namespace bendrt
