#include "core/image_file.h"
#include "renderer/edits/stroke_mask_input.h"

#include "platform/build_identity.h"


#include <algorithm>
#include <cmath>
#include <filesystem>

#include "materials/btf/dfmf_btf.h"
#include "materials/svbrdf_exr.h"
#include "materials/svbrdf_maps.h"
#include "core/error.h"
#include "core/file_path.h"
#include "renderer/edits/mask_registry.h"

namespace bendrt {

namespace {

double Deviation(const std::vector<float> &v) {
    double s = 0, q = 0;
    for (float x : v) s += x;
    double m = s / v.size();
    for (float x : v) q += (x - m) * (x - m);
    return std::sqrt(q / v.size());
}

}  // namespace

MaskMaterial MaskMaterialFromSvbrdf(const SvbrdfMaps &maps) {
    const TextureStack &s = maps.Stack();
    const int w = s.Width(), h = s.Height();
    const size_t n = size_t(w) * h;
    MaskMaterial m{TextureStack(w, h, s.MmPerTexel()), {}, {}, {}, {}, 0, {}};
    auto plane = [&](const std::string &name) { return s.Plane(s.FindPlane(name)); };
    auto copy = [&](const std::string &name) {
        auto p = plane(name);
        return std::vector<float>(p.begin(), p.end());
    };
    for (const char *c : {"Rd.R", "Rd.G", "Rd.B", "Rs.R", "Rs.G", "Rs.B"}) m.features.AddPlane(c, copy(c));
    for (const char *c : {"nu", "nv"}) {
        auto v = copy(c);
        for (float &x : v) x = std::log1p(std::max(0.f, x));
        m.features.AddPlane(std::string("ln1p.") + c, std::move(v));
    }
    for (const char *c : {"N.X", "N.Y"}) m.features.AddPlane(c, maps.HasNormalMap() ? copy(c) : std::vector<float>(n, 0.f));
    auto lum = [&](const std::string &g) {
        auto r = plane(g + ".R"), gg = plane(g + ".G"), b = plane(g + ".B");
        std::vector<float> y(n);
        for (size_t i = 0; i < n; ++i) y[i] = RGB(r[i], gg[i], b[i]).Luminance();
        return y;
    };
    std::vector<float> y = lum("Rd");
    m.lightnessSource = "R_d";
    const char *colourGroup = "Rd";
    if (Deviation(y) < 1e-4) {
        y = lum("Rs");
        m.lightnessSource = "R_s (R_d is constant)";
        colourGroup = "Rs";
    }
    m.lightness.resize(n);
    for (size_t i = 0; i < n; ++i) m.lightness[i] = LightnessFromLuminance(y[i]);
    m.mixtureChannels = 6;
    m.areaMixture.resize(6 * n);
    for (int c = 0; c < 6; ++c) {
        auto p = plane(SvbrdfMaps::kRequired[c]);
        for (size_t i = 0; i < n; ++i) m.areaMixture[6 * i + c] = p[i];
    }
    if (int hp = s.FindPlane("H"); hp >= 0) {
        auto p = s.Plane(hp);
        m.patternPlanes.push_back({"H", std::vector<float>(p.begin(), p.end())});
    }
    m.colour.resize(3 * n);
    for (int c = 0; c < 3; ++c) {
        auto p = plane(std::string(colourGroup) + "." + "RGB"[c]);
        for (size_t i = 0; i < n; ++i) m.colour[3 * i + c] = p[i];
    }
    return m;
}

MaskMaterial MaskMaterialFromBtf(const DfmfBtf &btf) {
    const int w = btf.Width(), h = btf.Height();
    const size_t n = size_t(w) * h;
    MaskMaterial m{TextureStack(w, h, btf.MmPerTexel()), {}, "the frontal slice (lit and viewed from the zenith)", {}, {}, 0, {}};
    // Only the leading components are copied out (a UBO2014-size file has 202 planes of 400^2).
    const bool fmf = btf.File().format == BtfFormat::FMF;
    const std::pair<const char *, uint32_t> take[] = {{"Y", 6}, {"U", 2}, {"V", 2}};
    for (int c = 0; c < (fmf ? 1 : 3); ++c) {
        const char *group = fmf ? "RGB" : take[c].first;
        for (uint32_t k = 0; k < std::min(fmf ? 10u : take[c].second, btf.NumComponents(c)); ++k)
            m.features.AddPlane(std::string(group) + "." + std::to_string(k), btf.EigenTexture(c, k));
    }
    std::vector<RGB> slice = btf.Slice(Vector3f(0, 0, 1), Vector3f(0, 0, 1));
    m.lightness.resize(n);
    m.colour.resize(3 * n);
    // The frontal slice includes the cosine of a zenith light (1); its scale does not matter to L*'s shape.
    for (size_t i = 0; i < n; ++i) {
        m.lightness[i] = LightnessFromLuminance(slice[i].Luminance());
        for (int c = 0; c < 3; ++c) m.colour[3 * i + c] = slice[i][c];
    }
    return m;
}

MaskMaterial MaskMaterialFrom(const EditableData &data, const std::string &what) {
    if (auto *s = dynamic_cast<const SvbrdfMaps *>(&data)) return MaskMaterialFromSvbrdf(*s);
    if (auto *b = dynamic_cast<const DfmfBtf *>(&data)) return MaskMaterialFromBtf(*b);
    throw UserError(what + ": stroke masks need an SVBRDF or a BTF, not " + data.Kind());
}

MaskMaterial LoadMaskMaterial(const std::string &path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    try {
        if (ext == ".btf") return MaskMaterialFromBtf(*DfmfBtf::Load(path));
        if (ext == ".exr") return MaskMaterialFromSvbrdf(*ReadSvbrdfExr(path));
    } catch (const UserError &) {
        throw;
    } catch (const std::exception &e) {
        throw UserError(path + ": " + e.what());
    }
    throw UserError(path + ": the material must be an SVBRDF .exr or a .btf");
}

StrokeLabels ReadStrokes(const std::string &path, int width, int height) {
    ImageFile img = ReadImageFileAs(path, "strokes");
    std::vector<float> &px = img.pixels;
    for (float &v : px) v *= 255.f;  // 8- and 16-bit code values on one 0-255 scale
    try {
        return LabelStrokes(px, img.width, img.height, img.channels, width, height);
    } catch (const std::invalid_argument &e) {
        throw UserError(path + ": " + e.what());
    }
}

StrokeMaskResult CachedStrokeMask(StrokeMaskMethod method, const MaskMaterial &m, const StrokeLabels &s,
                                  const StrokeMaskOptions &o, bool *cached) {
    auto bytes = [](const void *p, size_t n) { return std::string(static_cast<const char *>(p), n); };
    // The build's identity in the key: a rebuilt pipeline never reads an older one's masks.
    std::vector<std::string> parts = {"stroke-mask", BENDRT_VERSION_STRING, BuildIdentity(), StrokeMaskMethodName(method), std::to_string(o.seed),
                                      FlowMethodName(o.tiles.flow), "pattern " + o.pattern, o.areaShare ? "area-share" : "recombined", std::to_string(s.width) + "x" + std::to_string(s.height),
                                      bytes(s.label.data(), s.label.size())};
    for (int p = 0; p < m.features.NumPlanes(); ++p) {
        auto pl = m.features.Plane(p);
        parts.push_back(m.features.PlaneName(p) + bytes(pl.data(), pl.size() * sizeof(float)));
    }
    parts.push_back(bytes(m.lightness.data(), m.lightness.size() * sizeof(float)));
    for (const auto &[name, pl] : m.patternPlanes) parts.push_back(name + bytes(pl.data(), pl.size() * sizeof(float)));
    const std::string key = MaskDiskCache::Key(parts);
    std::string note;
    if (auto hit = MaskDiskCache::Load(key, &note); hit && hit->width == s.width && hit->height == s.height) {
        if (cached) *cached = true;
        StrokeMaskResult r;
        r.alpha = std::move(hit->alpha);
        for (size_t b = 0, e; b < note.size(); b = e + 1) {  // the warnings, one per line
            e = note.find('\n', b);
            if (e == std::string::npos) e = note.size();
            r.warnings.push_back(note.substr(b, e - b));
        }
        return r;
    }
    if (cached) *cached = false;
    StrokeMaskResult r = ComputeStrokeMask(method, m, s, o);
    if (r.fallback) return r;  // a fallback is never kept: the next run tries again
    for (const auto &w : r.warnings) note += (note.empty() ? "" : "\n") + w;
    MaskDiskCache::Store(key, MaskImage{s.width, s.height, r.alpha}, note);
    return r;
}

MaskImage CreateStrokeMask(const MaskCreateContext &ctx, StrokeMaskMethod method) {
    const std::string what = std::string(StrokeMaskMethodName(method)) + " mask";
    auto at = [&](const char *param) { return ctx.params.Find(param) ? ctx.params.Find(param)->loc : ctx.loc; };
    std::string texture = ctx.params.GetOneString("texture", ""), strokes = ctx.params.GetOneString("strokes", "");
    if (texture.empty()) throw UserError(ctx.loc, what + ": \"texture\" must name the svbrdf or btf texture it is computed on");
    if (strokes.empty()) throw UserError(ctx.loc, what + ": \"strokes\" must name the strokes image");
    StrokeMaskOptions o;
    o.seed = uint64_t(ctx.params.GetOneInt("seed", 1));
    if (method == StrokeMaskMethod::Pushpins) {  // the other methods have no pattern plane or boundary step
        o.pattern = ctx.params.GetOneString("pattern", "auto");
        const std::string boundary = ctx.params.GetOneString("boundary", "area-share");
        if (boundary != "area-share" && boundary != "recombined")
            throw UserError(at("boundary"), what + ": \"boundary\" must be \"area-share\" or \"recombined\", not \"" +
                                                boundary + "\"");
        o.areaShare = boundary == "area-share";
    }
    auto it = ctx.textures.spectra.find(texture);
    if (it == ctx.textures.spectra.end())
        throw UserError(at("texture"), what + ": \"" + texture + "\": no texture of that name defined before the Mask");
    auto data = it->second->EditData();
    if (!data) throw UserError(at("texture"), what + ": \"" + texture + "\" is not an svbrdf or btf texture");
    MaskMaterial m;
    try {
        m = MaskMaterialFrom(*data, "\"" + texture + "\"");
    } catch (const UserError &e) {
        throw e.At(at("texture"), what + ": ");
    }
    StrokeLabels labels;
    try {
        labels = ReadStrokes(ResolveFilePath(ctx.searchDirectory, strokes), m.features.Width(), m.features.Height());
    } catch (const UserError &e) {
        throw e.At(at("strokes"), what + ": ");
    }
    bool cached = false;
    if (method == StrokeMaskMethod::Pushpins)
        if (auto e = PatternSourceError(m, o.pattern)) throw UserError(at("pattern"), what + ": " + *e);
    StrokeMaskResult r = CachedStrokeMask(method, m, labels, o, &cached);
    for (const auto &w : r.warnings) Warning(&ctx.loc, w);
    return MaskImage{labels.width, labels.height, std::move(r.alpha)};
}

}  // namespace bendrt
