#include "materials/btf/btf_image_set.h"


#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <regex>

#include <nlohmann/json.hpp>

#include "materials/btf/color_model11.h"
#include "materials/btf/dfmf_compress.h"
#include "materials/textures/image.h"
#include "core/error.h"
#include "core/image_file.h"

namespace bendrt {

namespace {

constexpr double kDeg = 180 / std::numbers::pi;

std::string Deg(float radians) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", std::round(radians * kDeg * 1e4) / 1e4);
    return b;
}

// Directions compared in degrees to 1e-3.
long long Key(const BtfDirection &d) {
    return std::llround(d.theta * kDeg * 1000) * 1000000LL + std::llround(std::remainder(d.phi * kDeg, 360.0) * 1000);
}

struct RgbImage {
    int w = 0, h = 0;
    std::vector<float> rgb;
};

RgbImage ReadRgb(const std::string &path) {
    const ImageFile file = ReadImageFile(path);
    RgbImage im;
    im.w = file.width, im.h = file.height;
    const int nc = file.channels;
    const std::vector<float> &px = file.pixels;
    const bool encoded = file.EightOrSixteenBit();
    im.rgb.resize(size_t(im.w) * im.h * 3);
    for (size_t i = 0; i < size_t(im.w) * im.h; ++i)
        for (int c = 0; c < 3; ++c) {
            float v = px[i * nc + std::min(c, nc - 1)];
            if (!std::isfinite(v)) throw UserError(path + ": pixel " + std::to_string(i) + " is not finite");
            im.rgb[i * 3 + c] = encoded ? SRGBToLinear(v) : v;
        }
    return im;
}

}  // namespace

std::string BonnImageName(const BtfDirection &l, const BtfDirection &v, const std::string &ext) {
    return "tl" + Deg(l.theta) + "_pl" + Deg(l.phi) + "_tv" + Deg(v.theta) + "_pv" + Deg(v.phi) + "." + ext;
}

std::vector<ImageSetEntry> ScanBonnDirectory(const std::string &dir) {
    namespace fs = std::filesystem;
    if (!fs::is_directory(dir)) throw UserError(dir + ": not a directory");
    static const std::regex name(R"(tl(-?[0-9.eE+-]+)_pl(-?[0-9.eE+-]+)_tv(-?[0-9.eE+-]+)_pv(-?[0-9.eE+-]+)\.(png|exr|jpg|jpeg))",
                                 std::regex::icase);
    std::vector<ImageSetEntry> out;
    for (const auto &e : fs::directory_iterator(dir)) {
        std::smatch m;
        std::string f = e.path().filename().string();
        if (!std::regex_match(f, m, name)) continue;
        ImageSetEntry s;
        s.path = e.path().string();
        s.light = {float(std::stod(m[1]) / kDeg), float(std::stod(m[2]) / kDeg)};
        s.view = {float(std::stod(m[3]) / kDeg), float(std::stod(m[4]) / kDeg)};
        out.push_back(s);
    }
    if (out.empty()) throw UserError(dir + ": no images named tl{θ}_pl{φ}_tv{θ}_pv{φ}.{png,exr,jpg} (or give --index)");
    std::sort(out.begin(), out.end(), [](const auto &a, const auto &b) { return a.path < b.path; });
    return out;
}

std::vector<ImageSetEntry> ReadImageSetIndex(const std::string &indexPath) {
    std::ifstream in(indexPath);
    if (!in) throw UserError(indexPath + ": cannot open the index");
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception &e) {
        throw UserError(indexPath + ": not JSON: " + e.what());
    }
    if (!j.is_object() || !j.contains("images") || !j["images"].is_array())
        throw UserError(indexPath + ": expected {\"images\": [{\"file\": ..., \"light\": [θ, φ], \"view\": [θ, φ]}, ...]}");
    const std::filesystem::path base = std::filesystem::path(indexPath).parent_path();
    std::vector<ImageSetEntry> out;
    for (size_t i = 0; i < j["images"].size(); ++i) {
        const auto &e = j["images"][i];
        const std::string where = indexPath + ": images[" + std::to_string(i) + "]";
        auto dir = [&](const char *key) {
            if (!e.contains(key) || !e[key].is_array() || e[key].size() != 2 || !e[key][0].is_number() || !e[key][1].is_number())
                throw UserError(where + ": \"" + key + "\" must be [θ, φ] in degrees");
            return BtfDirection{float(e[key][0].get<double>() / kDeg), float(e[key][1].get<double>() / kDeg)};
        };
        if (!e.is_object() || !e.contains("file") || !e["file"].is_string()) throw UserError(where + ": \"file\" missing");
        std::filesystem::path f = e["file"].get<std::string>();
        out.push_back({(f.is_absolute() ? f : base / f).string(), dir("light"), dir("view")});
    }
    if (out.empty()) throw UserError(indexPath + ": the index lists no images");
    return out;
}

CompressedImageSet CompressImageSet(const std::vector<ImageSetEntry> &images, const std::vector<uint32_t> &components,
                                    float mmPerTexel, const std::function<void(int)> &progress) {
    if (components.size() != 3) throw UserError("--components: expected three numbers (Y, U, V)");
    // The light and view directions, each sorted by (θ, φ), and the grid they must fill.
    std::map<long long, BtfDirection> lights, views;
    for (const auto &e : images) lights.emplace(Key(e.light), e.light), views.emplace(Key(e.view), e.view);
    std::map<long long, int> li, vi;
    CompressedImageSet out;
    BtfFile &b = out.btf;
    for (auto &[k, d] : lights) li[k] = int(b.lights.size()), b.lights.push_back(d);
    for (auto &[k, d] : views) vi[k] = int(b.views.size()), b.views.push_back(d);
    const uint32_t nL = uint32_t(b.lights.size()), nV = uint32_t(b.views.size()), rows = nL * nV;
    std::vector<const ImageSetEntry *> grid(rows, nullptr);
    for (const auto &e : images) {
        const ImageSetEntry *&slot = grid[size_t(vi[Key(e.view)]) * nL + li[Key(e.light)]];
        if (slot) throw UserError(e.path + ": the same light and view as " + slot->path);
        slot = &e;
    }
    for (uint32_t v = 0; v < nV; ++v)
        for (uint32_t l = 0; l < nL; ++l)
            if (!grid[size_t(v) * nL + l])
                throw UserError("no image for light (" + Deg(b.lights[l].theta) + ", " + Deg(b.lights[l].phi) + ") and view (" +
                                Deg(b.views[v].theta) + ", " + Deg(b.views[v].phi) + ") degrees: every light needs every view");
    const RgbImage first = ReadRgb(grid[0]->path);
    const uint32_t cols = uint32_t(first.w) * first.h;
    std::vector<uint32_t> k(3);
    for (int c = 0; c < 3; ++c) k[c] = std::min(components[c], std::min(rows, cols));
    int passes = 0;
    uint32_t last = ~0u;
    MatrixRows source = [&](uint32_t row, std::vector<std::vector<float>> &values) {
        if (row == 0 && progress) progress(++passes);
        const RgbImage im = row == 0 && last == ~0u ? first : ReadRgb(grid[row]->path);
        last = row;
        if (uint32_t(im.w) * im.h != cols || im.w != first.w)
            throw UserError(grid[row]->path + ": " + std::to_string(im.w) + "x" + std::to_string(im.h) + ", the first image (" +
                            grid[0]->path + ") is " + std::to_string(first.w) + "x" + std::to_string(first.h));
        for (uint32_t t = 0; t < cols; ++t) {
            float d[3];
            EncodeColorModel11(RGB(im.rgb[t * 3], im.rgb[t * 3 + 1], im.rgb[t * 3 + 2]), d);
            for (int c = 0; c < 3; ++c) values[c][t] = d[c];
        }
    };
    auto factors = FactoriseStreamingSvd(source, rows, cols, k, 2, 17);
    b.width = uint32_t(first.w);
    b.height = uint32_t(first.h);
    b.colorModel = 11;
    b.meta.ppmm = mmPerTexel > 0 ? 1 / mmPerTexel : 0;
    b.meta.measurementSetup = "bendrt btf compress";
    for (int c = 0; c < 3; ++c) {
        out.relativeError[c] = factors[c].relativeError;
        b.channels.push_back(std::move(factors[c].factors));
    }
    return out;
}

std::vector<std::string> ExportImageSet(const DfmfBtf &btf, const std::string &dir, const std::vector<int> &lights,
                                        const std::vector<int> &views) {
    auto all = [](int n) {
        std::vector<int> v(n);
        for (int i = 0; i < n; ++i) v[i] = i;
        return v;
    };
    const std::vector<int> L = lights.empty() ? all(btf.NumLights()) : lights, V = views.empty() ? all(btf.NumViews()) : views;
    for (int l : L)
        if (l < 0 || l >= btf.NumLights()) throw UserError("--lights: " + std::to_string(l) + " is not a light index (0.." + std::to_string(btf.NumLights() - 1) + ")");
    for (int v : V)
        if (v < 0 || v >= btf.NumViews()) throw UserError("--views: " + std::to_string(v) + " is not a view index (0.." + std::to_string(btf.NumViews() - 1) + ")");
    std::filesystem::create_directories(dir);
    std::vector<std::string> written;
    const int w = btf.Width(), h = btf.Height();
    std::vector<float> px(size_t(w) * h * 3);
    for (int v : V)
        for (int l : L) {
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    RGB c = btf.Sample(l, v, x, y);
                    float *p = &px[(size_t(y) * w + x) * 3];
                    p[0] = c.r, p[1] = c.g, p[2] = c.b;
                }
            std::string path = (std::filesystem::path(dir) / BonnImageName(btf.File().lights[l], btf.File().views[v], "exr")).string();
            WriteFloatImage(path, w, h, 3, px.data(), {}, btf.MmPerTexel());
            written.push_back(path);
        }
    return written;
}

}  // namespace bendrt
