#include "renderer/integrators/volpath_integrator.h"

#include "renderer/integrators/surface_vertex.h"
#include "materials/bssrdf/tabulated_bssrdf.h"
#include "renderer/media/medium.h"

namespace bendrt {

namespace {

constexpr float kShadowEpsilon = 1e-4f;

// Which channel samples free-flight distances (the "hero") and what the ratios are averaged
// over. Spectral paths: wavelength 0, over all four (their rotation makes every one equally
// likely to be the hero, which is what makes the average an unbiased one-sample MIS). The RGB
// basis has no such symmetry, so the hero is a colour channel drawn per path and the average is
// over R, G and B.
struct Channels {
    int hero = 0;
    bool rgb = false;
    float Average(const SampledSpectrum &s) const { return rgb ? (s[0] + s[1] + s[2]) / 3 : s.Average(); }
};

float RayT(const SurfaceInteraction &si, const Ray &ray) { return Length(si.p - ray.o) / Length(ray.d); }

// The light sample's transmittance along the shadow ray `r` (t in [0, 1 - eps] reaches the
// light) by ratio tracking, with the ratios r_l, r_u it accumulates; zero when a surface that is
// not an interface blocks it.
SampledSpectrum ShadowTransmittance(const RenderScene &scene, Ray r, const Point3f &pLight, const Normal3f &nLight,
                                    const SampledWavelengths &lambda, const Channels &ch, RayCounter &counter,
                                    SampledSpectrum *r_l, SampledSpectrum *r_u) {
    SampledSpectrum T_ray(1.f);
    *r_l = *r_u = SampledSpectrum(1.f);
    if (!scene.ShadowsCrossInterfaces()) {
        ++counter.shadow;
        return scene.Occluded(r, 1 - kShadowEpsilon) ? SampledSpectrum(0.f) : T_ray;
    }
    RNG rng(Hash(r.o), Hash(r.d));
    const int h = ch.hero;
    for (int crossings = 0; crossings < 256; ++crossings) {
        ++counter.shadow;
        auto hit = scene.Intersect(r, 1 - kShadowEpsilon);
        if (hit && hit->material && !hit->material->IsInterface()) return SampledSpectrum(0.f);
        if (r.medium) {
            const float tEnd = hit ? RayT(*hit, r) : 1 - kShadowEpsilon;
            SampledSpectrum T_maj = SampleT_maj(r, tEnd, rng.Uniform(), rng, lambda, h,
                                                [&](const Point3f &, const MediumProperties &mp,
                                                    const SampledSpectrum &sigma_maj, const SampledSpectrum &T_m) {
                const SampledSpectrum sigma_n = ClampZero(sigma_maj - mp.sigma_a - mp.sigma_s);
                const float pdf = T_m[h] * sigma_maj[h];
                T_ray *= T_m * sigma_n / pdf;
                *r_l *= T_m * sigma_maj / pdf;
                *r_u *= T_m * sigma_n / pdf;
                // Russian roulette on low transmittance (pbrt-v4).
                const SampledSpectrum Tr = T_ray / ch.Average(*r_l + *r_u);
                if (Tr.MaxComponent() < 0.05f) {
                    if (rng.Uniform() < 0.75f) T_ray = SampledSpectrum(0.f);
                    else T_ray /= 0.25f;
                }
                return !T_ray.IsBlack();
            });
            if (T_maj[h] == 0) return SampledSpectrum(0.f);
            T_ray *= T_maj / T_maj[h];
            *r_l *= T_maj / T_maj[h];
            *r_u *= T_maj / T_maj[h];
        }
        if (T_ray.IsBlack() || !T_ray.IsFinite()) return SampledSpectrum(0.f);
        if (!hit) return T_ray;
        r = nLight == Normal3f() ? hit->Timed(Ray(OffsetRayOrigin(hit->p, hit->n, r.d), pLight - hit->p, hit->GetMedium(r.d)))
                                 : hit->SpawnRayTo(pLight, nLight);
    }
    return SampledSpectrum(0.f);
}

// Next-event estimation from a surface (bsdf) or a medium point (phase), with the path's
// throughput beta and its unidirectional ratio r_p: balance-heuristic MIS through the ratios.
struct Vertex {
    Point3f p;
    Normal3f n, ns;                         // zero in a medium
    const SurfaceInteraction *si = nullptr;  // the surface, or nullptr in a medium
    const BSDF *bsdf = nullptr;
    const HGPhaseFunction *phase = nullptr;
    const Medium *medium = nullptr;          // in a medium: the one it is in
    Vector3f wo;
    float time = 0;
};

SampledSpectrum SampleLd(const RenderScene &scene, const Vertex &v, const SampledWavelengths &lambda, Sampler &sampler,
                         const SampledSpectrum &beta, const SampledSpectrum &r_p, const Channels &ch,
                         RayCounter &counter) {
    LightSampleContext ctx{v.p, v.n, v.ns, lambda, true};
    Point2f uChoice = sampler.Get2D();
    Point2f uLight = sampler.Get2D();
    std::optional<SampledLight> sampled = scene.SampleLight(ctx, uChoice.x);
    if (!sampled || sampled->p == 0) return SampledSpectrum(0.f);
    const Light *light = sampled->light;
    auto ls = light->SampleLi(ctx, uLight, uChoice.y);
    if (!ls || ls->L.IsBlack() || ls->pdf == 0) return SampledSpectrum(0.f);
    const float p_l = sampled->p * ls->pdf;
    SampledSpectrum f_hat;
    float scatterPdf;
    if (v.bsdf) {
        f_hat = v.bsdf->f(v.wo, ls->wi) * AbsDot(ls->wi, v.bsdf->ShadingFrame().z);
        scatterPdf = v.bsdf->PDF(v.wo, ls->wi);
    } else {
        f_hat = SampledSpectrum(v.phase->p(v.wo, ls->wi));
        scatterPdf = v.phase->PDF(v.wo, ls->wi);
    }
    if (f_hat.IsBlack()) return SampledSpectrum(0.f);
    Ray shadow;
    if (v.si) {
        shadow = ls->nLight == Normal3f() ? v.si->Timed(Ray(OffsetRayOrigin(v.p, v.n, ls->wi), ls->pLight - v.p, v.si->GetMedium(ls->wi)))
                                          : v.si->SpawnRayTo(ls->pLight, ls->nLight);
    } else {
        const Point3f target = ls->nLight == Normal3f() ? ls->pLight : OffsetRayOrigin(ls->pLight, ls->nLight, v.p - ls->pLight);
        shadow = Ray(v.p, target - v.p, v.medium);
        shadow.time = v.time;
    }
    SampledSpectrum r_l, r_u;
    const SampledSpectrum T_ray = ShadowTransmittance(scene, shadow, ls->pLight, ls->nLight, lambda, ch, counter, &r_l, &r_u);
    if (T_ray.IsBlack()) return SampledSpectrum(0.f);
    r_l *= r_p * p_l;
    r_u *= r_p * scatterPdf;
    if (light->IsDelta()) return beta * f_hat * T_ray * ls->L / ch.Average(r_l);
    return beta * f_hat * T_ray * ls->L / ch.Average(r_l + r_u);
}

// pbrt-v4's subsurface step, after a transmission into a material with a BSSRDF: a probe segment
// through the surface, one of its hits on the same material chosen uniformly (a reservoir), the
// BSSRDF's spatial factor divided by the hero channel's density (the other channels' densities
// go into r_u), then next-event estimation and a new direction at the exit through the
// normalised-Fresnel lobe. False where the path ends.
struct PathState {
    SampledSpectrum *L, *beta, *r_u, *r_l;
    Ray *ray;
    LightSampleContext *prevCtx;
    bool *specularBounce;
};
bool SubsurfaceStep(const RenderScene &scene, const SurfaceInteraction &entry, const TabulatedBSSRDF &bssrdf,
                    const SampledWavelengths &lambda, Sampler &sampler, const Channels &ch, RayCounter &counter,
                    const PathState &s) {
    const int h = ch.hero;
    const float uc = sampler.Get1D();
    const Point2f up = sampler.Get2D();
    const std::optional<BSSRDFProbeSegment> seg = bssrdf.SampleSp(uc, up, h);
    if (!seg) return false;
    RNG rng(MixBits(uint64_t(sampler.Get1D() * 0x1p32f)));
    std::optional<SurfaceInteraction> chosen;
    int count = 0;
    Ray probe(seg->p0, seg->p1 - seg->p0);
    probe.time = entry.time;
    for (int crossings = 0; crossings < 64; ++crossings) {
        ++counter.closest;
        auto hit = scene.Intersect(probe, 1);
        if (!hit) break;
        if (hit->material == entry.material && rng.Uniform() * float(++count) < 1) chosen = *hit;
        const Point3f o = OffsetRayOrigin(hit->p, hit->n, seg->p1 - hit->p);
        probe = hit->Timed(Ray(o, seg->p1 - o));
    }
    if (!chosen) return false;
    const SampledSpectrum Sp = bssrdf.Sp(chosen->p), pdf = bssrdf.PdfSp(chosen->p, chosen->n);
    const float p = pdf[h] / float(count);
    if (Sp.IsBlack() || !(p > 0)) return false;
    *s.beta *= Sp / p;
    *s.r_u *= pdf / pdf[h];

    SurfaceInteraction pi = *chosen;
    pi.wo = pi.ns;
    const NormalizedFresnelBxDF exitLobe(bssrdf.Eta());
    const BSDF Sw(Frame::FromNormalTangent(pi.ns, pi.dpdu), &exitLobe);
    *s.prevCtx = LightSampleContext{pi.p, pi.n, pi.ns, lambda, true};
    *s.L += SampleLd(scene, Vertex{pi.p, pi.n, pi.ns, &pi, &Sw, nullptr, nullptr, pi.wo, pi.time}, lambda, sampler, *s.beta,
                     *s.r_u, ch, counter);
    const Point2f uLobe = sampler.Get2D(), u = sampler.Get2D();
    const auto bs = Sw.Sample_f(pi.wo, uLobe.x, u);
    if (!bs) return false;
    *s.beta *= bs->f * (AbsDot(bs->wi, pi.ns) / bs->pdf);
    *s.r_l = *s.r_u / bs->pdf;
    *s.specularBounce = false;
    *s.ray = pi.SpawnRay(bs->wi);
    return !s.beta->IsBlack();
}

}  // namespace

SampledSpectrum VolPathLi(const RenderScene &scene, Ray ray, SampledWavelengths &lambda, Sampler &sampler,
                          ScratchBuffer &scratch, RayCounter &counter, const RayDifferentials *differentials) {
    SampledSpectrum L(0.f), beta(1.f), r_u(1.f), r_l(1.f);
    bool specularBounce = false, anyNonSpecularBounces = false;
    const bool regularize = scene.Integrator().regularize;
    int depth = 0, skips = 0;
    float etaScale = 1;
    LightSampleContext prevCtx;
    const int maxDepth = scene.Integrator().maxDepth;
    Channels ch;
    if (lambda.IsRGB()) {
        ch.rgb = true;
        ch.hero = std::min(2, int(sampler.Get1D() * 3));
    }
    const int h = ch.hero;

    while (true) {
        ++counter.closest;
        auto si = scene.Intersect(ray);
        if (ray.medium) {
            // Delta tracking to the next real collision (absorption, scattering) or the surface.
            bool scattered = false, terminated = false;
            const float tMax = si ? RayT(*si, ray) : Infinity;
            const uint64_t hash0 = Hash(sampler.Get1D()), hash1 = Hash(sampler.Get1D());
            RNG rng(hash0, hash1);
            const Vector3f wo = -Normalize(ray.d);
            SampledSpectrum T_maj = SampleT_maj(ray, tMax, sampler.Get1D(), rng, lambda, h,
                                                [&](const Point3f &p, const MediumProperties &mp,
                                                    const SampledSpectrum &sigma_maj, const SampledSpectrum &T_m) {
                if (beta.IsBlack()) {
                    terminated = true;
                    return false;
                }
                if (depth < maxDepth && !mp.Le.IsBlack()) {
                    const float pdf = sigma_maj[h] * T_m[h];
                    const SampledSpectrum betap = beta * T_m / pdf;
                    const SampledSpectrum r_e = r_u * sigma_maj * T_m / pdf;
                    if (!r_e.IsBlack()) L += betap * mp.sigma_a * mp.Le / ch.Average(r_e);
                }
                const float pAbsorb = mp.sigma_a[h] / sigma_maj[h], pScatter = mp.sigma_s[h] / sigma_maj[h];
                const float pNull = std::max(0.f, 1 - pAbsorb - pScatter);
                const float up = rng.Uniform() * (pAbsorb + pScatter + pNull);
                if (up < pAbsorb) {
                    terminated = true;
                    return false;
                }
                if (up < pAbsorb + pScatter) {
                    if (depth++ >= maxDepth) {
                        terminated = true;
                        return false;
                    }
                    const float pdf = T_m[h] * mp.sigma_s[h];
                    beta *= T_m * mp.sigma_s / pdf;
                    r_u *= T_m * mp.sigma_s / pdf;
                    if (!beta.IsBlack() && !r_u.IsBlack()) {
                        Vertex v{p, Normal3f(), Normal3f(), nullptr, nullptr, mp.phase, ray.medium, wo, ray.time};
                        L += SampleLd(scene, v, lambda, sampler, beta, r_u, ch, counter);
                        auto ps = mp.phase->Sample_p(wo, sampler.Get2D());
                        if (!ps || ps->pdf == 0) {
                            terminated = true;
                        } else {
                            beta *= ps->p / ps->pdf;
                            r_l = r_u / ps->pdf;
                            prevCtx = LightSampleContext{p, Normal3f(), Normal3f(), lambda, true};
                            scattered = true;
                            anyNonSpecularBounces = true;
                            const float time = ray.time;
                            ray = Ray(p, ps->wi, ray.medium);
                            ray.time = time;
                            specularBounce = false;
                        }
                    }
                    return false;
                }
                // A null collision: continue, re-weighted.
                const SampledSpectrum sigma_n = ClampZero(sigma_maj - mp.sigma_a - mp.sigma_s);
                const float pdf = T_m[h] * sigma_n[h];
                if (pdf == 0) {
                    beta = SampledSpectrum(0.f);
                    return false;
                }
                beta *= T_m * sigma_n / pdf;
                r_u *= T_m * sigma_n / pdf;
                r_l *= T_m * sigma_maj / pdf;
                return !beta.IsBlack() && !r_u.IsBlack();
            });
            if (terminated || beta.IsBlack() || r_u.IsBlack() || !beta.IsFinite()) return L;
            if (scattered) continue;
            if (T_maj[h] == 0) return L;
            beta *= T_maj / T_maj[h];
            r_u *= T_maj / T_maj[h];
            r_l *= T_maj / T_maj[h];
        }

        if (!si) {
            for (const Light *light : scene.InfiniteLights()) {
                SampledSpectrum Le = light->Le(ray, lambda);
                if (Le.IsBlack()) continue;
                if (depth == 0 || specularBounce) {
                    L += beta * Le / ch.Average(r_u);
                } else {
                    const float p_l = scene.LightPMF(prevCtx, light) *
                                      light->PDF_Li(prevCtx, Normalize(ray.d), Point3f(), Normal3f());
                    L += beta * Le / ch.Average(r_u + r_l * p_l);
                }
            }
            break;
        }
        if (si->areaLight) {
            SampledSpectrum Le = si->areaLight->L(si->p, si->n, si->wo, lambda);
            if (!Le.IsBlack()) {
                if (depth == 0 || specularBounce) {
                    L += beta * Le / ch.Average(r_u);
                } else {
                    const float p_l = scene.LightPMF(prevCtx, si->areaLight) *
                                      si->areaLight->PDF_Li(prevCtx, Normalize(ray.d), si->p, si->n);
                    L += beta * Le / ch.Average(r_u + r_l * p_l);
                }
            }
        }
        MaterialEvalContext mctx;
        const BxDF *bxdf = SurfaceBxDF(scene, *si, lambda, sampler.SamplesPerPixel(), differentials, scratch, &mctx,
                                       regularize && anyNonSpecularBounces);
        if (!bxdf) {
            // An interface: on through it, into the medium on its other side.
            if (++skips > 256) break;
            ray = si->SpawnRay(ray.d);
            continue;
        }
        if (depth++ >= maxDepth) break;
        BSDF bsdf(mctx.shading, bxdf);
        if (!bsdf.IsSpecular()) {
            Vertex v{si->p, si->n, si->ns, &*si, &bsdf, nullptr, nullptr, si->wo, si->time};
            L += SampleLd(scene, v, lambda, sampler, beta, r_u, ch, counter);
        }
        prevCtx = LightSampleContext{si->p, si->n, si->ns, lambda, true};

        Point2f uLobeAndRoulette = sampler.Get2D();
        Point2f u = sampler.Get2D();
        auto bs = bsdf.Sample_f(si->wo, uLobeAndRoulette.x, u);
        if (!bs) break;
        beta *= bs->f * (AbsDot(bs->wi, bsdf.ShadingFrame().z) / bs->pdf);
        // A layered BSDF's sample pdf is a path product: MIS needs the density itself.
        r_l = r_u / (bs->pdfIsProportional ? bsdf.PDF(si->wo, bs->wi) : bs->pdf);
        specularBounce = bs->specular;
        anyNonSpecularBounces |= !bs->specular;
        if (bs->transmission) etaScale *= Sqr(bs->eta);
        ray = si->SpawnRay(bs->wi);
        if (beta.IsBlack()) break;
        if (bs->transmission && si->material)
            if (const TabulatedBSSRDF *bssrdf = si->material->GetBSSRDF(mctx, scratch)) {
                if (!SubsurfaceStep(scene, *si, *bssrdf, lambda, sampler, ch, counter,
                                    PathState{&L, &beta, &r_u, &r_l, &ray, &prevCtx, &specularBounce}))
                    break;
                anyNonSpecularBounces = true;
            }

        const SampledSpectrum rrBeta = beta * etaScale / ch.Average(r_u);
        if (rrBeta.MaxComponent() < 1 && depth > 1) {
            const float q = std::max(0.f, 1 - rrBeta.MaxComponent());
            if (uLobeAndRoulette.y < q) break;
            beta /= 1 - q;
        }
    }
    return L;
}

}  // namespace bendrt
