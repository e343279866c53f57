#include "core/heavy_library.h"
#include "core/luma.h"
#include "renderer/render/compare.h"

#include <opencv2/core.hpp>
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "renderer/edits/edit_registry.h"
#include "renderer/edits/image_edit_data.h"
#include "renderer/render/render_output.h"
#include "renderer/scene/parser.h"

namespace bendrt {

namespace {

// "bend params..." -> operator name and parameter text.
std::pair<std::string, std::string> SplitEdit(const std::string &edit) {
    std::istringstream in(edit);
    std::string op;
    in >> op;
    if (op.empty()) throw UserError("--edit: expected 'OPERATOR PARAMS', e.g. 'bend \"string band\" \"roughen\" \"float gain\" 2'");
    if (op.front() == '"' && op.back() == '"' && op.size() >= 2) op = op.substr(1, op.size() - 2);
    std::string rest;
    std::getline(in, rest, '\0');
    // Blank out the operator so that parameter columns count from the start of --edit.
    const size_t used = edit.size() - rest.size();
    return {op, std::string(used, ' ') + rest};
}

// The material-space parameters rewritten for an image whose "texels" are pixels of
// mmPerPixel: bands given per texel become cycles per mm; "group" does not apply to an image.
ParameterDictionary ImageSpaceParams(const ParameterDictionary &p, float textureMm) {
    std::vector<ParsedParameter> out;
    for (const ParsedParameter &q : p.Parameters()) {
        if (q.name == "group" || q.name == "mask") continue;  // the mask reaches image space as per-pixel alpha
        if (q.name == "octaves")
            throw UserError(q.loc, "\"octaves\": octaves count texels; give the band in cycles/mm (cpmm) or as a preset "
                                   "for an image-space comparison");
        if (q.name == "cycles_per_texel") {
            if (!(textureMm > 0))
                throw UserError(q.loc, "\"cycles_per_texel\": the texture has no mmPerTexel, so the band cannot be carried "
                                       "into image space");
            ParsedParameter c = q;
            c.name = "cpmm";
            for (double &v : c.numbers) v /= textureMm;
            out.push_back(c);
            continue;
        }
        out.push_back(q);
    }
    return ParameterDictionary(out);
}

RegionMetrics Metrics(const cv::Mat &b, const cv::Mat &c, const cv::Mat &ssim, const std::vector<uint8_t> &in) {
    RegionMetrics m;
    double se = 0, s = 0;
    for (int y = 0; y < b.rows; ++y)
        for (int x = 0; x < b.cols; ++x) {
            if (!in[size_t(y) * b.cols + x]) continue;
            ++m.pixels;
            double d = b.at<float>(y, x) - c.at<float>(y, x);
            se += d * d;
            s += ssim.at<float>(y, x);
        }
    if (m.pixels == 0) return m;
    m.ssim = s / m.pixels;
    const double mse = se / m.pixels;
    if (mse > 0) m.psnr = 10 * std::log10(255.0 * 255.0 / mse);
    return m;
}

}  // namespace

float DisplayLuminance(const RGB &c) {
    return 255.f * float(Bt601Luma<double>(DisplaySrgb(c.r), DisplaySrgb(c.g), DisplaySrgb(c.b)));
}

namespace {

// Where the texture is seen (the pixels of every material that reads it) and the median footprint
// of those pixels in mm: the texel size of the image-space edit.
void FindTexturePixels(const RenderScene &sceneA, const Texture *tex, const std::string &name, CompareResult &r) {
    const PixelBounds &bounds = r.a->Bounds();
    // Where the texture is seen: the pixels of every material that reads it.
    const auto &matId = r.gbuffer.Plane("materialId");
    const auto &fp = r.gbuffer.Plane("footprint.mm");
    const size_t n = bounds.Area();
    r.textureMask.assign(n, 0);
    for (size_t i = 0; i < n; ++i) {
        const Material *m = sceneA.MaterialById(int(matId[i]));
        r.textureMask[i] = m && m->MeasuredTexture() == tex;
    }
    std::vector<float> footprints;
    for (size_t i = 0; i < n; ++i)
        if (r.textureMask[i] && fp[i] > 0) footprints.push_back(fp[i]);
    if (footprints.empty())
        throw UserError("--texture: \"" + name + "\" is not visible in the image (or has no uv footprint in mm)");
    std::nth_element(footprints.begin(), footprints.begin() + footprints.size() / 2, footprints.end());
    r.mmPerPixel = footprints[footprints.size() / 2];

}

// The alpha of the image-space edit: 1 where the texture is seen, 0 elsewhere; for a masked
// edit, times the mask at the texture position each pixel's G-buffer hit has — the texture's own
// mapping of (P, uv, Ng), flipped and looked up bilinearly with wrap as the texture looks up its
// texels — so image space is masked where material space is.
std::vector<float> ImageSpaceAlpha(const CompareResult &r, const Texture &tex, const MaskImage *mask, const std::string &name) {
    std::vector<float> alpha(r.textureMask.begin(), r.textureMask.end());
    if (!mask) return alpha;
    const TextureMapping2D *mapping = tex.Mapping();
    if (!mapping) throw UserError("--texture: \"" + name + "\" has no uv mapping to carry the mask into image space");
    const auto &px = r.gbuffer.Plane("P.X"), &py = r.gbuffer.Plane("P.Y"), &pz = r.gbuffer.Plane("P.Z");
    const auto &u = r.gbuffer.Plane("u"), &v = r.gbuffer.Plane("v");
    const auto &nx = r.gbuffer.Plane("Ng.X"), &ny = r.gbuffer.Plane("Ng.Y"), &nz = r.gbuffer.Plane("Ng.Z");
    const int w = mask->width, h = mask->height;
    auto wrap = [](long q, int n) { return int(((q % n) + n) % n); };
    auto at = [&](int x, int y) { return mask->alpha[size_t(wrap(y, h)) * w + wrap(x, w)]; };
    for (size_t i = 0; i < alpha.size(); ++i) {
        if (!r.textureMask[i]) continue;
        TextureEvalContext ctx{Point3f(px[i], py[i], pz[i]), Point2f(u[i], v[i]), Normal3f(nx[i], ny[i], nz[i])};
        const Point2f st = mapping->Map(ctx);
        const float x = st.x * w - 0.5f, y = (1 - st.y) * h - 0.5f, x0 = std::floor(x), y0 = std::floor(y);
        const float fx = x - x0, fy = y - y0;
        const long ix = long(x0), iy = long(y0);
        alpha[i] = (1 - fx) * (1 - fy) * at(int(ix), int(iy)) + fx * (1 - fy) * at(int(ix + 1), int(iy)) +
                   (1 - fx) * fy * at(int(ix), int(iy + 1)) + fx * fy * at(int(ix + 1), int(iy + 1));
    }
    return alpha;
}

// C: A edited in image space with the same operator, composited by `alpha` (ImageSpaceAlpha).
void EditInImageSpace(const std::string &op, const ParameterDictionary &params, float textureMm, const FileLoc &loc,
                      const std::string &searchDirectory, const std::vector<float> &alpha, CompareResult &r) {
    const PixelBounds &bounds = r.a->Bounds();
    const size_t n = bounds.Area();
    // C: A edited in image space with the same operator, composited by the texture mask.
    const std::vector<RGB> A = r.a->Pixels();
    TextureStack img(bounds.Width(), bounds.Height(), float(r.mmPerPixel));
    for (int c = 0; c < 3; ++c) {
        std::vector<float> plane(n);
        for (size_t i = 0; i < n; ++i) plane[i] = A[i][c];
        img.AddPlane("c" + std::to_string(c), std::move(plane));
    }
    ParameterDictionary imgParams = ImageSpaceParams(params, textureMm);
    r.imageEdit = op + " " + imgParams.ToString();
    EditedData edited = EditMaterialData(ImageEditData(std::move(img)), op, imgParams, loc, alpha, searchDirectory);
    const TextureStack &ci = static_cast<const ImageEditData &>(*edited.data).Stack();
    r.c.resize(n);
    for (size_t i = 0; i < n; ++i) r.c[i] = RGB(ci.Plane(0)[i], ci.Plane(1)[i], ci.Plane(2)[i]);

}

// SSIM and PSNR of C against B on the displayed luminance: over the texture, its frontal and its
// grazing pixels.
void MeasureImageSpaceEdit(CompareResult &r) {
    const PixelBounds &bounds = r.a->Bounds();
    const size_t n = bounds.Area();
    const std::vector<RGB> B = r.b->Pixels();
    cv::Mat lb(bounds.Height(), bounds.Width(), CV_32F), lc(bounds.Height(), bounds.Width(), CV_32F);
    for (int y = 0; y < bounds.Height(); ++y)
        for (int x = 0; x < bounds.Width(); ++x) {
            lb.at<float>(y, x) = DisplayLuminance(B[size_t(y) * bounds.Width() + x]);
            lc.at<float>(y, x) = DisplayLuminance(r.c[size_t(y) * bounds.Width() + x]);
        }
    cv::Mat ssim;
    HeavyLibrary().Ssim(lb, lc, &ssim);  // OpenCV quality's SSIM, loaded on demand
    cv::Mat ssim1;
    if (ssim.channels() > 1) cv::extractChannel(ssim, ssim1, 0);
    else ssim1 = ssim;
    ssim1.convertTo(ssim1, CV_32F);
    r.ssimMap.assign(ssim1.begin<float>(), ssim1.end<float>());
    const auto &cosView = r.gbuffer.Plane("cosView");
    std::vector<uint8_t> frontal(n), grazing(n);
    for (size_t i = 0; i < n; ++i) {
        frontal[i] = r.textureMask[i] && cosView[i] > 0.9f;
        grazing[i] = r.textureMask[i] && cosView[i] < 0.5f;
    }
    r.all = Metrics(lb, lc, ssim1, r.textureMask);
    r.frontal = Metrics(lb, lc, ssim1, frontal);
    r.grazing = Metrics(lb, lc, ssim1, grazing);
}

}  // namespace

CompareResult RunComparison(const SceneDescription &desc, const CompareOptions &o) {
    CompareResult r;
    auto [op, paramText] = SplitEdit(o.edit);
    r.operatorName = op;
    const std::string where = "<--edit>";
    FileLoc loc{InternFilename(where), 1, 1};
    EditOperatorRegistry().Get(op, loc);
    ParameterDictionary params = ParseParameterList(paramText, where);

    RenderOptions ro = o.render;
    ro.output.clear();
    RenderScene sceneA(desc, ro);
    const Texture *tex = sceneA.FindTexture(o.texture);
    if (!tex) throw UserError("--texture: \"" + o.texture + "\": no spectrum texture of that name in the scene");
    if (!tex->EditData())
        throw UserError("--texture: \"" + o.texture + "\" is " + tex->ToString() + ", not a measured (editable) texture");
    const float textureMm = tex->EditData()->MmPerTexel();

    // B: the same scene with the edit appended after the texture's own edits.
    SceneDescription descB = desc;
    EditEntity e;
    e.type = op;
    e.params = params;
    e.loc = loc;
    e.texture = o.texture;
    descB.edits.push_back(e);
    RenderScene sceneB(descB, ro);
    r.spp = sceneA.GetSampler().SamplesPerPixel();

    RenderedImageFiles ra = RenderFilm(sceneA, ro.threads, ro.quiet), rb = RenderFilm(sceneB, ro.threads, ro.quiet);
    r.a = std::move(ra.film);
    r.b = std::move(rb.film);
    // A `Film "gbuffer"` scene brought its G-buffer along; compute it only otherwise.
    r.gbuffer = ra.gbuffer ? std::move(*ra.gbuffer) : ComputeGBuffer(sceneA, r.a->Bounds(), ro.threads);

    FindTexturePixels(sceneA, tex, o.texture, r);
    std::shared_ptr<const MaskImage> mask;
    if (const ParsedParameter *m = params.Find("mask")) {
        if (m->type != "string" || m->strings.size() != 1) throw UserError(m->loc, "\"mask\": give one mask name as a string");
        mask = sceneA.Mask(desc, m->strings[0], m->loc);
        CheckMaskSize(*mask, tex->EditData()->Width(), tex->EditData()->Height(), "mask \"" + m->strings[0] + "\"");
    }
    EditInImageSpace(op, params, textureMm, loc, desc.searchDirectory, ImageSpaceAlpha(r, *tex, mask.get(), o.texture), r);
    MeasureImageSpaceEdit(r);
    return r;
}

}  // namespace bendrt
