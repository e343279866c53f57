// What the stroke-driven mask methods (pushpins, svm, appprop) see of a material: a stack of
// per-texel feature planes for the descriptors and one lightness plane on which the Gabor
// responses work; pushpins, the lattice and the optical flow work on whichever plane carries the
// repetition (pattern_plane.h). The renderer fills it from an
// SVBRDF (8 Ashikhmin-Shirley parameters + 2 normal components, lightness of R_d or R_s) or
// a BTF (leading eigen-texture coefficients, lightness of a frontal slice); see
// renderer/edits/stroke_mask_input.h. Pure data: the methods never see the material.
#pragma once
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "editops/texture_stack.h"

namespace bendrt {

struct MaskMaterial {
    TextureStack features;         // width x height, any number of planes (10 for an SVBRDF)
    std::vector<float> lightness;  // row-major, same size; CIE L* in [0, 100]
    std::string lightnessSource;   // what the lightness was computed from, for messages
    // Linear RGB of the diffuse colour (or what stands in for it), 3 floats per texel, for the
    // lattice drawing of --stages; may be empty.
    std::vector<float> colour;
    // Reflectance values that mix linearly with the foreground's area share within a texel
    // (Eq. 3.8), `mixtureChannels` per texel, for unmixing boundary texels
    // (boundary_area_share.h): an SVBRDF's R_d and R_s. Empty for a BTF: its shaded frontal
    // slice does not mix by area (slopes and shadows darken it).
    std::vector<float> areaMixture;
    int mixtureChannels = 0;
    // Planes that may carry the repetition without being descriptor features (pattern_plane.h):
    // an SVBRDF's height map. Named, row-major, same size.
    std::vector<std::pair<std::string, std::vector<float>>> patternPlanes;
};

// CIE 1976 lightness L* of a relative luminance Y (white = 1).
inline float LightnessFromLuminance(float y) {
    y = y < 0 ? 0 : y;
    float f = y > 216.f / 24389.f ? std::cbrt(y) : (24389.f / 27.f * y + 16.f) / 116.f;
    return 116.f * f - 16.f;
}

}  // namespace bendrt
