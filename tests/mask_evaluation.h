// The stroke-mask evaluation whose table is the README's (stroke_mask_eval_test.cpp checks the
// README against what it measures; scripts/readme-tables.sh writes the table from the same
// cases). Each case is a material with a ground-truth mask and strokes drawn from it that never
// touch the other class: matgen sets, among them sets our own pipeline's assumptions do not
// describe (per-texel noise, a shaded non-linear boundary, contrast in one non-colour channel,
// strong deformation), and one photograph.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "editops/masks/mask_material.h"
#include "editops/masks/stroke_labels.h"
#include "materials/procedural/near_regular_pattern.h"
#include "materials/svbrdf_maps.h"

namespace bendrt::test {

// What the thesis' claim (pushpins beats both baselines on a near-regular material) expects.
enum class MaskClaim { Beats, FallsBack, Reported };

struct MaskEvalCase {
    std::string set, pattern, variant;  // the README row's first three columns
    MatgenOptions options;              // matgen cases
    bool photo = false;                 // the skimage brick photograph instead of matgen
    MaskClaim claim = MaskClaim::Beats;
    bool areaShare = true;              // pushpins' boundary step (StrokeMaskOptions::areaShare)
};

struct MaskEvalMaterial {
    MaskMaterial material;
    std::vector<float> truth;
    StrokeLabels strokes;
};

struct MaskEvalRow {
    double iou[3] = {}, mae[3] = {};  // indexed by StrokeMaskMethod
    bool fellBack = false;
    std::string patternPlane;  // pushpins' pattern plane ("" when it fell back)
};

std::vector<MaskEvalCase> MaskEvaluationCases();
std::string CaseLabel(const MaskEvalCase &c);  // "set / pattern / variant"
MaskEvalMaterial MakeEvalMaterial(const MaskEvalCase &c);
MaskEvalRow EvaluateMasks(const MaskEvalMaterial &m, bool areaShare);
std::string MarkdownRow(const MaskEvalCase &c, const MaskEvalRow &r);

// A README cell "0.9967 / 0.0036" as {IoU, MAE} (the tables: test::ReadmeTable, test_util.h).
std::pair<double, double> IouMaePair(const std::string &cell);

// The photograph (grey, linear, 512^2) and the brick mask constructed from it (1 = brick).
std::string BrickPhotoPath();
std::vector<float> BrickPhotoTruth(const std::vector<float> &linear, int width, int height);
// The photograph as an SVBRDF: R_d 0.8 of its linear grey, R_s 0.04, exponents 20.
SvbrdfMaps BrickPhotoSvbrdf();

}  // namespace bendrt::test
