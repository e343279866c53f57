#include "materials/textures/texture.h"

namespace bendrt {

TextureMapping2D TextureMapping2D::Create(const ParameterDictionary &params, const Transform &renderFromTexture,
                                          const FileLoc &loc) {
    TextureMapping2D m;
    std::string type = params.GetOneString("mapping", "uv");
    m.textureFromRender_ = Inverse(renderFromTexture);
    if (type == "uv") {
        m.kind_ = Kind::UV;
        m.su_ = params.GetOneFloat("uscale", 1);
        m.sv_ = params.GetOneFloat("vscale", 1);
        m.du_ = params.GetOneFloat("udelta", 0);
        m.dv_ = params.GetOneFloat("vdelta", 0);
    } else if (type == "spherical") {
        m.kind_ = Kind::Spherical;
    } else if (type == "cylindrical") {
        m.kind_ = Kind::Cylindrical;
    } else if (type == "planar") {
        m.kind_ = Kind::Planar;
        m.vs_ = params.GetOneVector3f("v1", Vector3f(1, 0, 0));
        m.vt_ = params.GetOneVector3f("v2", Vector3f(0, 1, 0));
        m.du_ = params.GetOneFloat("udelta", 0);
        m.dv_ = params.GetOneFloat("vdelta", 0);
    } else {
        throw UserError(loc, "2D texture mapping \"" + type + "\" unknown");
    }
    return m;
}

Point2f TextureMapping2D::Map(const TextureEvalContext &ctx) const {
    switch (kind_) {
    case Kind::UV: return {su_ * ctx.uv.x + du_, sv_ * ctx.uv.y + dv_};
    case Kind::Spherical: {
        Vector3f v = Normalize(textureFromRender_.ApplyPoint(ctx.p));
        return {SphericalTheta(v) * InvPi, SphericalPhi(v) * Inv2Pi};
    }
    case Kind::Cylindrical: {
        Point3f p = textureFromRender_.ApplyPoint(ctx.p);
        return {(Pi + std::atan2(p.y, p.x)) * Inv2Pi, p.z};
    }
    case Kind::Planar: {
        Point3f p = textureFromRender_.ApplyPoint(ctx.p);
        return {du_ + Dot(p, vs_), dv_ + Dot(p, vt_)};
    }
    }
    return ctx.uv;
}

std::array<float, 4> TextureMapping2D::MapDifferentials(const TextureEvalContext &ctx) const {
    switch (kind_) {
    case Kind::UV: return {su_ * ctx.dudx, su_ * ctx.dudy, sv_ * ctx.dvdx, sv_ * ctx.dvdy};
    case Kind::Planar: {
        const Vector3f dx = textureFromRender_.ApplyVector(ctx.dpdx), dy = textureFromRender_.ApplyVector(ctx.dpdy);
        return {Dot(dx, vs_), Dot(dy, vs_), Dot(dx, vt_), Dot(dy, vt_)};
    }
    default: {
        // Spherical and cylindrical: the mapping at the footprint's ends. A step across the seam
        // wraps to the short way round.
        const Point2f st = Map(ctx);
        TextureEvalContext x = ctx, y = ctx;
        x.p = ctx.p + ctx.dpdx;
        y.p = ctx.p + ctx.dpdy;
        Point2f dx = Map(x) - st, dy = Map(y) - st;
        auto wrap = [](float d) { return d > 0.5f ? d - 1 : d < -0.5f ? d + 1 : d; };
        return {wrap(dx.x), wrap(dy.x), kind_ == Kind::Spherical ? wrap(dx.y) : dx.y,
                kind_ == Kind::Spherical ? wrap(dy.y) : dy.y};
    }
    }
}

static std::shared_ptr<const Texture> FindTexture(const ParameterDictionary &params, const std::string &name,
                                                  const std::map<std::string, std::shared_ptr<const Texture>> &m,
                                                  const char *kind) {
    std::string tex = params.GetTexture(name);
    if (tex.empty()) return nullptr;
    auto it = m.find(tex);
    if (it == m.end())
        throw UserError(params.Find(name)->loc, "\"" + tex + "\": couldn't find " + kind + " texture named \"" +
                                                    tex + "\" for parameter \"" + name + "\"");
    return it->second;
}

std::shared_ptr<const Texture> GetSpectrumTexture(const ParameterDictionary &params, const std::string &name,
                                                  std::optional<RGB> def, const NamedTextures &textures,
                                                  bool albedo) {
    if (auto t = FindTexture(params, name, textures.spectra, "spectrum")) return t;
    if (params.HasRGB(name)) {
        RGB rgb = params.GetOneRGB(name, RGB(), albedo);
        if (auto spectrum = params.GetOneSpectrum(name))
            return std::make_shared<ConstantTexture>(SpectralValue{spectrum, rgb});
        return std::make_shared<ConstantTexture>(rgb, params.ColorSpace());
    }
    if (const ParsedParameter *p = params.Find(name); p && p->type == "float") {
        float v = params.GetOneFloat(name, 0);
        if (albedo && (v < 0 || v > 1))
            throw UserError(p->loc, "\"" + name + "\": reflectance values must lie in [0, 1]");
        return std::make_shared<ConstantTexture>(RGB(v));
    }
    if (def) return std::make_shared<ConstantTexture>(*def);
    return nullptr;
}

std::shared_ptr<const Texture> GetFloatTexture(const ParameterDictionary &params, const std::string &name,
                                               std::optional<float> def, const NamedTextures &textures) {
    if (auto t = FindTexture(params, name, textures.floats, "float")) return t;
    if (params.Find(name)) return std::make_shared<ConstantTexture>(RGB(params.GetOneFloat(name, 0)));
    if (def) return std::make_shared<ConstantTexture>(RGB(*def));
    return nullptr;
}

}  // namespace bendrt
