// Bakes a BTF from mesostructure: the height field H of an SVBRDF (in mm) becomes a periodic
// triangle mesh (3 x 3 copies so that rays leaving the tile meet its neighbours), shaded with
// the Ashikhmin-Shirley maps, and is rendered under the 151 Dome 1 light and view directions.
// For each view, orthographic rays along -v start above each texel's point of the reference
// plane (so the result is rectified to it); for each light, direct illumination of unit
// irradiance with an Embree shadow ray (masking, shadowing and parallax come from the
// geometry). The stored value includes the light's foreshortening (cosine_flag = 1). The
// result is encoded in colour model 11 and compressed per channel by a truncated SVD.
#pragma once
#include <functional>
#include <string>

#include "materials/btf/ubo2014_file.h"
#include "materials/svbrdf_maps.h"

namespace bendrt {

struct BakeOptions {
    int size = 64;                          // BTF width = height in texels
    uint32_t components[3] = {100, 51, 51}; // k for Y, U, V (clamped to the matrix rank)
    int spp = 1;                            // rays per texel (stratified jitter)
    int scalarSize = 2;                     // half, as UBO2014
    std::string exportMesh;                 // write the tile's height-field mesh as PLY
    std::function<void(int)> progress;      // called with finished views
};

struct BakeResult {
    BtfFile btf;
    double relativeError[3];  // per channel, of the SVD truncation
    uint64_t rays = 0;
};

// Throws UserError for maps without a height channel or bad options.
BakeResult BakeBtf(const SvbrdfMaps &maps, const BakeOptions &options);

}  // namespace bendrt
