#include "renderer/integrators/surface_vertex.h"

#include "renderer/shapes/interaction.h"

namespace bendrt {

const BxDF *SurfaceBxDF(const RenderScene &scene, const SurfaceInteraction &si, SampledWavelengths &lambda, int spp,
                        const RayDifferentials *&differentials, ScratchBuffer &scratch, MaterialEvalContext *ctx,
                        bool regularize) {
    *ctx = MaterialContextAt(si, si.ns);
    ctx->lambda = lambda;
    ctx->regularize = regularize;
    if (scene.ReadsPixelFootprints()) {  // else the footprint stays 0: nothing reads it
        Vector3f dpdx, dpdy;
        bool exact = false;
        if (differentials) {
            const Vector3f n(si.n);
            const float d = Dot(n, si.p);
            const float tx = (d - Dot(n, differentials->ox)) / Dot(n, differentials->dx),
                        ty = (d - Dot(n, differentials->oy)) / Dot(n, differentials->dy);
            dpdx = differentials->ox + differentials->dx * tx - si.p;
            dpdy = differentials->oy + differentials->dy * ty - si.p;
            exact = IsFinite(dpdx) && IsFinite(dpdy);
        }
        if (!exact) scene.GetCamera().Approximate_dp_dxy(si.p, si.n, spp, &dpdx, &dpdy);
        SetPixelFootprint(*ctx, dpdx, dpdy);
    }
    differentials = nullptr;
    if (!si.material) return nullptr;
    const BxDF *bxdf = si.material->GetBxDF(*ctx, scratch);
    lambda = ctx->lambda;
    return bxdf;
}

}  // namespace bendrt
