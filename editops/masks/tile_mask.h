// From a lattice and a per-texel alpha to one mask that repeats with the pattern (thesis
// 3.3.6-3.3.8). Every lattice cell is resampled into an S x S square (S the longest edge of a
// complete cell, a projective map from the square to the cell's four vertices; complete: its
// four vertices matched on the map and its edges within 0.5-1.5x the basis vectors): the model
// tile is the complete cell with the least summed Euclidean distance to all others on the
// pattern plane (Eq. 3.12); the optical flow from the model tile to each cell, sampled on a control grid and
// smoothed by a regularised thin-plate spline (OpenCV shape), warps each cell's alpha into the
// model tile; their mean is the average tile mask. Recombination warps it back into every cell
// (complete or cut by the map's border) and back through the cell's projective map.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "editops/masks/lattice_detection.h"

namespace bendrt {

enum class FlowMethod { DIS, DeepFlow, Farneback, DualTVL1 };
const char *FlowMethodName(FlowMethod m);

struct TileMaskOptions {
    FlowMethod flow = FlowMethod::DeepFlow;  // the most accurate on cells (bench/mask_bench.cpp)
    int controlGrid = 7;             // TPS control points per side
    double tpsRegularisation = 50;   // OpenCV's TPS regularisation (texel^2 units)
};

// The lattice has too few complete cells inside the map to build a model tile: like finding no
// lattice at all, a reason for pushpins to fall back to the SVM (other failures are errors).
class TooFewLatticeCells : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct TileMaskResult {
    int tileSize = 0, tiles = 0, completeTiles = 0, modelTile = -1;
    std::vector<float> modelLightness;  // S x S
    std::vector<float> averageMask;     // S x S
    std::vector<float> alpha;           // width x height, the recombined mask
    size_t uncovered = 0;               // texels no cell covered (they keep the input alpha)
};

// Dense optical flow from a to b (S x S, 8-bit grey): b(p + f(p)) ~ a(p); 2 floats per pixel.
std::vector<float> OpticalFlow(const std::vector<uint8_t> &a, const std::vector<uint8_t> &b, int size, FlowMethod m);

TileMaskResult BuildTileMask(const Lattice &lattice, const std::vector<float> &lightness, const std::vector<float> &alpha,
                             int width, int height, const TileMaskOptions &options);

}  // namespace bendrt
