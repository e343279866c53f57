#include "renderer/integrators/path_integrator.h"

#include "core/sampling.h"
#include "renderer/integrators/surface_vertex.h"

namespace bendrt {

namespace {

SampledSpectrum SampleLd(const RenderScene &scene, const SurfaceInteraction &si, const BSDF &bsdf,
                         const SampledWavelengths &lambda, Sampler &sampler, RayCounter &counter) {
    LightSampleContext ctx{si.p, si.n, si.ns, lambda, true};
    // Sample dimensions are drawn in pairs (one Sobol' index computation per pair):
    // (light choice, point choice on the light) and the 2D position on the light.
    Point2f uChoice = sampler.Get2D();
    Point2f uLight = sampler.Get2D();
    std::optional<SampledLight> sampled = scene.SampleLight(ctx, uChoice.x);
    if (!sampled || sampled->p == 0) return SampledSpectrum(0.f);
    const Light *light = sampled->light;
    float pmf = sampled->p;
    auto ls = light->SampleLi(ctx, uLight, uChoice.y);
    if (!ls || ls->L.IsBlack() || ls->pdf == 0) return SampledSpectrum(0.f);
    SampledSpectrum f = bsdf.f(si.wo, ls->wi) * AbsDot(ls->wi, bsdf.ShadingFrame().z);
    if (f.IsBlack()) return SampledSpectrum(0.f);
    Ray shadow = ls->nLight == Normal3f() ? si.Timed(Ray(OffsetRayOrigin(si.p, si.n, ls->wi), ls->pLight - si.p))
                                          : si.SpawnRayTo(ls->pLight, ls->nLight);
    ++counter.shadow;
    if (scene.Occluded(shadow, 1 - 1e-4f)) return SampledSpectrum(0.f);
    float p_l = pmf * ls->pdf;
    if (light->IsDelta()) return ls->L * f / p_l;
    float p_b = bsdf.PDF(si.wo, ls->wi);
    float w_l = PowerHeuristic(1, p_l, 1, p_b);
    return ls->L * f * (w_l / p_l);
}

}  // namespace

SampledSpectrum PathLi(const RenderScene &scene, Ray ray, SampledWavelengths &lambda, Sampler &sampler,
                       ScratchBuffer &scratch, RayCounter &counter, const RayDifferentials *differentials) {
    SampledSpectrum L(0.f), beta(1.f);
    int depth = 0, skips = 0;
    bool specularBounce = false, anyNonSpecularBounces = false;
    const bool regularize = scene.Integrator().regularize;
    float p_b = 1, etaScale = 1;
    LightSampleContext prevCtx;
    const int maxDepth = scene.Integrator().maxDepth;

    while (true) {
        ++counter.closest;
        auto si = scene.Intersect(ray);
        if (!si) {
            for (const Light *light : scene.InfiniteLights()) {
                SampledSpectrum Le = light->Le(ray, lambda);
                if (Le.IsBlack()) continue;
                if (depth == 0 || specularBounce) {
                    L += beta * Le;
                } else {
                    float p_l = scene.LightPMF(prevCtx, light) * light->PDF_Li(prevCtx, Normalize(ray.d), Point3f(), Normal3f());
                    L += beta * Le * PowerHeuristic(1, p_b, 1, p_l);
                }
            }
            break;
        }
        if (si->areaLight) {
            SampledSpectrum Le = si->areaLight->L(si->p, si->n, si->wo, lambda);
            if (!Le.IsBlack()) {
                if (depth == 0 || specularBounce) {
                    L += beta * Le;
                } else {
                    float p_l = scene.LightPMF(prevCtx, si->areaLight) *
                                si->areaLight->PDF_Li(prevCtx, Normalize(ray.d), si->p, si->n);
                    L += beta * Le * PowerHeuristic(1, p_b, 1, p_l);
                }
            }
        }
        MaterialEvalContext mctx;
        const BxDF *bxdf = SurfaceBxDF(scene, *si, lambda, sampler.SamplesPerPixel(), differentials, scratch, &mctx,
                                       regularize && anyNonSpecularBounces);
        if (!bxdf) {
            // "interface" material: continue straight through without a vertex.
            if (++skips > 256) break;
            ray = si->SpawnRay(ray.d);
            continue;
        }
        if (depth++ == maxDepth) break;
        BSDF bsdf(mctx.shading, bxdf);
        if (!bsdf.IsSpecular()) L += beta * SampleLd(scene, *si, bsdf, lambda, sampler, counter);

        Point2f uLobeAndRoulette = sampler.Get2D();
        Point2f u = sampler.Get2D();
        auto bs = bsdf.Sample_f(si->wo, uLobeAndRoulette.x, u);
        if (!bs) break;
        beta *= bs->f * (AbsDot(bs->wi, bsdf.ShadingFrame().z) / bs->pdf);
        // A layered BSDF's sample pdf is a path product: MIS needs the density itself.
        p_b = bs->pdfIsProportional ? bsdf.PDF(si->wo, bs->wi) : bs->pdf;
        specularBounce = bs->specular;
        anyNonSpecularBounces |= !bs->specular;
        if (bs->transmission) etaScale *= Sqr(bs->eta);
        prevCtx = LightSampleContext{si->p, si->n, si->ns, lambda, true};
        ray = si->SpawnRay(bs->wi);

        SampledSpectrum rrBeta = beta * etaScale;
        if (rrBeta.MaxComponent() < 1 && depth > 1) {
            float q = std::max(0.f, 1 - rrBeta.MaxComponent());
            if (uLobeAndRoulette.y < q) break;
            beta /= 1 - q;
        }
        if (beta.IsBlack()) break;
    }
    return L;
}

}  // namespace bendrt
