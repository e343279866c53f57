#include "renderer/render/tiles.h"

#include <OpenImageIO/imagebuf.h>

#include <filesystem>
#include <regex>

#include "renderer/core/error.h"
#include "renderer/core/file_path.h"
#include "renderer/film/film.h"
#include "renderer/render/render_output.h"

namespace bendrt {

namespace fs = std::filesystem;

TileGrid ParseTileGrid(const std::string &text) {
    std::smatch m;
    static const std::regex re("([0-9]+)x([0-9]+)");
    if (!std::regex_match(text, m, re)) throw UserError("--tiles: \"" + text + "\": expected NxM, e.g. 2x2");
    TileGrid g{std::stoi(m[1]), std::stoi(m[2])};
    if (g.nx < 1 || g.ny < 1 || g.Count() > 4096) throw UserError("--tiles: " + text + ": 1x1 to 64x64");
    return g;
}

std::array<float, 4> TileCrop(const TileGrid &g, int k) {
    const int tx = k % g.nx, ty = k / g.nx;
    return {float(tx) / g.nx, float(tx + 1) / g.nx, float(ty) / g.ny, float(ty + 1) / g.ny};
}

std::string TileFileName(const std::string &out, int k) {
    fs::path p(out);
    return (p.parent_path() / (p.stem().string() + ".tile_" + std::to_string(k) + ".exr")).string();
}

bool CompleteTile(const std::string &path, const TileGrid &g, int k) {
    auto in = OIIO::ImageInput::open(path);
    if (!in) return false;
    const auto &s = in->spec();
    return s.get_string_attribute("bendrt:tiles") == std::to_string(g.nx) + "x" + std::to_string(g.ny) &&
           s.get_string_attribute("bendrt:tile") == std::to_string(k) && s.get_string_attribute("bendrt:interrupted").empty();
}

void AssembleTiles(const std::string &dir, const std::string &out) {
    const std::string stem = fs::path(out).stem().string();
    std::vector<std::pair<int, std::string>> found;
    std::error_code ec;
    for (const auto &e : fs::directory_iterator(dir, ec)) {
        const std::string name = e.path().filename().string();
        std::smatch m;
        static const std::regex re("(.*)\\.tile_([0-9]+)\\.exr");
        if (std::regex_match(name, m, re) && m[1] == stem) found.push_back({std::stoi(m[2]), e.path().string()});
    }
    if (ec) throw UserError(dir + ": cannot read the directory: " + ec.message());
    if (found.empty()) throw UserError(dir + ": no tiles " + stem + ".tile_K.exr to assemble");
    std::sort(found.begin(), found.end());
    // The grid and the image size from the first tile; every other tile must agree.
    OIIO::ImageBuf first(found[0].second);
    if (!first.init_spec(found[0].second, 0, 0)) throw UserError(found[0].second + ": cannot read: " + first.geterror());
    const OIIO::ImageSpec ref = first.spec();
    const std::string gridName = std::string(ref.get_string_attribute("bendrt:tiles"));
    TileGrid g = ParseTileGrid(gridName);
    std::vector<std::string> byTile(g.Count());
    for (auto &[k, path] : found) {
        if (k >= g.Count()) throw UserError(path + ": tile " + std::to_string(k) + " is not part of a " + gridName + " grid");
        if (!CompleteTile(path, g, k)) throw UserError(path + ": not a complete tile " + std::to_string(k) + " of the same " + gridName + " grid");
        byTile[k] = path;
    }
    std::string missing;
    for (int k = 0; k < g.Count(); ++k)
        if (byTile[k].empty()) missing += (missing.empty() ? "" : ", ") + fs::path(TileFileName(out, k)).filename().string();
    if (!missing.empty()) throw UserError(dir + ": tiles missing: " + missing);
    OIIO::ImageSpec full(ref.full_width, ref.full_height, ref.nchannels, OIIO::TypeDesc::FLOAT);
    full.channelnames = ref.channelnames;
    full.extra_attribs = ref.extra_attribs;
    full.erase_attribute("bendrt:tile");
    full.erase_attribute("bendrt:tiles");
    full.attribute("bendrt:assembledFrom", std::to_string(g.nx) + "x" + std::to_string(g.ny) + " tiles");
    OIIO::ImageBuf dst(full);
    double seconds = 0;
    for (int k = 0; k < g.Count(); ++k) {
        OIIO::ImageBuf tile(byTile[k]);
        if (!tile.read(0, 0, true, OIIO::TypeDesc::FLOAT)) throw UserError(byTile[k] + ": cannot read: " + tile.geterror());
        const auto &s = tile.spec();
        if (s.full_width != ref.full_width || s.full_height != ref.full_height || s.nchannels != ref.nchannels ||
            s.get_string_attribute("bendrt:scene") != ref.get_string_attribute("bendrt:scene") ||
            s.get_string_attribute("bendrt:seed") != ref.get_string_attribute("bendrt:seed") ||
            s.get_string_attribute("bendrt:spp") != ref.get_string_attribute("bendrt:spp"))
            throw UserError(byTile[k] + ": from another render than " + byTile[0] + " (size, channels, scene, seed or spp)");
        seconds += std::atof(s.get_string_attribute("bendrt:renderTimeSeconds").c_str());
        // The tile's data window, copied to the same pixels of the full image.
        const OIIO::ROI roi(s.x, s.x + s.width, s.y, s.y + s.height, 0, 1, 0, s.nchannels);
        std::vector<float> buf(size_t(s.width) * s.height * s.nchannels);
        if (!tile.get_pixels(roi, OIIO::TypeDesc::FLOAT, buf.data()) || !dst.set_pixels(roi, OIIO::TypeDesc::FLOAT, buf.data()))
            throw UserError(byTile[k] + ": cannot copy its pixels: " + tile.geterror() + dst.geterror());
    }
    dst.specmod().attribute("bendrt:renderTimeSeconds", std::to_string(seconds));
    fs::path od = fs::path(out).parent_path();
    if (!od.empty()) fs::create_directories(od);
    WriteAtomically(out, [&](const std::string &tmp) {
        if (!dst.write(tmp, OIIO::TypeDesc::FLOAT, "openexr")) throw UserError(out + ": cannot write: " + dst.geterror());
    });
    std::vector<float> px(size_t(full.width) * full.height * full.nchannels);
    dst.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, px.data());
    WriteSrgbPng(WithExtension(out, ".png"), full.width, full.height, [&](int x, int y) {
        const float *p = &px[(size_t(y) * full.width + x) * full.nchannels];
        return RGB(p[0], p[1], p[2]);
    });
}

}  // namespace bendrt
