#include "materials/bxdfs/layered_bxdf.h"

#include <sstream>

#include "materials/bxdfs/hg_phase_function.h"
#include "core/rng.h"
#include "core/sampling.h"

namespace bendrt {

namespace {

// One of the two interfaces in the slab's frame. The bottom interface's BxDF sees the slab on
// its lower side (pbrt-v4's TopOrBottomBxDF): directions are mirrored in z on the way in and out.
struct Interface {
    const BxDF *bxdf;
    bool bottom;
    Vector3f In(const Vector3f &w) const { return bottom ? -w : w; }
    SampledSpectrum f(const Vector3f &wo, const Vector3f &wi, TransportMode mode) const {
        return bxdf->f(In(wo), In(wi), mode);
    }
    std::optional<BSDFSample> Sample_f(const Vector3f &wo, float uc, const Point2f &u, TransportMode mode,
                                       ReflTrans lobes = ReflTrans::All) const {
        auto s = bxdf->Sample_f(In(wo), uc, u, mode, lobes);
        if (s) s->wi = In(s->wi);
        return s;
    }
    float PDF(const Vector3f &wo, const Vector3f &wi, TransportMode mode, ReflTrans lobes = ReflTrans::All) const {
        return bxdf->PDF(In(wo), In(wi), mode, lobes);
    }
    bool IsSpecular() const { return bxdf->IsSpecular(); }
};

// Transmittance through the slab's unit-extinction medium over a height difference dz along w.
float Tr(float dz, const Vector3f &w) {
    if (std::abs(dz) <= std::numeric_limits<float>::min()) return 1;
    return std::exp(-std::abs(dz / w.z));
}

bool Usable(const std::optional<BSDFSample> &s) { return s && !s->f.IsBlack() && s->pdf > 0 && s->wi.z != 0; }

float SampleExponential(float u, float a) { return -std::log(1 - u) / a; }

class Walk {
  public:
    Walk(uint64_t a, uint64_t b) : rng_(a, b) {}
    float operator()() { return rng_.Uniform(); }

  private:
    RNG rng_;
};

}  // namespace

LayeredBxDF::LayeredBxDF(const BxDF *top, const BxDF *bottom, const LayerSlab &slab, bool twoSided)
    : top_(top), bottom_(bottom), slab_(slab), twoSided_(twoSided) {
    slab_.thickness = std::max(slab_.thickness, std::numeric_limits<float>::min());
    slab_.nSamples = std::max(slab_.nSamples, 1);
    slab_.maxDepth = std::max(slab_.maxDepth, 1);
}

SampledSpectrum LayeredBxDF::Eval(const Vector3f &woIn, const Vector3f &wiIn, TransportMode mode) const {
    Vector3f wo = woIn, wi = wiIn;
    if (twoSided_ && wo.z < 0) {
        wo = -wo;
        wi = -wi;
    }
    const float thickness = slab_.thickness;
    const bool enteredTop = twoSided_ || wo.z > 0;
    const Interface top{top_, false}, bottom{bottom_, true};
    const Interface enter = enteredTop ? top : bottom;
    // The path leaves through the bottom when it is a transmission entered at the top, or a
    // reflection entered at the bottom.
    const bool exitBottom = SameHemisphere(wo, wi) ^ enteredTop;
    const Interface exit = exitBottom ? bottom : top, nonExit = exitBottom ? top : bottom;
    const float exitZ = exitBottom ? 0 : thickness;
    const int n = slab_.nSamples;

    SampledSpectrum f(0.f);
    if (SameHemisphere(wo, wi)) f = enter.f(wo, wi, mode) * float(n);

    Walk r(Hash(wo), Hash(wi));
    const HGPhaseFunction phase(slab_.g);
    const bool scatters = !slab_.albedo.IsBlack();
    for (int s = 0; s < n; ++s) {
        // Into the slab through the entrance, and the light's side through the exit.
        auto wos = enter.Sample_f(wo, r(), {r(), r()}, mode, ReflTrans::Transmission);
        if (!Usable(wos)) continue;
        auto wis = exit.Sample_f(wi, r(), {r(), r()}, !mode, ReflTrans::Transmission);
        if (!Usable(wis)) continue;

        SampledSpectrum beta = wos->f * (AbsCosTheta(wos->wi) / wos->pdf);
        float z = enteredTop ? thickness : 0;
        Vector3f w = wos->wi;
        for (int depth = 0; depth < slab_.maxDepth; ++depth) {
            if (depth > 3 && beta.MaxComponent() < 0.25f) {
                float q = std::max(0.f, 1 - beta.MaxComponent());
                if (r() < q) break;
                beta /= 1 - q;
            }
            if (!scatters) {
                z = (z == thickness) ? 0 : thickness;
                beta *= Tr(thickness, w);
            } else {
                float dz = SampleExponential(r(), 1 / std::abs(w.z));
                float zp = w.z > 0 ? z + dz : z - dz;
                if (0 < zp && zp < thickness) {
                    // A scattering event in the medium: NEE through the exit along wis...
                    float wt = 1;
                    if (!exit.IsSpecular()) wt = PowerHeuristic(1, wis->pdf, 1, phase.PDF(-w, -wis->wi));
                    f += beta * slab_.albedo * (phase.p(-w, -wis->wi) * wt * Tr(zp - exitZ, wis->wi) / wis->pdf) *
                         wis->f;
                    // ...then a new direction from the phase function.
                    auto ps = phase.Sample_p(-w, {r(), r()});
                    if (!ps || ps->pdf == 0 || ps->wi.z == 0) continue;
                    beta *= slab_.albedo * (ps->p / ps->pdf);
                    w = ps->wi;
                    z = zp;
                    // The phase sample itself may leave through a non-specular exit.
                    if (((z < exitZ && w.z > 0) || (z > exitZ && w.z < 0)) && !exit.IsSpecular()) {
                        SampledSpectrum fExit = exit.f(-w, wi, mode);
                        if (!fExit.IsBlack()) {
                            // MIS against the wis strategy: its density for this direction, i.e.
                            // sampled from wi's side (pbrt-v4 uses exit.PDF(-w, wi), a density
                            // over wi, and f then overestimates a rough coat by ~8 %).
                            float exitPdf = exit.PDF(wi, -w, !mode, ReflTrans::Transmission);
                            f += beta * fExit * (Tr(zp - exitZ, ps->wi) * PowerHeuristic(1, ps->pdf, 1, exitPdf));
                        }
                    }
                    continue;
                }
                z = std::clamp(zp, 0.f, thickness);
            }
            if (z == exitZ) {
                // Reflection back into the slab at the exit interface.
                auto bs = exit.Sample_f(-w, r(), {r(), r()}, mode, ReflTrans::Reflection);
                if (!Usable(bs)) break;
                beta *= bs->f * (AbsCosTheta(bs->wi) / bs->pdf);
                w = bs->wi;
            } else {
                // At the other interface: NEE along the presampled wis, then a BSDF sample
                // (which may also reach wi through the exit: its MIS-weighted share).
                if (!nonExit.IsSpecular()) {
                    float wt = 1;
                    if (!exit.IsSpecular()) wt = PowerHeuristic(1, wis->pdf, 1, nonExit.PDF(-w, -wis->wi, mode));
                    f += beta * nonExit.f(-w, -wis->wi, mode) *
                         (AbsCosTheta(wis->wi) * wt * Tr(thickness, wis->wi) / wis->pdf) * wis->f;
                }
                auto bs = nonExit.Sample_f(-w, r(), {r(), r()}, mode, ReflTrans::Reflection);
                if (!Usable(bs)) break;
                beta *= bs->f * (AbsCosTheta(bs->wi) / bs->pdf);
                w = bs->wi;
                if (!exit.IsSpecular()) {
                    SampledSpectrum fExit = exit.f(-w, wi, mode);
                    if (!fExit.IsBlack()) {
                        float wt = 1;
                        if (!nonExit.IsSpecular()) {
                            // The wis strategy's density for w (see above).
                            float exitPdf = exit.PDF(wi, -w, !mode, ReflTrans::Transmission);
                            wt = PowerHeuristic(1, bs->pdf, 1, exitPdf);
                        }
                        f += beta * fExit * (Tr(thickness, bs->wi) * wt);
                    }
                }
            }
        }
    }
    return f / float(n);
}

std::optional<BSDFSample> LayeredBxDF::Sample(const Vector3f &woIn, float uc, const Point2f &u, TransportMode mode,
                                              ReflTrans lobes) const {
    // A random walk may end on either side: sampling is only defined for both lobes.
    if (lobes != ReflTrans::All) return std::nullopt;
    Vector3f wo = woIn;
    bool flipWi = false;
    if (twoSided_ && wo.z < 0) {
        wo = -wo;
        flipWi = true;
    }
    const bool enteredTop = twoSided_ || wo.z > 0;
    const Interface top{top_, false}, bottom{bottom_, true};
    auto bs = (enteredTop ? top : bottom).Sample_f(wo, uc, u, mode);
    if (!Usable(bs)) return std::nullopt;
    if (!bs->transmission) {
        // Reflected by the entrance: an ordinary sample of that interface.
        if (flipWi) bs->wi = -bs->wi;
        bs->pdfIsProportional = true;
        return bs;
    }
    Vector3f w = bs->wi;
    bool specularPath = bs->specular;
    Walk r(Hash(wo), Hash(uc, u));
    SampledSpectrum f = bs->f * AbsCosTheta(bs->wi);
    float pdf = bs->pdf;
    const float thickness = slab_.thickness;
    float z = enteredTop ? thickness : 0;
    const HGPhaseFunction phase(slab_.g);
    const bool scatters = !slab_.albedo.IsBlack();

    for (int depth = 0; depth < slab_.maxDepth; ++depth) {
        float rrBeta = f.MaxComponent() / pdf;
        if (depth > 3 && rrBeta < 0.25f) {
            float q = std::max(0.f, 1 - rrBeta);
            if (r() < q) return std::nullopt;
            pdf *= 1 - q;
        }
        if (w.z == 0) return std::nullopt;
        if (scatters) {
            float dz = SampleExponential(r(), 1 / AbsCosTheta(w));
            float zp = w.z > 0 ? z + dz : z - dz;
            if (zp == z) return std::nullopt;
            if (0 < zp && zp < thickness) {
                auto ps = phase.Sample_p(-w, {r(), r()});
                if (!ps || ps->pdf == 0 || ps->wi.z == 0) return std::nullopt;
                f *= slab_.albedo * ps->p;
                pdf *= ps->pdf;
                specularPath = false;
                w = ps->wi;
                z = zp;
                continue;
            }
            z = std::clamp(zp, 0.f, thickness);
        } else {
            z = (z == thickness) ? 0 : thickness;
            f *= Tr(thickness, w);
        }
        const Interface &at = z == 0 ? bottom : top;
        auto is = at.Sample_f(-w, r(), {r(), r()}, mode);
        if (!Usable(is)) return std::nullopt;
        f *= is->f;
        pdf *= is->pdf;
        specularPath &= is->specular;
        w = is->wi;
        if (is->transmission) {
            BSDFSample out;
            out.f = f;
            out.wi = flipWi ? -w : w;
            out.pdf = pdf;
            out.specular = specularPath;
            out.transmission = !SameHemisphere(wo, w);
            out.pdfIsProportional = true;
            return out;
        }
        f *= AbsCosTheta(is->wi);
    }
    return std::nullopt;
}

float LayeredBxDF::Pdf(const Vector3f &woIn, const Vector3f &wiIn, TransportMode mode, ReflTrans lobes) const {
    if (lobes != ReflTrans::All) return 0;
    Vector3f wo = woIn, wi = wiIn;
    if (twoSided_ && wo.z < 0) {
        wo = -wo;
        wi = -wi;
    }
    Walk r(Hash(wi), Hash(wo));
    const bool enteredTop = twoSided_ || wo.z > 0;
    const Interface top{top_, false}, bottom{bottom_, true};
    const int n = slab_.nSamples;
    float pdfSum = 0;
    // The entrance's own reflection, with the probability Sample_f gives it (pbrt-v4 restricts
    // this to the reflection lobe, which renormalises it to 1 and makes the estimate integrate to
    // about 2 for a rough coat; MIS then over-trusts BSDF samples).
    if (SameHemisphere(wo, wi)) pdfSum += float(n) * (enteredTop ? top : bottom).PDF(wo, wi, mode, ReflTrans::All);
    for (int s = 0; s < n; ++s) {
        if (SameHemisphere(wo, wi)) {
            // Transmission, reflection at the far interface, transmission (TRT).
            const Interface rI = enteredTop ? bottom : top, tI = enteredTop ? top : bottom;
            auto wos = tI.Sample_f(wo, r(), {r(), r()}, mode, ReflTrans::Transmission);
            auto wis = tI.Sample_f(wi, r(), {r(), r()}, !mode, ReflTrans::Transmission);
            if (!(wos && !wos->f.IsBlack() && wos->pdf > 0 && wis && !wis->f.IsBlack() && wis->pdf > 0)) continue;
            if (tI.IsSpecular()) {
                pdfSum += rI.PDF(-wos->wi, -wis->wi, mode);
            } else {
                auto rs = rI.Sample_f(-wos->wi, r(), {r(), r()}, mode);
                if (!(rs && !rs->f.IsBlack() && rs->pdf > 0)) continue;
                if (rI.IsSpecular()) {
                    pdfSum += tI.PDF(-rs->wi, wi, mode);
                } else {
                    float rPdf = rI.PDF(-wos->wi, -wis->wi, mode);
                    pdfSum += PowerHeuristic(1, wis->pdf, 1, rPdf) * rPdf;
                    float tPdf = tI.PDF(-rs->wi, wi, mode);
                    pdfSum += PowerHeuristic(1, rs->pdf, 1, tPdf) * tPdf;
                }
            }
        } else {
            // Through both interfaces (TT).
            const Interface toI = enteredTop ? top : bottom, tiI = enteredTop ? bottom : top;
            auto wos = toI.Sample_f(wo, r(), {r(), r()}, mode);
            if (!Usable(wos) || !wos->transmission) continue;
            auto wis = tiI.Sample_f(wi, r(), {r(), r()}, !mode);
            if (!Usable(wis) || !wis->transmission) continue;
            if (toI.IsSpecular()) pdfSum += tiI.PDF(-wos->wi, wi, mode);
            else if (tiI.IsSpecular()) pdfSum += toI.PDF(wo, -wis->wi, mode);
            else pdfSum += (toI.PDF(wo, -wis->wi, mode) + tiI.PDF(-wos->wi, wi, mode)) / 2;
        }
    }
    // Some uniform density keeps MIS unbiased where the estimate misses a lobe.
    return Lerp(0.9f, Inv4Pi, pdfSum / float(n));
}

std::string LayeredBxDF::ToString() const {
    std::ostringstream s;
    s << "LayeredBxDF top=[" << top_->ToString() << "] bottom=[" << bottom_->ToString()
      << "] thickness=" << slab_.thickness << " albedo=[" << slab_.albedo[0] << " " << slab_.albedo[1] << " "
      << slab_.albedo[2] << "] g=" << slab_.g << " maxdepth=" << slab_.maxDepth << " nsamples=" << slab_.nSamples;
    return s.str();
}

}  // namespace bendrt
