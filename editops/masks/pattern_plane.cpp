#include "editops/masks/pattern_plane.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <stdexcept>

#include "editops/masks/texel_descriptors.h"

namespace bendrt {

namespace {

// The candidates' names, in PatternCandidates' order (pushpins always has the SVM's alpha).
std::vector<std::string> CandidateNames(const MaskMaterial &m, bool withSvm) {
    std::vector<std::string> n = {"lightness"};
    for (int p = 0; p < m.features.NumPlanes(); ++p) n.push_back(m.features.PlaneName(p));
    for (const auto &pp : m.patternPlanes) n.push_back(pp.first);
    if (m.features.NumPlanes() > 0) n.push_back("pca");
    if (withSvm) n.push_back("svm");
    return n;
}

std::string NoSuchPlane(const std::string &source, const std::vector<std::string> &names) {
    std::string list;
    for (const auto &n : names) list += ", " + n;
    return "pattern \"" + source + "\": no such plane (auto" + list + ")";
}

std::vector<float> Standardised(std::vector<float> v) {
    Standardise(v);
    return v;
}

// The first principal component of the standardised planes (Eigen's symmetric eigensolver on
// their correlation matrix), projected per texel; zeros when there are none.
std::vector<float> FirstPrincipalComponent(const std::vector<std::vector<float>> &planes, size_t n) {
    if (planes.empty()) return std::vector<float>(n, 0.f);
    const int c = int(planes.size());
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
    if (m.features.NumPlanes() > 0) c.push_back({"pca", Standardised(FirstPrincipalComponent(features, m.lightness.size()))});
    if (!svmAlpha.empty()) c.push_back({"svm", Standardised(svmAlpha)});
    return c;
}

std::optional<std::string> PatternSourceError(const MaskMaterial &m, const std::string &source) {
    if (source == "auto") return std::nullopt;
    const auto names = CandidateNames(m, true);
    if (std::find(names.begin(), names.end(), source) != names.end()) return std::nullopt;
    return NoSuchPlane(source, names);
}

std::optional<PatternChoice> ChoosePatternPlane(const std::vector<PatternCandidate> &candidates, const std::string &source,
                                                int w, int h, std::string *whyNot) {
    const bool automatic = source == "auto";
    std::vector<const PatternCandidate *> tryThese;
    for (const auto &c : candidates)
        if (automatic || c.name == source) tryThese.push_back(&c);
    if (tryThese.empty()) {
        std::vector<std::string> names;
        for (const auto &c : candidates) names.push_back(c.name);
        throw std::invalid_argument(NoSuchPlane(source, names));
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
