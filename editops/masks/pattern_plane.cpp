#include "editops/masks/pattern_plane.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <stdexcept>

#include "editops/masks/texel_descriptors.h"

namespace bendrt {

const std::vector<std::string> &PatternSourceKeywords() {
    static const std::vector<std::string> k = {"auto", "lightness", "pca", "svm"};
    return k;
}

namespace {

std::vector<float> Standardised(std::vector<float> v) {
    Standardise(v);
    return v;
}

// The first principal component of the standardised planes (Eigen's symmetric eigensolver on
// their correlation matrix), projected per texel.
std::vector<float> FirstPrincipalComponent(const std::vector<std::vector<float>> &planes) {
    const int c = int(planes.size());
    const size_t n = planes.front().size();
    Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(c, c);
    for (int a = 0; a < c; ++a)
        for (int b = a; b < c; ++b) {
            double s = 0;
            for (size_t i = 0; i < n; ++i) s += double(planes[a][i]) * planes[b][i];
            cov(a, b) = cov(b, a) = s / n;
        }
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(cov);
    Eigen::VectorXd v = eig.eigenvectors().col(c - 1);  // largest eigenvalue last
    std::vector<float> out(n, 0.f);
    for (int a = 0; a < c; ++a)
        for (size_t i = 0; i < n; ++i) out[i] += float(v[a]) * planes[a][i];
    return out;
}

bool Constant(const std::vector<float> &standardised) {
    return std::all_of(standardised.begin(), standardised.end(), [](float x) { return x == 0.f; });
}

}  // namespace

std::vector<PatternCandidate> PatternCandidates(const MaskMaterial &m, const std::vector<float> &svmAlpha) {
    std::vector<PatternCandidate> c;
    c.push_back({"lightness", Standardised(m.lightness)});
    std::vector<std::vector<float>> features;
    for (int p = 0; p < m.features.NumPlanes(); ++p) {
        auto pl = m.features.Plane(p);
        std::vector<float> s = Standardised(std::vector<float>(pl.begin(), pl.end()));
        if (!Constant(s)) features.push_back(s);
        c.push_back({m.features.PlaneName(p), std::move(s)});
    }
    for (const auto &[name, plane] : m.patternPlanes) c.push_back({name, Standardised(plane)});
    if (!features.empty()) c.push_back({"pca", Standardised(FirstPrincipalComponent(features))});
    if (!svmAlpha.empty()) c.push_back({"svm", Standardised(svmAlpha)});
    return c;
}

std::optional<PatternChoice> ChoosePatternPlane(const std::vector<PatternCandidate> &candidates, const std::string &source,
                                                int w, int h, std::string *whyNot) {
    const bool automatic = source == "auto";
    std::vector<const PatternCandidate *> tryThese;
    for (const auto &c : candidates)
        if (automatic || c.name == source) tryThese.push_back(&c);
    if (tryThese.empty()) {
        std::string names;
        for (const auto &c : candidates) names += ", " + c.name;
        throw std::invalid_argument("pattern \"" + source + "\": no such plane (auto" + names + ")");
    }
    PatternChoice best;
    float bestStrength = 0;
    const PatternCandidate *winner = nullptr;
    for (const PatternCandidate *c : tryThese) {
        std::optional<RepetitionPeriods> p;
        if (!Constant(c->plane)) p = EstimateRepetitionPeriods(c->plane, w, h);
        const float strength = p ? std::min(p->value1, p->value2) : 0.f;
        best.tried.push_back({c->name, strength});
        if (p && strength > bestStrength) bestStrength = strength, winner = c, best.periods = *p;
    }
    if (!winner) {
        if (whyNot)
            *whyNot = automatic ? "no repetition found in any of its " + std::to_string(tryThese.size()) +
                                      " planes (the lightness, every feature, the height, their PCA, the SVM's alpha)"
                                : "no repetition found in the plane \"" + source + "\"";
        return std::nullopt;
    }
    best.name = winner->name;
    best.plane = winner->plane;
    return best;
}

}  // namespace bendrt
