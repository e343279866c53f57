// Pushpins (thesis 3.1, 3.3.3-3.3.4): a filter X over the nailhead (a square of edge n around
// the puncture) whose convolution with the texture T gives a Gaussian spike at the puncture,
// found as the regularised deconvolution of Eq. 3.7:
//     X = argmin_W  sum_{o in nailhead} |(W * T)(o) - G_sigma(o - puncture)|^2 + lambda |Laplace W|^2
// (W * T)(o) = sum_d W(d) T(o - d) with d over [-h, h]^2, the texture continued by its own
// texels around the nailhead (Eq. 3.6, not by zeros), T outside the map reflected. Solved by
// Eigen's conjugate gradients on the normal equations with a matrix-free operator whose
// products are FFTW convolutions. Convolving the whole texture with X (FFTW) gives the pushpin
// response: ~1 wherever the texture repeats the nailhead's content, a "global repetition
// detector" that guides the lattice.
#pragma once
#include <vector>

#include "editops/masks/stroke_labels.h"

namespace bendrt {

struct PushpinOptions {
    double sigma = 1.5;        // texels, of the Gaussian target
    double smoothness = 0.2;   // lambda relative to the data term's mean diagonal / the Laplacian's
    int maxEdge = 129;         // nailhead edge limit (texels, odd)
    int iterations = 400;      // conjugate-gradient limit
};

struct Pushpin {
    int px = 0, py = 0;          // puncture (texel)
    int half = 0;                // nailhead [-half, half]^2
    std::vector<float> weights;  // (2 half + 1)^2, row-major, offset (-half, -half) first
    int iterations = 0;
    double relativeResidual = 0;  // |A x - g| / |g| of the data term at the solution
};

// `plane` is the (standardised) lightness, row-major width x height. The puncture is the mean
// stroke position, the nailhead the smallest square about it covering every stroke texel (both
// classes), clipped to `periodEdge` (one repetition period: a nailhead spanning several cells
// matches the deformed neighbours worse) and to [9, options.maxEdge] texels.
Pushpin SolvePushpin(const std::vector<float> &plane, int width, int height, const StrokeLabels &strokes,
                     int periodEdge, const PushpinOptions &options);
Pushpin SolvePushpinAt(const std::vector<float> &plane, int width, int height, int px, int py, int half,
                       const PushpinOptions &options);

// (X * T)(q) for every texel q (the map continued by reflection), row-major.
std::vector<float> PushpinResponse(const Pushpin &pin, const std::vector<float> &plane, int width, int height);

// The response's peak within 3 texels of the puncture (px, py): its scale, 1 where the
// deconvolution met its Gaussian exactly; <= 0 when the pushpin does not respond to itself.
float ResponseAtPuncture(const std::vector<float> &response, int width, int height, int px, int py);

}  // namespace bendrt
