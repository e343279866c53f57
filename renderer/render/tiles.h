// Large frames as tiles: tile K of an N x M split is the crop window
// [tx/N, (tx+1)/N] x [ty/M, (ty+1)/M] (tx = K mod N, ty = K div N), rendered into
// OUTDIR/STEM.tile_K.exr with its data window inside the full display window. Pixels depend only
// on (pixel, sample index, seed), so the tiles assembled are bit-identical to one render.
#pragma once
#include <array>
#include <string>

namespace bendrt {

struct TileGrid {
    int nx = 1, ny = 1;
    int Count() const { return nx * ny; }
};

// "NxM" (e.g. "2x2"); throws UserError for anything else.
TileGrid ParseTileGrid(const std::string &text);
std::array<float, 4> TileCrop(const TileGrid &g, int k);
std::string TileFileName(const std::string &out, int k);
// Written completely by a render of tile k of g (renamed into place when finished).
bool CompleteTile(const std::string &path, const TileGrid &g, int k);

// Joins DIR/STEM.tile_*.exr (STEM from `out`) into `out` (+ PNG preview). Throws UserError naming
// every missing tile, or tiles of different grids or image sizes.
void AssembleTiles(const std::string &dir, const std::string &out);

}  // namespace bendrt
