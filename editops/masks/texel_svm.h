// The classification step of the stroke-driven masks (thesis 3.3.2): a libsvm C-SVC with an
// RBF kernel trained on the stroke texels' descriptors, (C, gamma) chosen by grid search with
// 5-fold cross-validation over libsvm's grid.py grid (log2 C = -5, -3, ..., 15;
// log2 gamma = 3, 1, ..., -15) scored by balanced accuracy, ties (separable strokes tie at 1
// over much of the grid) to the least held-out hinge loss, class weights balancing unequal
// stroke areas, Platt probabilities; the foreground probability of every texel is alpha_svm.
//
// The kernel is handed to libsvm precomputed (Eigen products, one Gram matrix per gamma): the
// 110 x 5 trainings then cost milliseconds each instead of a sparse 450-dimensional dot product
// per kernel entry. Folds are our own (a seeded split), so the grid runs in parallel and the
// result is the same for a seed on every run; libsvm's Platt scaling draws its folds with
// rand(), seeded by us right before the final training.
#pragma once
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "editops/masks/stroke_labels.h"
#include "editops/masks/texel_descriptors.h"

struct svm_model;
struct svm_node;

namespace bendrt {

struct SvmOptions {
    uint64_t seed = 1;
    int maxSamplesPerClass = 400;  // stroke texels beyond this are subsampled (seeded)
    int folds = 5;
};

class TexelSvm {
  public:
    TexelSvm(const TexelDescriptors &descriptors, const StrokeLabels &strokes, const SvmOptions &options);
    ~TexelSvm();
    TexelSvm(const TexelSvm &) = delete;
    TexelSvm &operator=(const TexelSvm &) = delete;

    double C() const { return c_; }
    double Gamma() const { return gamma_; }
    double CrossValidationAccuracy() const { return cvAccuracy_; }  // balanced, at (C, gamma)
    int NumTrainingSamples() const { return int(samples_.rows()); }
    int NumSupportVectors() const;

    // Foreground probability of descriptor rows (Eigen kernel products, Platt sigmoid).
    std::vector<float> ForegroundProbability(const Eigen::MatrixXf &rows) const;
    // The same for one row through libsvm's own svm_predict_probability (tests compare the two).
    double LibsvmForegroundProbability(const Eigen::VectorXf &row) const;
    // alpha_svm of every texel, raster order.
    std::vector<float> Alpha(const TexelDescriptors &descriptors) const;

  private:
    Eigen::MatrixXf Kernel(const Eigen::MatrixXf &a, double gamma) const;  // K(a_i, samples_j)
    // The constructor's steps, in order.
    std::vector<int> StratifiedFolds(int folds, std::mt19937_64 &rng) const;
    void SelectParameters(const std::vector<int> &fold, int folds, double wFg, double wBg);
    void TrainModel(uint64_t seed, double wFg, double wBg);
    Eigen::MatrixXf samples_;      // training descriptors, one row each
    std::vector<double> labels_;   // +1 / -1
    double c_ = 0, gamma_ = 0, cvAccuracy_ = 0;
    std::vector<svm_node> nodes_;  // the final problem's precomputed rows (the model points into them)
    std::vector<svm_node *> rows_;
    svm_model *model_ = nullptr;
    Eigen::VectorXf svCoef_;
    Eigen::MatrixXf svRows_;
    double rho_ = 0, probA_ = 0, probB_ = 0;
    int firstLabel_ = 1;
};

}  // namespace bendrt
