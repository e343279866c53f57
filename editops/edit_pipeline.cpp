#include "editops/edit_pipeline.h"

#include <algorithm>
#include <cmath>

#include <tbb/parallel_for.h>

#include "core/luma.h"

namespace bendrt {

namespace {

float ToLog(float x) { return float(std::log(std::max(double(x), 0.0) + kEditEps)); }
float FromLog(float x) { return float(std::exp(double(x)) - kEditEps); }

float Alpha(std::span<const float> mask, size_t i) { return mask.empty() ? 1.f : std::clamp(mask[i], 0.f, 1.f); }

void CheckMask(std::span<const float> mask, const TextureStack &stack) {
    if (!mask.empty() && mask.size() != stack.PlaneSize())
        throw EditParamError("mask", "the mask has " + std::to_string(mask.size()) + " texels, the texture " +
                                         std::to_string(stack.Width()) + "x" + std::to_string(stack.Height()));
}

void Components(const EditOperator &op, const EditOpSettings &settings, TextureStack &stack,
                const std::vector<int> &planes, EditRange range, std::span<const float> mask) {
    if (!op.linear)
        throw std::invalid_argument(std::string("\"") + op.name +
                                    "\" is not linear, so editing eigen-textures would not edit the decoded "
                                    "textures; it is refused on factorised data");
    const PlaneEncoding want = range == EditRange::Log ? PlaneEncoding::Log : PlaneEncoding::Linear;
    for (int p : planes)
        if (stack.Encoding(p) != want)
            throw EditParamError("range", std::string("\"") + EditRangeName(range) + "\" does not match how \"" +
                                              stack.PlaneName(p) + "\" is stored (" +
                                              (stack.Encoding(p) == PlaneEncoding::Log ? "ln(x + 1e-5)" : "linear") +
                                              "): the edit would not be linear in the stored components; use \"" +
                                              (stack.Encoding(p) == PlaneEncoding::Log ? "log" : "linear") + "\"");
    // Originals are needed only to blend.
    std::vector<std::vector<float>> original;
    if (!mask.empty())
        for (int p : planes) original.emplace_back(stack.Plane(p).begin(), stack.Plane(p).end());
    EditPlanes ep{{}, stack.Height(), stack.Width(), stack.MmPerTexel()};
    for (int p : planes) ep.planes.push_back(stack.Plane(p));
    op.apply(ep, settings);
    if (mask.empty()) return;
    tbb::parallel_for(size_t(0), planes.size(), [&](size_t k) {
        auto v = stack.Plane(planes[k]);
        for (size_t i = 0; i < v.size(); ++i) {
            float a = Alpha(mask, i);
            v[i] = a * v[i] + (1 - a) * original[k][i];
        }
    });
}

void Image(const EditOperator &op, const EditOpSettings &settings, TextureStack &stack, const std::vector<int> &planes,
           EditRange range, std::span<const float> mask) {
    const size_t n = stack.PlaneSize();
    if (planes.size() != 1 && planes.size() != 3)
        throw std::invalid_argument(std::string(op.name) + ": a group of one plane or three (RGB) planes is needed, got " +
                                    std::to_string(planes.size()));
    const bool rgb = planes.size() == 3;
    if (rgb)
        for (int p : planes)
            if (stack.Encoding(p) != PlaneEncoding::Linear)
                throw std::invalid_argument("RGB planes must be stored linear (\"" + stack.PlaneName(p) + "\" is not)");
    const bool storedLog = stack.Encoding(planes[0]) == PlaneEncoding::Log;
    // y: the stored value (or luminance) as a linear quantity where possible; d: its range domain.
    std::vector<float> d(n);
    if (!rgb) {
        auto p = stack.Plane(planes[0]);
        for (size_t i = 0; i < n; ++i) {
            const float x = p[i];
            if (range == EditRange::Log) d[i] = storedLog ? x : ToLog(x);
            else d[i] = storedLog ? FromLog(x) : x;
        }
    } else {
        auto R = stack.Plane(planes[0]), G = stack.Plane(planes[1]), B = stack.Plane(planes[2]);
        for (size_t i = 0; i < n; ++i) {
            float y = float(Bt601Luma<double>(R[i], G[i], B[i]));
            d[i] = range == EditRange::Log ? ToLog(y) : y;
        }
    }
    const std::vector<float> before = d;
    EditPlanes ep{{std::span<float>(d)}, stack.Height(), stack.Width(), stack.MmPerTexel()};
    op.apply(ep, settings);
    for (size_t i = 0; i < n; ++i) {
        float a = Alpha(mask, i);
        d[i] = a * d[i] + (1 - a) * before[i];
    }
    // Texels with alpha 0 keep their stored value bit for bit (no range round trip).
    if (!rgb) {
        auto p = stack.Plane(planes[0]);
        for (size_t i = 0; i < n; ++i) {
            if (Alpha(mask, i) == 0) continue;
            if (range == EditRange::Log) p[i] = storedLog ? d[i] : FromLog(d[i]);
            else p[i] = storedLog ? ToLog(d[i]) : d[i];
        }
        return;
    }
    auto R = stack.Plane(planes[0]), G = stack.Plane(planes[1]), B = stack.Plane(planes[2]);
    for (size_t i = 0; i < n; ++i) {
        if (Alpha(mask, i) == 0) continue;
        const double y0 = Bt601Luma<double>(R[i], G[i], B[i]);
        const double y1 = range == EditRange::Log ? FromLog(d[i]) : d[i];
        const double s = (y1 + kEditEps) / (y0 + kEditEps);
        for (auto *c : {&R, &G, &B}) (*c)[i] = float(s * ((*c)[i] + kEditEps) - kEditEps);
    }
}

}  // namespace

const char *EditRangeName(EditRange r) { return r == EditRange::Log ? "log" : "linear"; }

void ApplyEdit(const EditOperator &op, const EditOpSettings &settings, TextureStack &stack,
               const std::vector<int> &planes, EditMode mode, EditRange range, std::span<const float> mask) {
    if (planes.empty()) throw std::invalid_argument(std::string(op.name) + ": no planes to edit");
    CheckMask(mask, stack);
    if (mode == EditMode::Components) Components(op, settings, stack, planes, range, mask);
    else Image(op, settings, stack, planes, range, mask);
}

std::string ExplainEditPipeline(EditMode mode, size_t planes, EditRange range, bool masked) {
    std::string s = "range: ";
    s += range == EditRange::Log ? "log (ln(x + 1e-5))" : "linear";
    if (mode == EditMode::Components) s += "; every one of the " + std::to_string(planes) + " components edited alike";
    else if (planes == 3) s += "; RGB edited in luminance (BT.601 Y), chroma ratios kept";
    if (masked) s += std::string("; mask: alpha blends edited and original in the ") + EditRangeName(range) + " domain";
    return s + "\n";
}

}  // namespace bendrt
