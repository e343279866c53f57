// The three stroke-driven mask methods behind one call (`bendrt mask`, `Mask "..." "pushpins"`):
//   svm      alpha_svm of the classifier (thesis Fig. 3.4),
//   appprop  AppProp on the same descriptors (the thesis' baseline),
//   pushpins the thesis' pipeline (Ch. 3): descriptors -> SVM -> the plane that carries the
//            repetition (pattern_plane.h) -> pushpin on it -> lattice on it + pushpin
//            response -> model tile -> optical flow + TPS ->
//            average tile mask -> recombination -> threshold 0.5, boundary texels at their
//            area share (Eqs. 3.8-3.11, boundary_area_share.h).
// When pushpins finds no lattice (no repetition, or too few cells of it on the map) it returns the
// SVM mask, says why in `fallback` and warns; the front ends refuse such a result unless asked to
// take it (`bendrt mask --fallback svm`), and the disk cache never keeps one. Any other failure
// (optical flow, thin-plate spline, a missing libbendrt_heavy) is an error.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "editops/masks/appprop.h"
#include "editops/masks/lattice_detection.h"
#include "editops/masks/mask_material.h"
#include "editops/masks/pattern_plane.h"
#include "editops/masks/pushpin_filter.h"
#include "editops/masks/repetition_periods.h"
#include "editops/masks/stroke_labels.h"
#include "editops/masks/texel_svm.h"
#include "editops/masks/tile_mask.h"

namespace bendrt {

// The stroke methods; the mask registry's rows (renderer/edits/mask_registry.cpp) name them.
enum class StrokeMaskMethod { Pushpins, Svm, AppProp };
const char *StrokeMaskMethodName(StrokeMaskMethod m);

struct StrokeMaskOptions {
    uint64_t seed = 1;
    PushpinOptions pushpin;
    LatticeOptions lattice;
    TileMaskOptions tiles;
    AppPropOptions appprop;
    SvmOptions svm;
    float responseWeight = 2;  // pushpin response added to the standardised pattern plane for the lattice
    // The plane pushpins, the lattice and the flow work on (pattern_plane.h): "auto", "lightness",
    // "pca", "svm" or a feature or pattern plane's name.
    std::string pattern = "auto";
    // The boundary step: true unmixes boundary texels to their area share (Eq. 3.8: assumes the
    // parameters mix linearly with coverage); false keeps the recombined alpha there (Eq. 3.11).
    bool areaShare = true;
    // Called after each stage with its name, its time and a one-line summary.
    std::function<void(const std::string &stage, double seconds, const std::string &summary)> progress;
};

// Everything --stages shows; filled as far as the method got.
struct StrokeMaskStages {
    std::vector<float> svmAlpha, response, combined;  // width x height
    std::optional<Lattice> lattice;
    std::string patternPlane;                          // the candidate pushpins worked on
    int tileSize = 0;
    std::vector<float> modelTile, averageMask;  // tileSize^2
    Pushpin pushpin;
};

struct StrokeMaskResult {
    std::vector<float> alpha;  // width x height in [0, 1]
    std::vector<std::string> warnings;
    std::optional<std::string> fallback;  // pushpins only: why it found no lattice (alpha is the SVM's)
    StrokeMaskStages stages;
};

StrokeMaskResult ComputeStrokeMask(StrokeMaskMethod method, const MaskMaterial &material, const StrokeLabels &strokes,
                                   const StrokeMaskOptions &options);

// Intersection over union of alpha >= 0.5 against truth > 0.5, skipping texels whose true
// coverage is exactly 1/2 (neither class: the flat matgen mesh has whole columns of them, which
// any rounding of a correct alpha flips); and mean |alpha - truth|.
double MaskIoU(const std::vector<float> &alpha, const std::vector<float> &truth);
double MaskMeanAbsoluteError(const std::vector<float> &alpha, const std::vector<float> &truth);

}  // namespace bendrt
