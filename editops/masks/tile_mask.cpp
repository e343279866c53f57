#include "editops/masks/tile_mask.h"


#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "editops/masks/tile_mask_vision.h"
#include "platform/on_demand_library.h"

namespace bendrt {

const char *FlowMethodName(FlowMethod m) {
    switch (m) {
    case FlowMethod::DIS: return "dis";
    case FlowMethod::DeepFlow: return "deepflow";
    case FlowMethod::Farneback: return "farneback";
    case FlowMethod::DualTVL1: return "dualtvl1";
    }
    return "?";
}

namespace {
// OpenCV's flow and thin-plate splines, from the on-demand library.
const TileMaskVision &Vision() {
    return *static_cast<const TileMaskVision *>(OnDemandTable("bendrt_tile_mask_vision", kTileMaskVisionVersion));
}
}  // namespace

std::vector<float> OpticalFlow(const std::vector<uint8_t> &a, const std::vector<uint8_t> &b, int s, FlowMethod m) {
    cv::Mat A(s, s, CV_8U, const_cast<uint8_t *>(a.data())), B(s, s, CV_8U, const_cast<uint8_t *>(b.data()));
    cv::Mat flow(s, s, CV_32FC2, cv::Scalar(0, 0));
    if (std::string e = Vision().opticalFlow(A, B, int(m), &flow); !e.empty()) throw std::runtime_error(e);
    if (flow.type() != CV_32FC2 || flow.rows != s || flow.cols != s) throw std::runtime_error("optical flow: unexpected result");
    std::vector<float> f(size_t(s) * s * 2);
    std::memcpy(f.data(), flow.ptr<float>(), f.size() * sizeof(float));
    return f;
}

namespace {

struct Cell {
    int i, j;   // the cell's first vertex
    cv::Mat H;  // square [0, S]^2 -> map texels
    bool complete;
};

// The TPS warp out(p) = in(T(p)) with T(g) = g + flow(g) on the control grid (or the inverse).
cv::Mat WarpByFlow(const cv::Mat &in, const std::vector<float> &flow, int s, const TileMaskOptions &o, bool inverse) {
    std::vector<float> g, q;  // (x, y) pairs
    for (int j = 0; j < o.controlGrid; ++j)
        for (int i = 0; i < o.controlGrid; ++i) {
            float x = (s - 1) * i / float(o.controlGrid - 1), y = (s - 1) * j / float(o.controlGrid - 1);
            size_t k = (size_t(std::lround(y)) * s + size_t(std::lround(x))) * 2;
            g.insert(g.end(), {x, y});
            q.insert(q.end(), {x + flow[k], y + flow[k + 1]});
        }
    // OpenCV shape's thin-plate spline (on demand): T(from) = to, out(p) = in(T(p)).
    cv::Mat out;
    const std::string e = inverse ? Vision().thinPlateWarp(q, g, o.tpsRegularisation, in, &out)
                                  : Vision().thinPlateWarp(g, q, o.tpsRegularisation, in, &out);
    if (!e.empty()) throw std::runtime_error(e);
    return out;
}

// The cells of L that touch the w x h map (H left empty), and the longest edge of a complete one.
std::vector<Cell> CellsOnTheMap(const Lattice &L, int w, int h, float *longestEdge) {
    std::vector<Cell> cells;
    float longest = 0;
    const float t1 = std::hypot(L.t1.x, L.t1.y), t2 = std::hypot(L.t2.x, L.t2.y);
    for (int j = L.j0; j + 1 < L.j0 + L.nj; ++j)
        for (int i = L.i0; i + 1 < L.i0 + L.ni; ++i) {
            LatticePoint v[4] = {L.At(i, j), L.At(i + 1, j), L.At(i + 1, j + 1), L.At(i, j + 1)};
            float minx = 1e9f, maxx = -1e9f, miny = 1e9f, maxy = -1e9f;
            for (auto &p : v) minx = std::min(minx, p.x), maxx = std::max(maxx, p.x), miny = std::min(miny, p.y), maxy = std::max(maxy, p.y);
            if (maxx < 0 || maxy < 0 || minx > w - 1 || miny > h - 1) continue;  // off the map
            bool complete = L.Matched(i, j) && L.Matched(i + 1, j) && L.Matched(i + 1, j + 1) && L.Matched(i, j + 1);
            // A cell whose edges differ from the basis by more than half its length is a
            // mismatched vertex, not the pattern: not a model for the others (and its size
            // would set S: one such cell made every tile 231^2 and the flow take 100 s).
            for (int k = 0; k < 4 && complete; ++k) {
                LatticePoint a = v[k], b = v[(k + 1) % 4];
                const float want = k % 2 == 0 ? t1 : t2, e = std::hypot(a.x - b.x, a.y - b.y);
                complete = e > 0.5f * want && e < 1.5f * want;
            }
            cells.push_back({i, j, cv::Mat(), complete});  // H once S is known
            if (complete)
                for (int k = 0; k < 4; ++k) {
                    LatticePoint a = v[k], b = v[(k + 1) % 4];
                    longest = std::max(longest, std::hypot(a.x - b.x, a.y - b.y));
                }
        }
    *longestEdge = longest;
    return cells;
}

// The model tile (Eq. 3.12): the complete cell whose lightness is nearest all other complete cells'.
int ModelTile(const std::vector<Cell> &cells, const std::vector<cv::Mat> &tl) {
    const size_t nc = cells.size();
    int model = -1;
    double best = 1e300;
    for (size_t a = 0; a < nc; ++a) {
        if (!cells[a].complete) continue;
        double sum = 0;
        for (size_t b = 0; b < nc; ++b)
            if (cells[b].complete && a != b) sum += cv::norm(tl[a], tl[b], cv::NORM_L2);
        if (sum < best) best = sum, model = int(a);
    }
    return model;
}

// Writes the square image B (S x S) onto the texels of `cell` not yet covered by an earlier cell.
void PaintCellFromSquare(const Cell &cell, const cv::Mat &B, int S, int w, int h, std::vector<char> &covered,
                         std::vector<float> &alpha) {
    const cv::Point2f square[4] = {{0, 0}, {float(S), 0}, {float(S), float(S)}, {0, float(S)}};
    cv::Mat Hinv = cell.H.inv();
    std::vector<cv::Point2f> corners, pts, sq;
    for (const auto &c : square) corners.push_back(c);
    cv::perspectiveTransform(corners, pts, cell.H);
    float minx = 1e9f, maxx = -1e9f, miny = 1e9f, maxy = -1e9f;
    for (auto &p : pts) minx = std::min(minx, p.x), maxx = std::max(maxx, p.x), miny = std::min(miny, p.y), maxy = std::max(maxy, p.y);
    int x0 = std::max(0, int(std::floor(minx)) - 1), x1 = std::min(w - 1, int(std::ceil(maxx)) + 1);
    int y0 = std::max(0, int(std::floor(miny)) - 1), y1 = std::min(h - 1, int(std::ceil(maxy)) + 1);
    if (x0 > x1 || y0 > y1) return;
    std::vector<cv::Point2f> centres;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) centres.push_back({float(x), float(y)});
    cv::perspectiveTransform(centres, sq, Hinv);
    size_t n = 0;
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x, ++n) {
            float u = sq[n].x, v = sq[n].y;
            // Cells share their edges; a texel on one belongs to the first cell that claims
            // it (the tolerance keeps rounding from leaving it to neither).
            const float eps = 1e-3f * S;
            if (covered[size_t(y) * w + x] || u < -eps || v < -eps || u >= S + eps || v >= S + eps) continue;
            float fx = std::min(u, S - 1.f), fy = std::min(v, S - 1.f);
            int ix = std::min(int(fx), S - 2), iy = std::min(int(fy), S - 2);
            float ax = fx - ix, ay = fy - iy;
            float val = (1 - ay) * ((1 - ax) * B.at<float>(iy, ix) + ax * B.at<float>(iy, ix + 1)) +
                        ay * ((1 - ax) * B.at<float>(iy + 1, ix) + ax * B.at<float>(iy + 1, ix + 1));
            alpha[size_t(y) * w + x] = std::clamp(val, 0.f, 1.f);
            covered[size_t(y) * w + x] = 1;
        }
}

}  // namespace

TileMaskResult BuildTileMask(const Lattice &L, const std::vector<float> &lightness, const std::vector<float> &alpha,
                             int w, int h, const TileMaskOptions &o) {
    TileMaskResult r;
    // Cells and the tile size.
    float longest = 0;
    std::vector<Cell> cells = CellsOnTheMap(L, w, h, &longest);
    for (const Cell &c : cells) r.completeTiles += c.complete;
    if (r.completeTiles < 2) throw TooFewLatticeCells("the lattice has fewer than two complete cells inside the map");
    const int S = std::max(8, int(std::ceil(longest)));
    r.tileSize = S;
    r.tiles = int(cells.size());
    const cv::Point2f square[4] = {{0, 0}, {float(S), 0}, {float(S), float(S)}, {0, float(S)}};
    for (Cell &c : cells) {
        LatticePoint v[4] = {L.At(c.i, c.j), L.At(c.i + 1, c.j), L.At(c.i + 1, c.j + 1), L.At(c.i, c.j + 1)};
        cv::Point2f quad[4];
        for (int k = 0; k < 4; ++k) quad[k] = {v[k].x, v[k].y};
        c.H = cv::getPerspectiveTransform(square, quad);
    }

    // Resample lightness, alpha and validity of every cell into the square.
    cv::Mat Lm(h, w, CV_32F, const_cast<float *>(lightness.data())), Am(h, w, CV_32F, const_cast<float *>(alpha.data()));
    cv::Mat ones(h, w, CV_32F, cv::Scalar(1));
    const size_t nc = cells.size();
    std::vector<cv::Mat> tl(nc), ta(nc), tv(nc);
    // Vertices, squares and texels all in pixel-index coordinates: square pixel (u, v) is the
    // point H (u, v) of the map.
    tbb::parallel_for(size_t(0), nc, [&](size_t k) {
        const cv::Mat &M = cells[k].H;
        cv::warpPerspective(Lm, tl[k], M, cv::Size(S, S), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
        cv::warpPerspective(Am, ta[k], M, cv::Size(S, S), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
        cv::warpPerspective(ones, tv[k], M, cv::Size(S, S), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_CONSTANT, 0);
    });
    // Model tile (Eq. 3.12) among the complete cells.
    r.modelTile = ModelTile(cells, tl);
    const cv::Mat &model = tl[size_t(r.modelTile)];
    r.modelLightness.assign(model.ptr<float>(), model.ptr<float>() + size_t(S) * S);

    // 8-bit lightness on one scale for the flow; cut cells are filled with the model tile.
    double lo = 0, hi = 0;
    cv::minMaxLoc(Lm, &lo, &hi);
    auto to8 = [&](const cv::Mat &m) {
        cv::Mat b;
        m.convertTo(b, CV_8U, 255.0 / std::max(1e-6, hi - lo), -lo * 255.0 / std::max(1e-6, hi - lo));
        return std::vector<uint8_t>(b.ptr<uint8_t>(), b.ptr<uint8_t>() + size_t(S) * S);
    };
    std::vector<uint8_t> model8 = to8(model);
    std::vector<std::vector<float>> flows(nc);
    tbb::parallel_for(size_t(0), nc, [&](size_t k) {
        cv::Mat filled = tl[k].clone();
        if (!cells[k].complete)
            for (int p = 0; p < S * S; ++p) {
                float v = tv[k].ptr<float>()[p];
                filled.ptr<float>()[p] = v * filled.ptr<float>()[p] + (1 - v) * model.ptr<float>()[p];
            }
        flows[k] = k == size_t(r.modelTile) ? std::vector<float>(size_t(S) * S * 2, 0.f) : OpticalFlow(model8, to8(filled), S, o.flow);
    });
    // Average tile mask over the complete cells.
    cv::Mat sum(S, S, CV_64F, cv::Scalar(0));
    std::vector<cv::Mat> warped(nc);
    tbb::parallel_for(size_t(0), nc, [&](size_t k) {
        if (cells[k].complete) warped[k] = WarpByFlow(ta[k], flows[k], S, o, false);
    });
    for (size_t k = 0; k < nc; ++k)
        if (cells[k].complete) cv::accumulate(warped[k], sum);
    cv::Mat avg;
    sum.convertTo(avg, CV_32F, 1.0 / r.completeTiles);
    r.averageMask.assign(avg.ptr<float>(), avg.ptr<float>() + size_t(S) * S);

    // Recombination: the average mask back into every cell, then onto the cell's texels.
    r.alpha = alpha;
    std::vector<char> covered(size_t(w) * h, 0);
    std::vector<cv::Mat> back(nc);
    tbb::parallel_for(size_t(0), nc, [&](size_t k) { back[k] = WarpByFlow(avg, flows[k], S, o, true); });
    for (size_t k = 0; k < nc; ++k) PaintCellFromSquare(cells[k], back[k], S, w, h, covered, r.alpha);
    for (char c : covered) r.uncovered += !c;
    return r;
}

}  // namespace bendrt
