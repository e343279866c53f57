// Chi-square goodness-of-fit harness for direction sampling (pbrt-v4 / Mitsuba style):
// a theta x phi histogram of ~10^6 samples against the pdf integrated over each cell,
// cells with expected count < 5 pooled, significance 0.01 with Sidak correction.
// Hard failures (reported before the statistic): samples outside the sphere, non-finite or
// negative pdfs, a pdf integral above 1.1, samples in zero-pdf cells, Sample_f/PDF/f disagreeing.
#pragma once
#include <functional>
#include <optional>
#include <string>

#include "core/vecmath.h"

namespace bendrt::test {

struct DirectionSample {
    Vector3f w;
    float pdf;  // as returned by the sampler
};

struct Chi2Result {
    bool passed = false;
    std::string message;  // why it failed, with both histograms
    double pValue = 0;
    double pdfIntegral = 0;
};

// `sample` draws one direction from (u0, u) or nullopt (allowed: absorbed/failed samples);
// `pdf` evaluates the density of any direction. Numbers as pbrt: 10 theta x 20 phi cells.
Chi2Result Chi2Test(const std::function<std::optional<DirectionSample>(float, Point2f)> &sample,
                    const std::function<float(const Vector3f &)> &pdf, int sampleCount = 1000000,
                    int numTests = 1, int thetaRes = 10, int phiRes = 20);

// For stochastic BSDFs (a layered random walk), whose samples carry path weights and whose pdf
// is only an estimate: the mean sample weight f cos / pdf falling in each cell against the cell
// integral of f cos by jittered quadrature (f may itself be a Monte Carlo estimate). Both
// sides' variances are estimated; per-cell z-scores are summed to a chi-square statistic
// (cells with fewer than 100 samples pooled) and tested at 0.01 with Sidak correction.
struct WeightedSample {
    Vector3f w;
    double weight;  // f |cos| / pdf
};
struct Chi2WeightResult {
    bool passed = false;
    std::string message;
    double pValue = 0;
    double sampledAlbedo = 0, integratedAlbedo = 0;  // sum over all cells of each side
};
Chi2WeightResult Chi2WeightTest(const std::function<std::optional<WeightedSample>(float, Point2f)> &sample,
                                const std::function<double(const Vector3f &)> &fCos, int sampleCount = 1000000,
                                int pointsPerCell = 64, int numTests = 1, int thetaRes = 10, int phiRes = 20);

// Regularized upper incomplete gamma Q(a, x): the chi-square survival function is Q(dof/2, x/2).
double GammaQ(double a, double x);

}  // namespace bendrt::test
