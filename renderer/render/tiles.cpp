#include "renderer/render/tiles.h"

#include <algorithm>
#include <filesystem>
#include <regex>

#include "core/error.h"
#include "core/file_path.h"
#include "core/image_file.h"
#include "core/parse_integer.h"
#include "renderer/film/film.h"
#include "renderer/render/render_output.h"

namespace bendrt {

namespace fs = std::filesystem;

TileGrid ParseTileGrid(const std::string &text) {
    std::smatch m;
    static const std::regex re("([0-9]+)x([0-9]+)");
    if (!std::regex_match(text, m, re)) throw UserError("--tiles: \"" + text + "\": expected NxM, e.g. 2x2");
    auto nx = ParseInteger(m[1].str()), ny = ParseInteger(m[2].str());
    if (!nx || !ny || *nx < 1 || *ny < 1 || *nx > 4096 || *ny > 4096 || *nx * *ny > 4096)
        throw UserError("--tiles: \"" + text + "\": 1x1 to 4096 tiles in all (e.g. 64x64)");
    TileGrid g{*nx, *ny};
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

namespace {
bool IsCompleteTile(const ImageFile &img, const TileGrid &g, int k) {
    return img.String("bendrt:tiles") == std::to_string(g.nx) + "x" + std::to_string(g.ny) &&
           img.String("bendrt:tile") == std::to_string(k) && img.String("bendrt:interrupted").empty();
}
}  // namespace

bool CompleteTile(const std::string &path, const TileGrid &g, int k) {
    try {
        return IsCompleteTile(ReadImageFile(path), g, k);
    } catch (const UserError &) {
        return false;
    }
}

void AssembleTiles(const std::string &dir, const std::string &out) {
    const std::string stem = fs::path(out).stem().string();
    std::vector<std::pair<int, std::string>> found;
    std::error_code ec;
    for (const auto &e : fs::directory_iterator(dir, ec)) {
        const std::string name = e.path().filename().string();
        std::smatch m;
        static const std::regex re("(.*)\\.tile_([0-9]+)\\.exr");
        if (!std::regex_match(name, m, re) || m[1] != stem) continue;
        auto k = ParseInteger(m[2].str());
        if (!k) throw UserError(e.path().string() + ": tile number out of range");
        found.push_back({*k, e.path().string()});
    }
    if (ec) throw UserError(dir + ": cannot read the directory: " + ec.message());
    if (found.empty()) throw UserError(dir + ": no tiles " + stem + ".tile_K.exr to assemble");
    std::sort(found.begin(), found.end());
    // The grid and the image size from the first tile; every other tile must agree.
    // Each tile is read once: checked here, copied below.
    std::vector<ImageFile> images;
    for (const auto &[k, path] : found) images.push_back(ReadImageFile(path));
    const ImageFile &ref = images[0];
    const std::string gridName = ref.String("bendrt:tiles");
    TileGrid g = ParseTileGrid(gridName);
    std::vector<std::string> byTile(g.Count());
    std::vector<const ImageFile *> tileImages(g.Count(), nullptr);
    for (size_t i = 0; i < found.size(); ++i) {
        const auto &[k, path] = found[i];
        if (k >= g.Count()) throw UserError(path + ": tile " + std::to_string(k) + " is not part of a " + gridName + " grid");
        if (!IsCompleteTile(images[i], g, k)) throw UserError(path + ": not a complete tile " + std::to_string(k) + " of the same " + gridName + " grid");
        byTile[k] = path;
        tileImages[k] = &images[i];
    }
    std::string missing;
    for (int k = 0; k < g.Count(); ++k)
        if (byTile[k].empty()) missing += (missing.empty() ? "" : ", ") + fs::path(TileFileName(out, k)).filename().string();
    if (!missing.empty()) throw UserError(dir + ": tiles missing: " + missing);
    ImageFile full;
    full.width = ref.fullWidth;
    full.height = ref.fullHeight;
    full.channels = ref.channels;
    full.channelNames = ref.channelNames;
    full.strings = ref.strings;
    full.floats = ref.floats;
    full.chromaticities = ref.chromaticities;
    full.strings.erase("bendrt:tile");
    full.strings.erase("bendrt:tiles");
    full.strings["bendrt:assembledFrom"] = std::to_string(g.nx) + "x" + std::to_string(g.ny) + " tiles";
    full.pixels.assign(size_t(full.width) * full.height * full.channels, 0.f);
    double seconds = 0;
    for (int k = 0; k < g.Count(); ++k) {
        const ImageFile &tile = *tileImages[k];
        if (tile.fullWidth != ref.fullWidth || tile.fullHeight != ref.fullHeight || tile.channels != ref.channels ||
            tile.String("bendrt:scene") != ref.String("bendrt:scene") || tile.String("bendrt:seed") != ref.String("bendrt:seed") ||
            tile.String("bendrt:spp") != ref.String("bendrt:spp"))
            throw UserError(byTile[k] + ": from another render than " + byTile[0] + " (size, channels, scene, seed or spp)");
        if (tile.x < 0 || tile.y < 0 || tile.x + tile.width > full.width || tile.y + tile.height > full.height)
            throw UserError(byTile[k] + ": its data window lies outside the " + std::to_string(full.width) + "x" +
                            std::to_string(full.height) + " image");
        seconds += std::atof(tile.String("bendrt:renderTimeSeconds").c_str());
        // The tile's data window, copied to the same pixels of the full image.
        for (int y = 0; y < tile.height; ++y)
            std::copy_n(&tile.pixels[size_t(y) * tile.width * tile.channels], size_t(tile.width) * tile.channels,
                        &full.pixels[(size_t(tile.y + y) * full.width + tile.x) * full.channels]);
    }
    full.strings["bendrt:renderTimeSeconds"] = std::to_string(seconds);
    WriteImageFile(out, full);
    WriteSrgbPng(WithExtension(out, ".png"), full.width, full.height, [&](int x, int y) {
        const float *p = &full.pixels[(size_t(y) * full.width + x) * full.channels];
        return RGB(p[0], p[1], p[2]);
    });
}

}  // namespace bendrt
