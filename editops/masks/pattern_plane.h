// Which plane carries the repetition (thesis Ch. 3 intro: "it suffices if one of the material's
// channels bears a near-regular pattern"). The periods, the pushpin, the lattice and the optical
// flow all work on one plane. The candidates are the lightness, every descriptor feature plane
// (an SVBRDF's R_d, R_s, exponents and normals; a BTF's eigen-texture coefficients), the
// material's extra pattern planes (an SVBRDF's height), the first principal component of the
// standardised features, and the SVM's alpha (what the strokes say the pattern is). "auto"
// takes the candidate whose two repetition periods are strongest: the larger lesser normalised
// autocorrelation peak, ties to the earlier candidate (the lightness first, the thesis' choice).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "editops/masks/mask_material.h"
#include "editops/masks/repetition_periods.h"

namespace bendrt {

struct PatternCandidate {
    std::string name;          // "lightness", a feature or pattern plane's name, "pca" or "svm"
    std::vector<float> plane;  // standardised (mean 0, deviation 1)
};

struct PatternChoice {
    std::string name;
    std::vector<float> plane;  // standardised
    RepetitionPeriods periods;
    // Each candidate tried, with the strength of its periods (0: none found), in order.
    std::vector<std::pair<std::string, float>> tried;
};

// Every candidate (svmAlpha may be empty: then no "svm" candidate).
std::vector<PatternCandidate> PatternCandidates(const MaskMaterial &material, const std::vector<float> &svmAlpha);

// Why `source` names no pattern plane of pushpins on this material (the message lists the ones
// it has), or nullopt when it does: what the front ends check before any work is done.
std::optional<std::string> PatternSourceError(const MaskMaterial &material, const std::string &source);

// `source` is "auto" or a candidate's name. Returns nullopt, with a reason, when the named
// candidate (or, for "auto", every candidate) shows no two independent periods; throws
// std::invalid_argument naming the candidates when `source` names none of them.
std::optional<PatternChoice> ChoosePatternPlane(const std::vector<PatternCandidate> &candidates, const std::string &source,
                                                int width, int height, std::string *whyNot);

}  // namespace bendrt
