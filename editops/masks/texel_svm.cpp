#include "editops/masks/texel_svm.h"

#include <libsvm/svm.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <numeric>
#include <random>
#include <stdexcept>

namespace bendrt {

namespace {

void Silent(const char *) {}

// Seeded subsample of at most n indices, kept in ascending order.
std::vector<int> Subsample(const std::vector<int> &all, int n, std::mt19937_64 &rng) {
    if (int(all.size()) <= n) return all;
    std::vector<int> v = all;
    for (int i = 0; i < n; ++i) {
        std::uniform_int_distribution<size_t> d(size_t(i), v.size() - 1);
        std::swap(v[size_t(i)], v[d(rng)]);
    }
    v.resize(size_t(n));
    std::sort(v.begin(), v.end());
    return v;
}

// libsvm rows of a precomputed kernel: row i = [0: i+1, 1: K(i,0), ..., l: K(i,l-1), -1].
void PrecomputedRows(const Eigen::MatrixXf &k, std::vector<svm_node> *nodes, std::vector<svm_node *> *rows) {
    const int l = int(k.rows());
    nodes->assign(size_t(l) * (l + 2), svm_node{});
    rows->resize(size_t(l));
    for (int i = 0; i < l; ++i) {
        svm_node *r = &(*nodes)[size_t(i) * (l + 2)];
        r[0] = {0, double(i + 1)};
        for (int j = 0; j < l; ++j) r[j + 1] = {j + 1, double(k(i, j))};
        r[l + 1] = {-1, 0};
        (*rows)[size_t(i)] = r;
    }
}

svm_parameter Parameters(double c, bool probability, double weightFg, double weightBg, int *labels, double *weights) {
    svm_parameter p{};
    p.svm_type = C_SVC;
    p.kernel_type = PRECOMPUTED;
    p.C = c;
    p.eps = 1e-3;
    p.cache_size = 100;
    p.shrinking = 1;
    p.probability = probability;
    labels[0] = 1;
    labels[1] = -1;
    weights[0] = weightFg;
    weights[1] = weightBg;
    p.nr_weight = 2;
    p.weight_label = labels;
    p.weight = weights;
    return p;
}

}  // namespace

Eigen::MatrixXf TexelSvm::Kernel(const Eigen::MatrixXf &a, double gamma) const {
    return (SquaredDistances(a, samples_).array() * float(-gamma)).exp().matrix();
}

TexelSvm::TexelSvm(const TexelDescriptors &desc, const StrokeLabels &strokes, const SvmOptions &o) {
    static std::once_flag quiet;
    std::call_once(quiet, [] { svm_set_print_string_function(Silent); });
    std::mt19937_64 rng(o.seed);
    std::vector<int> fg = Subsample(strokes.foreground, o.maxSamplesPerClass, rng);
    std::vector<int> bg = Subsample(strokes.background, o.maxSamplesPerClass, rng);
    std::vector<int> texels = fg;
    texels.insert(texels.end(), bg.begin(), bg.end());
    labels_.assign(fg.size(), 1.0);
    labels_.resize(texels.size(), -1.0);
    samples_ = desc.Rows(texels);
    const int l = int(texels.size());
    // Balanced classes: each class weighs half of the total.
    const double wFg = 0.5 * l / fg.size(), wBg = 0.5 * l / bg.size();
    SelectParameters(StratifiedFolds(o.folds, rng), o.folds, wFg, wBg);
    TrainModel(o.seed, wFg, wBg);
}

// Folds: a seeded permutation dealt round-robin, stratified by class.
std::vector<int> TexelSvm::StratifiedFolds(int folds, std::mt19937_64 &rng) const {
    const int l = int(labels_.size());
    std::vector<int> fold(static_cast<size_t>(l));
    for (int cls = 0; cls < 2; ++cls) {
        std::vector<int> idx;
        for (int i = 0; i < l; ++i)
            if ((labels_[size_t(i)] > 0) == (cls == 0)) idx.push_back(i);
        std::shuffle(idx.begin(), idx.end(), rng);
        for (size_t k = 0; k < idx.size(); ++k) fold[size_t(idx[k])] = int(k % size_t(folds));
    }

    return fold;
}

// (C, gamma) by grid search over 2^-5..2^15 x 2^3..2^-15, scored by the balanced accuracy of the
// cross-validation over `fold`, ties broken by its hinge loss.
void TexelSvm::SelectParameters(const std::vector<int> &fold, int folds, double wFg, double wBg) {
    const int l = int(labels_.size());
    std::vector<double> log2C, log2G;
    for (int c = -5; c <= 15; c += 2) log2C.push_back(c);
    for (int g = 3; g >= -15; g -= 2) log2G.push_back(g);
    std::vector<double> score(log2C.size() * log2G.size(), 0), hinge(score.size(), 0);
    tbb::parallel_for(size_t(0), log2G.size(), [&](size_t gi) {
        Eigen::MatrixXf k = Kernel(samples_, std::exp2(log2G[gi]));
        std::vector<svm_node> nodes;
        std::vector<svm_node *> rows;
        PrecomputedRows(k, &nodes, &rows);
        tbb::parallel_for(size_t(0), log2C.size(), [&](size_t ci) {
            double correct[2] = {0, 0}, total[2] = {0, 0}, loss[2] = {0, 0};
            for (int f = 0; f < folds; ++f) {
                std::vector<svm_node *> x;
                std::vector<double> y;
                for (int i = 0; i < l; ++i)
                    if (fold[size_t(i)] != f) {
                        x.push_back(rows[size_t(i)]);
                        y.push_back(labels_[size_t(i)]);
                    }
                svm_problem prob{int(x.size()), y.data(), x.data()};
                int wl[2];
                double wv[2];
                svm_parameter p = Parameters(std::exp2(log2C[ci]), false, wFg, wBg, wl, wv);
                svm_model *m = svm_train(&prob, &p);
                for (int i = 0; i < l; ++i)
                    if (fold[size_t(i)] == f) {
                        int cls = labels_[size_t(i)] > 0 ? 0 : 1;
                        total[cls] += 1;
                        double f = 0;
                        const double predicted = svm_predict_values(m, rows[size_t(i)], &f);
                        correct[cls] += predicted == labels_[size_t(i)];
                        // f is the decision value of label[0]: signed towards this sample's label.
                        const double yf = (m->label[0] == labels_[size_t(i)] ? 1 : -1) * f;
                        loss[cls] += std::max(0.0, 1 - yf);
                    }
                svm_free_and_destroy_model(&m);
            }
            score[gi * log2C.size() + ci] = 0.5 * (correct[0] / total[0] + correct[1] / total[1]);
            hinge[gi * log2C.size() + ci] = 0.5 * (loss[0] / total[0] + loss[1] / total[1]);
        });
    });
    // The best balanced accuracy; ties (strokes are often separable at every grid point) go to
    // the least held-out hinge loss, the SVM's own loss on samples it did not see — the
    // smoothest models classify strokes right with decision values near 0, and Platt scaling
    // then makes every texel's probability nearly the prior — then to the smaller C and gamma.
    size_t best = score.size();
    for (size_t ci = 0; ci < log2C.size(); ++ci)
        for (size_t gi = log2G.size(); gi-- > 0;) {
            size_t i = gi * log2C.size() + ci;
            if (best == score.size() || score[i] > score[best] + 1e-12 ||
                (score[i] > score[best] - 1e-12 && hinge[i] < hinge[best] - 1e-9))
                best = i;
        }
    c_ = std::exp2(log2C[best % log2C.size()]);
    gamma_ = std::exp2(log2G[best / log2C.size()]);
    cvAccuracy_ = score[best];

}

// The final model with probability estimates (Platt scaling), and its support vectors as rows.
void TexelSvm::TrainModel(uint64_t seed, double wFg, double wBg) {
    const int l = int(labels_.size());
    PrecomputedRows(Kernel(samples_, gamma_), &nodes_, &rows_);
    svm_problem prob{l, labels_.data(), rows_.data()};
    int wl[2];
    double wv[2];
    svm_parameter p = Parameters(c_, true, wFg, wBg, wl, wv);
    if (const char *err = svm_check_parameter(&prob, &p)) throw std::runtime_error(std::string("libsvm: ") + err);
    std::srand(unsigned(seed));  // libsvm's Platt scaling shuffles with rand()
    model_ = svm_train(&prob, &p);
    if (!svm_check_probability_model(model_)) throw std::runtime_error("libsvm: no probability model");
    const int nsv = model_->l;
    svCoef_.resize(nsv);
    svRows_.resize(nsv, samples_.cols());
    for (int i = 0; i < nsv; ++i) {
        svCoef_[i] = float(model_->sv_coef[0][i]);
        svRows_.row(i) = samples_.row(model_->sv_indices[i] - 1);
    }
    rho_ = model_->rho[0];
    probA_ = model_->probA[0];
    probB_ = model_->probB[0];
    firstLabel_ = model_->label[0];
}

TexelSvm::~TexelSvm() {
    if (model_) svm_free_and_destroy_model(&model_);
}

int TexelSvm::NumSupportVectors() const { return model_->l; }

std::vector<float> TexelSvm::ForegroundProbability(const Eigen::MatrixXf &rows) const {
    Eigen::VectorXf dec = (SquaredDistances(rows, svRows_).array() * float(-gamma_)).exp().matrix() * svCoef_;
    std::vector<float> p(size_t(rows.rows()));
    for (Eigen::Index i = 0; i < rows.rows(); ++i) {
        // libsvm's sigmoid_predict with its clamp to [1e-7, 1 - 1e-7]; the probability is of label[0].
        double f = (dec[i] - rho_) * probA_ + probB_;
        double first = f >= 0 ? std::exp(-f) / (1 + std::exp(-f)) : 1 / (1 + std::exp(f));
        first = std::clamp(first, 1e-7, 1 - 1e-7);
        p[size_t(i)] = float(firstLabel_ == 1 ? first : 1 - first);
    }
    return p;
}

double TexelSvm::LibsvmForegroundProbability(const Eigen::VectorXf &row) const {
    Eigen::MatrixXf k = Kernel(row.transpose(), gamma_);
    const int l = int(samples_.rows());
    std::vector<svm_node> x(size_t(l) + 2);
    x[0] = {0, 0};
    for (int j = 0; j < l; ++j) x[size_t(j) + 1] = {j + 1, double(k(0, j))};
    x[size_t(l) + 1] = {-1, 0};
    double prob[2];
    svm_predict_probability(model_, x.data(), prob);
    return model_->label[0] == 1 ? prob[0] : prob[1];
}

std::vector<float> TexelSvm::Alpha(const TexelDescriptors &desc) const {
    const int n = desc.Width() * desc.Height(), chunk = 4096;
    std::vector<float> alpha(static_cast<size_t>(n));
    tbb::parallel_for(0, (n + chunk - 1) / chunk, [&](int c) {
        int b = c * chunk, e = std::min(n, b + chunk);
        auto p = ForegroundProbability(desc.RowRange(b, e));
        std::copy(p.begin(), p.end(), alpha.begin() + b);
    });
    return alpha;
}

}  // namespace bendrt
