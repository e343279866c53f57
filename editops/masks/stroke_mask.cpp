#include "editops/masks/stroke_mask.h"

#include "editops/masks/boundary_area_share.h"

#include <chrono>
#include <cmath>
#include <sstream>

namespace bendrt {

const char *StrokeMaskMethodName(StrokeMaskMethod m) {
    switch (m) {
    case StrokeMaskMethod::Pushpins: return "pushpins";
    case StrokeMaskMethod::Svm: return "svm";
    case StrokeMaskMethod::AppProp: return "appprop";
    }
    return "?";
}

double MaskIoU(const std::vector<float> &a, const std::vector<float> &t) {
    size_t inter = 0, uni = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        if (t[i] == 0.5f) continue;  // exactly half covered: neither class
        bool p = a[i] >= 0.5f, q = t[i] > 0.5f;
        inter += p && q;
        uni += p || q;
    }
    return uni ? double(inter) / uni : 1.0;
}

double MaskMeanAbsoluteError(const std::vector<float> &a, const std::vector<float> &t) {
    double s = 0;
    for (size_t i = 0; i < a.size(); ++i) s += std::abs(a[i] - t[i]);
    return a.empty() ? 0 : s / a.size();
}

namespace {

class StageClock {
  public:
    explicit StageClock(const StrokeMaskOptions &o) : o_(o), t_(std::chrono::steady_clock::now()) {}
    void Done(const std::string &stage, const std::string &summary) {
        auto now = std::chrono::steady_clock::now();
        if (o_.progress) o_.progress(stage, std::chrono::duration<double>(now - t_).count(), summary);
        t_ = now;
    }

  private:
    const StrokeMaskOptions &o_;
    std::chrono::steady_clock::time_point t_;
};

template <typename... T> std::string Str(const T &...parts) {
    std::ostringstream s;
    (s << ... << parts);
    return s.str();
}

}  // namespace

namespace {

// The pushpins pipeline after the SVM (r.stages.svmAlpha): periods, pushpin, lattice, tile mask,
// boundary. Where a step finds no repetition, the result is the SVM's alpha with a warning.
void PushpinsFromSvm(const MaskMaterial &m, const StrokeLabels &strokes, const StrokeMaskOptions &o, StageClock &clock,
                     StrokeMaskResult &r) {
    const int w = m.features.Width(), h = m.features.Height();
    std::string whyNoPattern;
    std::optional<PatternChoice> choice =
        ChoosePatternPlane(PatternCandidates(m, r.stages.svmAlpha), o.pattern, w, h, &whyNoPattern);
    if (!choice) {
        clock.Done("periods", whyNoPattern);
        r.fallback = whyNoPattern;
        r.warnings.push_back("pushpins: " + *r.fallback + "; the mask is the SVM classification");
        r.alpha = r.stages.svmAlpha;
        return;
    }
    r.stages.patternPlane = choice->name;
    const std::vector<float> &L = choice->plane;
    const RepetitionPeriods *periods = &choice->periods;
    const float l1 = std::hypot(periods->p1.x, periods->p1.y), l2 = std::hypot(periods->p2.x, periods->p2.y);
    clock.Done("periods", Str("on ", choice->name, " (", choice->tried.size(), " candidate(s)): (", periods->p1.x, ", ", periods->p1.y, ") and (", periods->p2.x, ", ", periods->p2.y,
                              "), autocorrelation ", periods->value1, " and ", periods->value2));
    r.stages.pushpin = SolvePushpin(L, w, h, strokes, int(std::ceil(std::max(l1, l2))) | 1, o.pushpin);
    const Pushpin &pin = r.stages.pushpin;
    r.stages.response = PushpinResponse(pin, L, w, h);
    clock.Done("pushpin", Str("puncture (", pin.px, ", ", pin.py, "), nailhead ", 2 * pin.half + 1, " texels, ",
                              pin.iterations, " CG iterations, residual ", pin.relativeResidual));

    const float r0 = ResponseAtPuncture(r.stages.response, w, h, pin.px, pin.py);
    r.stages.combined.resize(L.size());
    for (size_t i = 0; i < L.size(); ++i)
        r.stages.combined[i] = L[i] + o.responseWeight * std::max(0.f, r0 > 0 ? r.stages.response[i] / r0 : 0.f);
    std::string why;
    const LatticePoint periodBasis[2] = {periods->p1, periods->p2};
    r.stages.lattice = DetectLattice(r.stages.response, r.stages.combined, w, h, pin.px, pin.py, o.lattice, &why, periodBasis);
    if (!r.stages.lattice) {
        clock.Done("lattice", "not found: " + why);
        r.fallback = "no lattice found (" + why + ")";
        r.warnings.push_back("pushpins: " + *r.fallback + "; the mask is the SVM classification");
        r.alpha = r.stages.svmAlpha;
        return;
    }
    const Lattice &lat = *r.stages.lattice;
    size_t matched = 0;
    for (char c : lat.matched) matched += c;
    clock.Done("lattice", Str("t1 (", lat.t1.x, ", ", lat.t1.y, "), t2 (", lat.t2.x, ", ", lat.t2.y, "), ", matched,
                              " vertices matched, ", lat.vertex.size() - matched, " extrapolated, from ", lat.peaks,
                              " pushpin peaks", lat.fromPeriods ? " (basis from the autocorrelation periods)" : ""));
    TileMaskResult t;
    try {
        t = BuildTileMask(lat, L, r.stages.svmAlpha, w, h, o.tiles);
    } catch (const TooFewLatticeCells &e) {
        clock.Done("tiles", std::string("failed: ") + e.what());
        r.fallback = e.what();
        r.warnings.push_back("pushpins: " + *r.fallback + "; the mask is the SVM classification");
        r.alpha = r.stages.svmAlpha;
        return;
    }  // optical flow and thin-plate-spline failures are errors: they propagate
    r.stages.tileSize = t.tileSize;
    r.stages.modelTile = t.modelLightness;
    r.stages.averageMask = t.averageMask;
    clock.Done("flow+tps", Str(t.tiles, " cells (", t.completeTiles, " complete) of ", t.tileSize, "^2, model cell ",
                               t.modelTile, ", flow ", FlowMethodName(o.tiles.flow)));
    if (t.uncovered)
        r.warnings.push_back(Str("pushpins: ", t.uncovered, " texel(s) outside every lattice cell keep the SVM alpha"));
    AreaShareResult share = o.areaShare ? BoundaryAreaShare(t.alpha, m.areaMixture, m.mixtureChannels, w, h)
                                        : BoundaryAreaShare(t.alpha, {}, 0, w, h);
    r.alpha = std::move(share.alpha);
    clock.Done("boundary", Str("threshold 0.5; ", share.unmixed, " boundary texels unmixed to their area share, ",
                               share.kept, " kept the recombined alpha; area-share model ",
                               share.modelHolds ? "holds" : "rejected", " (mean share error ", share.modelError,
                               " on pure texels beyond the boundary)"));
}

}  // namespace

StrokeMaskResult ComputeStrokeMask(StrokeMaskMethod method, const MaskMaterial &m, const StrokeLabels &strokes,
                                   const StrokeMaskOptions &o) {

    const int w = m.features.Width(), h = m.features.Height();
    if (strokes.width != w || strokes.height != h) throw std::invalid_argument("strokes and material differ in size");
    if (method == StrokeMaskMethod::Pushpins)  // before any work (the front ends check it first, in their words)
        if (auto e = PatternSourceError(m, o.pattern)) throw std::invalid_argument("pushpins: " + *e);
    StrokeMaskResult r;
    StageClock clock(o);
    TexelDescriptors desc(m);
    clock.Done("descriptors", Str(desc.Dimension(), " dimensions (", desc.Channels(), " channels x 5 x 5)"));

    if (method == StrokeMaskMethod::AppProp) {
        AppPropOptions ao = o.appprop;
        ao.seed = o.seed;
        AppPropResult a = AppPropMask(desc, strokes, ao);
        clock.Done("appprop", Str("sigma_a ", a.sigmaA, ", Nystrom rank ", a.rank, " of ", ao.landmarks, ", e ",
                                  a.strokeMeans[0], " on foreground and ", a.strokeMeans[1], " on background strokes"));
        r.alpha = std::move(a.alpha);
        return r;
    }
    SvmOptions so = o.svm;
    so.seed = o.seed;
    TexelSvm svm(desc, strokes, so);
    r.stages.svmAlpha = svm.Alpha(desc);
    clock.Done("svm", Str("C 2^", std::log2(svm.C()), ", gamma 2^", std::log2(svm.Gamma()), ", 5-fold accuracy ",
                          svm.CrossValidationAccuracy(), ", ", svm.NumSupportVectors(), " support vectors of ",
                          svm.NumTrainingSamples(), " samples"));
    if (method == StrokeMaskMethod::Svm) {
        r.alpha = r.stages.svmAlpha;
        return r;
    }

    PushpinsFromSvm(m, strokes, o, clock, r);
    return r;
}

}  // namespace bendrt
