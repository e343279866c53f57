// The lattice of a near-regular texture (thesis 3.3.5). Base vectors and a seed come from the
// pushpin response: its peaks are the translates of the puncture, and the two most frequent
// short differences between neighbouring peaks (clustered, then Gauss-reduced to the shortest
// basis) are t1, t2; the seed is the peak at the puncture. The lattice then grows outwards from
// the seed ring by ring; each new vertex is predicted from its placed neighbours by their
// local translation (so it follows bulges and folds instead of the global basis) and placed at
// the best observation near the prediction: normalised cross-correlation with the seed tile on
// the combined map (lightness + pushpin response), minus a penalty on the distance. (Adding
// the response to the observation as well was measured worse: its peaks are ~1.5 texels wide.) Finally every vertex is refined
// jointly with its neighbours by iterated conditional modes under a second-difference
// smoothness term (neighbouring translations alike), our deterministic stand-in for
// Park et al.'s mean-shift belief propagation: the same energy (observation + pairwise
// translation consistency), a different optimiser. Vertices outside the map are extrapolated.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace bendrt {

struct LatticePoint {
    float x = 0, y = 0;
};

struct Lattice {
    LatticePoint t1, t2;  // base vectors (texels), the reduced basis, det(t1, t2) > 0
    int i0 = 0, j0 = 0, ni = 0, nj = 0;  // vertex (i, j) for i in [i0, i0 + ni), j in [j0, j0 + nj)
    std::vector<LatticePoint> vertex;    // ni * nj, index (j - j0) * ni + (i - i0); (0, 0) is the seed
    std::vector<char> matched;           // placed on an observation (inside the map), not extrapolated
    int peaks = 0;                       // pushpin peaks used for the basis
    bool fromPeriods = false;            // the basis came from the autocorrelation periods
    const LatticePoint &At(int i, int j) const { return vertex[size_t(j - j0) * ni + (i - i0)]; }
    bool Matched(int i, int j) const { return matched[size_t(j - j0) * ni + (i - i0)]; }
};

struct LatticeOptions {
    float peakThreshold = 0.4f;  // of the response at the seed
    int icmSweeps = 4;
    float searchFraction = 0.3f;  // search radius / shortest base vector
    float smoothness = 1.f;       // weight of the distance penalty (observation units at the search radius)
};

// `response` is the pushpin response (any scale; normalised by its value at the puncture),
// `combined` the map the vertices are matched on (pattern plane + response). Returns nullopt
// with a reason when there is no repetition: fewer than 5 peaks or no two independent
// translations. `periods` (may be null): the two autocorrelation periods of the pattern plane.
// Where the peaks' basis does not span the same lattice as theirs (a vector of either is not
// within 0.2 of an integer combination of the other's), some peaks sit at translations that
// are not periods of the pattern (a running bond's half-brick shift
// matches its courses but not its joints; a strong bulge shears the neighbours) and the basis
// is taken from the periods instead, refined to the mean of the peak differences near each
// (Lattice::fromPeriods).
std::optional<Lattice> DetectLattice(const std::vector<float> &response, const std::vector<float> &combined, int width,
                                     int height, int px, int py, const LatticeOptions &options, std::string *whyNot,
                                     const LatticePoint *periods = nullptr);

}  // namespace bendrt
