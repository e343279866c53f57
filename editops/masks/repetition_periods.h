// The two shortest independent repetition periods of a plane from its autocorrelation (FFTW,
// zero-padded, normalised by the overlap so that distant lags are not damped): the shortest
// lag whose autocorrelation is a local maximum over a 7 x 7 window, at least `threshold` of
// lag 0 and at least 0.7 of the strongest such maximum (a partial match, such as a running
// bond shifted by one course, is not a period), then the shortest such lag at more than 30
// degrees to it (Liu, Collins & Tsin 2004
// rank peaks by their region of dominance; the window is ours). Sizes the pushpin's nailhead:
// one period of the pattern, so that it matches only at the pattern's translations.
#pragma once
#include <optional>
#include <vector>

#include "editops/masks/lattice_detection.h"

namespace bendrt {

struct RepetitionPeriods {
    LatticePoint p1, p2;
    float value1 = 0, value2 = 0;  // normalised autocorrelation at each
};

std::optional<RepetitionPeriods> EstimateRepetitionPeriods(const std::vector<float> &plane, int width, int height,
                                                           float threshold = 0.2f);

}  // namespace bendrt
