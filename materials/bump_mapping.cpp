#include "materials/bump_mapping.h"

#include "materials/textures/image.h"
#include "core/error.h"
#include "core/file_path.h"

namespace bendrt {

namespace {

// The shading frame whose normal is Cross(dpdu, dpdv) turned to the geometric normal's side.
Frame FrameFromTangents(const Vector3f &dpdu, const Vector3f &dpdv, const Normal3f &n, const Frame &fallback) {
    Vector3f ns = Cross(dpdu, dpdv);
    if (!(LengthSquared(ns) > 0) || !IsFinite(ns)) return fallback;
    ns = FaceForward(Normalize(ns), n);
    return Frame::FromNormalTangent(ns, dpdu);
}

class BumpMappedMaterial final : public Material {
  public:
    BumpMappedMaterial(std::shared_ptr<Material> m, std::shared_ptr<const Texture> displacement,
                       std::shared_ptr<const Image> normalMap, std::string normalMapName)
        : m_(std::move(m)), displacement_(std::move(displacement)), normalMap_(std::move(normalMap)),
          normalMapName_(std::move(normalMapName)) {}
    const BxDF *GetBxDF(MaterialEvalContext &ctx, ScratchBuffer &scratch) const override {
        if (normalMap_) {
            // pbrt-v4: v runs up the image, lookups repeat.
            const Point2f uv = ctx.tex.uv;
            RGB texel = normalMap_->Bilerp(uv.x * normalMap_->Width(), (1 - uv.y) * normalMap_->Height(),
                                           WrapMode::Repeat);
            ctx.shading = NormalMappedFrame(texel, ctx);
        } else {
            ctx.shading = BumpedFrame(*displacement_, ctx);
        }
        return m_->GetBxDF(ctx, scratch);
    }
    std::string ToString() const override {
        return m_->ToString() + (normalMap_ ? " normalmap=\"" + normalMapName_ + "\""
                                            : " displacement=" + displacement_->ToString());
    }
    const Texture *MeasuredTexture() const override { return m_->MeasuredTexture(); }
    const TabulatedBSSRDF *GetBSSRDF(const MaterialEvalContext &ctx, ScratchBuffer &scratch) const override {
        return m_->GetBSSRDF(ctx, scratch);
    }

  private:
    std::shared_ptr<Material> m_;
    std::shared_ptr<const Texture> displacement_;
    std::shared_ptr<const Image> normalMap_;
    std::string normalMapName_;
};

}  // namespace

Frame BumpedFrame(const Texture &displacement, const MaterialEvalContext &ctx) {
    const SurfaceDifferentials &g = ctx.geometry;
    const Vector3f n = ctx.shading.z;
    // The surface's tangents in the shading frame's tangent plane (keeping their lengths: the
    // displacement is in render-space units per unit of u and v).
    const Vector3f dpdu = g.dpdu - n * Dot(g.dpdu, n), dpdv = g.dpdv - n * Dot(g.dpdv, n);
    // pbrt-v4's step: half the footprint in u (v), or 0.0005 where there is none.
    float du = 0.5f * (std::abs(ctx.tex.dudx) + std::abs(ctx.tex.dudy)),
          dv = 0.5f * (std::abs(ctx.tex.dvdx) + std::abs(ctx.tex.dvdy));
    if (du == 0) du = 0.0005f;
    if (dv == 0) dv = 0.0005f;
    TextureEvalContext shifted = ctx.tex;
    shifted.p = ctx.tex.p + dpdu * du;
    shifted.uv = Point2f(ctx.tex.uv.x + du, ctx.tex.uv.y);
    const float uDisplace = displacement.EvaluateFloat(shifted);
    shifted.p = ctx.tex.p + dpdv * dv;
    shifted.uv = Point2f(ctx.tex.uv.x, ctx.tex.uv.y + dv);
    const float vDisplace = displacement.EvaluateFloat(shifted);
    const float displace = displacement.EvaluateFloat(ctx.tex);
    const Vector3f bumpedDpdu = dpdu + n * ((uDisplace - displace) / du) + g.dndu * displace;
    const Vector3f bumpedDpdv = dpdv + n * ((vDisplace - displace) / dv) + g.dndv * displace;
    return FrameFromTangents(bumpedDpdu, bumpedDpdv, g.n, ctx.shading);
}

Frame NormalMappedFrame(const RGB &texel, const MaterialEvalContext &ctx) {
    Vector3f local(2 * texel.r - 1, 2 * texel.g - 1, 2 * texel.b - 1);
    if (!(LengthSquared(local) > 0)) return ctx.shading;
    Vector3f ns = ctx.shading.FromLocal(Normalize(local));
    Vector3f dpdu = GramSchmidt(ctx.shading.x, ns);
    if (!(LengthSquared(dpdu) > 1e-12f)) return ctx.shading;
    Vector3f dpdv = Cross(ns, Normalize(dpdu));
    return FrameFromTangents(dpdu, dpdv, ctx.geometry.n, ctx.shading);
}

std::shared_ptr<Material> WithBumpMapping(std::shared_ptr<Material> m, const MaterialCreateContext &ctx) {
    const auto &p = ctx.params;
    auto displacement = GetFloatTexture(p, "displacement", std::nullopt, ctx.textures);
    std::string normalMapName = p.GetOneString("normalmap", "");
    if (!displacement && normalMapName.empty()) return m;
    std::shared_ptr<const Image> normalMap;
    if (!normalMapName.empty()) {
        if (displacement)
            Warning(&p.Find("displacement")->loc, "\"displacement\" is ignored: \"normalmap\" is given (as in pbrt-v4)");
        // Normal maps store directions, not colours: read linearly, whatever the file type.
        normalMap = ReadImageCached(ResolveFilePath(ctx.searchDirectory, normalMapName), ColorEncoding::Linear);
        if (normalMap->Channels() < 3)
            throw UserError(p.Find("normalmap")->loc, "\"" + normalMapName + "\": a normal map needs three channels (RGB)");
    }
    return std::make_shared<BumpMappedMaterial>(std::move(m), std::move(displacement), std::move(normalMap),
                                                normalMapName);
}

}  // namespace bendrt
