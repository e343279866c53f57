// `bendrt render --coverage DIR`: which scenes under DIR bendrt loads and renders, and what
// stops the others — the survey behind the pbrt-v4 scene-collection table, rerunnable by anyone.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "core/error.h"

namespace bendrt {

struct SceneCoverage {
    std::string path;      // relative to DIR
    bool rendered = false;
    double seconds = 0;
    std::vector<std::string> blockers;  // classified errors: "material \"hair\"", "missing file", ...
    std::vector<std::string> warnings;  // classified warnings
};

struct CoverageReport {
    std::vector<SceneCoverage> scenes;
    std::map<std::string, int> blockerScenes, warningScenes;  // how many scenes each affects
    int Rendered() const;
    // The per-scene lines, then both tables sorted by scene count, then the totals.
    std::string ToString() const;
};

// Every file under `dir` named *.pbrt or *.pbrt.gz that contains WorldBegin (included
// fragments do not) is parsed, created and rendered at 1 spp on a central 10 % crop.
CoverageReport SurveyScenes(const std::string &dir, int threads);

// The blocking feature of one UserError message, from the cause its raiser recorded (unknown
// types and unused parameters by name, missing files merged); other errors by their text.
std::string ClassifyError(const std::string &message, const ErrorCause &cause);
// A warning with its location stripped and its numbers replaced by N: one row per kind.
std::string ClassifyWarning(const std::string &message);

}  // namespace bendrt
