#include "renderer/render/compare_report.h"

#include <opencv2/imgproc.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "core/file_path.h"
#include "core/image_file.h"
#include "renderer/render/render_output.h"

namespace bendrt {

namespace {

namespace fs = std::filesystem;

cv::Mat ToBgr8(const std::vector<RGB> &px, int w, int h) {
    cv::Mat m(h, w, CV_8UC3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const RGB &c = px[size_t(y) * w + x];
            m.at<cv::Vec3b>(y, x) = cv::Vec3b(SrgbByte(c.b), SrgbByte(c.g), SrgbByte(c.r));
        }
    return m;
}

// An 8-bit BGR image (OpenCV's order) as an RGB PNG.
void WritePng(const std::string &path, const cv::Mat &bgr) {
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    WriteImageFile(path, ImageFromBytes(rgb.cols, rgb.rows, 3, rgb.ptr<uint8_t>()));
}

void WriteExr(const std::string &path, const std::vector<RGB> &px, int w, int h) {
    ImageFile img;
    img.width = w;
    img.height = h;
    img.channels = 3;
    img.pixels.resize(px.size() * 3);
    for (size_t i = 0; i < px.size(); ++i)
        for (int c = 0; c < 3; ++c) img.pixels[i * 3 + c] = px[i][c];
    img.strings["Software"] = "bendrt compare";
    WriteImageFile(path, img);
}

// |p - q| of the displayed luminance, scaled so that the 99th percentile over the texture's
// pixels is the top colour (the rest of the image barely changes and would set the scale to 0).
cv::Mat FalseColourDiff(const std::vector<RGB> &p, const std::vector<RGB> &q, int w, int h,
                        const std::vector<uint8_t> &mask, double *scale) {
    std::vector<float> d(p.size()), sorted;
    for (size_t i = 0; i < p.size(); ++i) {
        d[i] = std::abs(DisplayLuminance(p[i]) - DisplayLuminance(q[i]));
        if (mask[i]) sorted.push_back(d[i]);
    }
    if (sorted.empty()) sorted = d;
    std::nth_element(sorted.begin(), sorted.begin() + size_t(0.99 * (sorted.size() - 1)), sorted.end());
    *scale = std::max(1.0, double(sorted[size_t(0.99 * (sorted.size() - 1))]));
    cv::Mat g(h, w, CV_8U);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) g.at<uint8_t>(y, x) = uint8_t(std::clamp(d[size_t(y) * w + x] / *scale * 255.0, 0.0, 255.0));
    cv::Mat c;
    cv::applyColorMap(g, c, cv::COLORMAP_INFERNO);
    return c;
}

// The texture pixel whose |n.v| is nearest `target` (and within [lo, hi]), or -1.
int PickPixel(const CompareResult &r, float target, float lo, float hi) {
    const auto &cv = r.gbuffer.Plane("cosView");
    int best = -1;
    float bestD = 1e9f;
    for (size_t i = 0; i < cv.size(); ++i)
        if (r.textureMask[i] && cv[i] >= lo && cv[i] <= hi && std::abs(cv[i] - target) < bestD) {
            bestD = std::abs(cv[i] - target);
            best = int(i);
        }
    return best;
}

nlohmann::json Json(const RegionMetrics &m) {
    nlohmann::json j;
    j["pixels"] = m.pixels;
    j["ssim"] = m.pixels ? nlohmann::json(m.ssim) : nlohmann::json(nullptr);
    j["psnr_db"] = m.psnr ? nlohmann::json(*m.psnr) : nlohmann::json(nullptr);
    return j;
}

std::string Escape(const std::string &s) {
    std::string o;
    for (char c : s) {
        if (c == '<') o += "&lt;";
        else if (c == '>') o += "&gt;";
        else if (c == '&') o += "&amp;";
        else if (c == '"') o += "&quot;";
        else o += c;
    }
    return o;
}

std::string Cell(const RegionMetrics &m) {
    char buf[128];
    if (!m.pixels) return "<td>—</td><td>—</td><td>0</td>";
    std::snprintf(buf, sizeof buf, "<td>%.4f</td><td>%s</td><td>%zu</td>", m.ssim,
                  m.psnr ? (std::to_string(*m.psnr).substr(0, 6) + " dB").c_str() : "∞ (identical)", m.pixels);
    return buf;
}

}  // namespace

namespace {

// What the page shows besides A, B and C: the false-colour scales, the crop regions (pixel index,
// -1 when there is none), the video's name in the report folder.
struct ReportFigures {
    double scaleBA = 0, scaleCB = 0;
    std::vector<std::pair<std::string, int>> crops;
    std::string video;
};
using ReportImages = std::vector<std::pair<const char *, const std::vector<RGB> *>>;

// The difference, SSIM and crop images.
ReportFigures WriteComparisonImages(const CompareResult &r, const std::string &dir, const ReportImages &images, int w, int h) {
    ReportFigures f;
    double &scaleBA = f.scaleBA, &scaleCB = f.scaleCB;
    const std::vector<RGB> &A = *images[0].second, &B = *images[1].second, &C = *images[2].second;
    WritePng((fs::path(dir) / "diff_BA.png").string(), FalseColourDiff(B, A, w, h, r.textureMask, &scaleBA));
    WritePng((fs::path(dir) / "diff_CB.png").string(), FalseColourDiff(C, B, w, h, r.textureMask, &scaleCB));
    {
        cv::Mat g(h, w, CV_8U);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                g.at<uint8_t>(y, x) = uint8_t(std::clamp((1.0 - r.ssimMap[size_t(y) * w + x]) * 255.0, 0.0, 255.0));
        cv::Mat c;
        cv::applyColorMap(g, c, cv::COLORMAP_INFERNO);
        WritePng((fs::path(dir) / "ssim_CB.png").string(), c);
    }
    // Crops around a frontal and a grazing texture pixel, 4x nearest-neighbour.
    const int side = std::max(16, std::min(w, h) / 5);
    auto &crops = f.crops;
    crops = {{"frontal", PickPixel(r, 1.f, 0.9f, 1.f)},
                                                      {"grazing", PickPixel(r, 0.35f, 0.f, 0.5f)}};
    for (auto &[region, at] : crops) {
        if (at < 0) continue;
        const int cx = at % w, cy = at / w;
        cv::Rect roi(std::clamp(cx - side / 2, 0, std::max(0, w - side)), std::clamp(cy - side / 2, 0, std::max(0, h - side)),
                     std::min(side, w), std::min(side, h));
        for (auto [name, px] : images) {
            cv::Mat big;
            cv::resize(ToBgr8(*px, w, h)(roi), big, cv::Size(), 4, 4, cv::INTER_NEAREST);
            WritePng((fs::path(dir) / ("crop_" + region + "_" + name + ".png")).string(), big);
        }
    }
    return f;
}

void WriteMetricsJson(const CompareResult &r, const std::string &dir, const CompareReportInfo &info, const ReportFigures &f) {
    nlohmann::json m;
    m["scene"] = info.sceneName;
    m["texture"] = info.texture;
    m["edit"] = info.edit;
    m["image_space_edit"] = r.imageEdit;
    m["mm_per_pixel"] = r.mmPerPixel;
    m["spp"] = info.spp;
    m["metrics_on"] = "sRGB-encoded luminance of C against B, 0..255; SSIM: OpenCV quality (Gaussian 11x11, sigma 1.5)";
    m["texture_pixels"] = Json(r.all);
    m["frontal"] = Json(r.frontal);
    m["frontal"]["cos_view"] = "> 0.9";
    m["grazing"] = Json(r.grazing);
    m["grazing"]["cos_view"] = "< 0.5";
    m["false_colour_scale"] = {{"diff_BA", f.scaleBA}, {"diff_CB", f.scaleCB}};
    WriteAtomically((fs::path(dir) / "metrics.json").string(), [&](const std::string &tmp) {
        std::ofstream(tmp) << m.dump(2) << "\n";
    });

}

std::string ComparisonHtml(const CompareResult &r, const CompareReportInfo &info, const ReportFigures &f,
                           const ReportImages &images, int w, int h) {
    const double scaleBA = f.scaleBA, scaleCB = f.scaleCB;
    const auto &crops = f.crops;
    const std::string &video = f.video;
    std::ostringstream html;
    html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>bendrt compare: " << Escape(info.edit)
         << "</title>\n<style>body{font-family:sans-serif;background:#1e1e1e;color:#ddd;margin:1.5em}"
            "figure{display:inline-block;margin:0 1em 1em 0;vertical-align:top}figcaption{font-size:90%;max-width:"
         << std::max(w, 240)
         << "px}img{image-rendering:pixelated;border:1px solid #444}table{border-collapse:collapse}td,th{border:1px solid "
            "#555;padding:.3em .7em}pre{background:#111;padding:1em;overflow:auto;max-height:24em}</style></head><body>\n"
         << "<h1>Material space vs image space</h1>\n<p>Edit <code>" << Escape(info.edit) << "</code> on texture <code>"
         << Escape(info.texture) << "</code> of <code>" << Escape(info.sceneName) << "</code>; image-space edit <code>"
         << Escape(r.imageEdit) << "</code> at " << r.mmPerPixel << " mm/pixel (median footprint of the texture), "
         << info.spp << " spp.</p>\n";
    auto fig = [&](const std::string &src, const std::string &caption) {
        html << "<figure><img src=\"" << src << "\" alt=\"" << Escape(caption) << "\" width=\"" << w << "\" height=\"" << h
             << "\"><figcaption>" << caption << "</figcaption></figure>\n";
    };
    fig("A.png", "A: unedited");
    fig("B.png", "B: edited in material space (at load time)");
    fig("C.png", "C: A edited in image space, where the texture is seen");
    fig("diff_BA.png", "|B − A| (luminance, top colour = " + std::to_string(int(scaleBA)) + "/255)");
    fig("diff_CB.png", "|C − B| (top colour = " + std::to_string(int(scaleCB)) + "/255)");
    fig("ssim_CB.png", "1 − SSIM(C, B)");
    html << "<h2>Metrics: C against B</h2>\n<table><tr><th>region</th><th>SSIM</th><th>PSNR</th><th>pixels</th></tr>\n"
         << "<tr><td>texture</td>" << Cell(r.all) << "</tr>\n<tr><td>frontal (|n·v| &gt; 0.9)</td>" << Cell(r.frontal)
         << "</tr>\n<tr><td>grazing (|n·v| &lt; 0.5)</td>" << Cell(r.grazing) << "</tr></table>\n";
    for (auto &[region, at] : crops) {
        if (at < 0) continue;
        html << "<h2>" << (region == "frontal" ? "Frontal" : "Grazing") << " region (4×)</h2>\n";
        for (auto [name, px] : images) {
            (void)px;
            html << "<figure><img src=\"crop_" << region << "_" << name << ".png\" alt=\"" << name << " " << region
                 << "\"><figcaption>" << name << "</figcaption></figure>\n";
        }
    }
    if (!video.empty())
        html << "<h2>Turntable</h2>\n<video src=\"" << video << "\" controls loop muted autoplay playsinline></video>\n";
    html << "<h2>Scene</h2>\n<pre>" << Escape(info.sceneText) << "</pre>\n<p>Files: <a href=\"metrics.json\">metrics.json</a>, "
         << "A.exr, B.exr, C.exr.</p>\n"
         // Marks whether every image loaded (tests read it; a user sees the broken ones named).
         << "<script>window.addEventListener('load',()=>{const bad=[...document.images].filter(i=>!(i.complete&&"
            "i.naturalWidth>0));document.body.dataset.imagesLoaded=bad.length?'broken:'+bad.length:'all';"
            "bad.forEach(i=>console.error('image did not load: '+i.getAttribute('src')));});</script>\n"
         << "</body></html>\n";
    return html.str();
}

}  // namespace

void WriteCompareReport(const CompareResult &r, const std::string &dir, const CompareReportInfo &info) {
    fs::create_directories(dir);
    const PixelBounds &b = r.a->Bounds();
    const int w = b.Width(), h = b.Height();
    const std::vector<RGB> A = r.a->Pixels(), B = r.b->Pixels(), &C = r.c;
    const ReportImages images = {{"A", &A}, {"B", &B}, {"C", &C}};
    for (auto [name, px] : images) {
        WriteExr((fs::path(dir) / (std::string(name) + ".exr")).string(), *px, w, h);
        WritePng((fs::path(dir) / (std::string(name) + ".png")).string(), ToBgr8(*px, w, h));
    }
    ReportFigures figures = WriteComparisonImages(r, dir, images, w, h);
    if (!info.video.empty()) {
        figures.video = "turntable.mp4";
        std::error_code ec;
        const fs::path dst = fs::path(dir) / figures.video;
        if (!(fs::exists(dst) && fs::equivalent(info.video, dst)))
            fs::copy_file(info.video, dst, fs::copy_options::overwrite_existing, ec);
        if (ec) throw UserError(info.video + ": cannot copy the video into " + dir + ": " + ec.message());
    }

    WriteMetricsJson(r, dir, info, figures);
    const std::string html = ComparisonHtml(r, info, figures, images, w, h);
    WriteAtomically((fs::path(dir) / "index.html").string(), [&](const std::string &tmp) { std::ofstream(tmp) << html; });
}

}  // namespace bendrt
