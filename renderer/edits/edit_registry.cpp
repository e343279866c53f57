#include "renderer/edits/edit_registry.h"

#include "materials/textures/image.h"

namespace bendrt {

namespace {

std::pair<double, double> Pair(const ParameterDictionary &p, const std::string &name) {
    auto v = p.GetFloatArray(name);
    if (v.size() != 2) throw UserError(p.Find(name)->loc, "\"" + name + "\": expected two values [lo hi]");
    return {v[0], v[1]};
}

// editops name the parameter at the start of their messages ("\"gain\": ..."): locate it.
[[noreturn]] void Rethrow(const std::invalid_argument &e, const ParameterDictionary &p, const FileLoc &loc) {
    std::string msg = e.what();
    if (msg.size() > 2 && msg[0] == '"') {
        std::string name = msg.substr(1, msg.find('"', 1) - 1);
        // "band" covers every band form: point at whichever was given.
        for (const char *n : {name.c_str(), "band", "cpmm", "cycles_per_texel", "octaves"})
            if (const ParsedParameter *pp = p.Find(n)) throw UserError(pp->loc, msg);
    }
    throw UserError(loc, msg);
}

void ApplyBendOp(TextureStack &stack, const std::vector<int> &planes, const ParameterDictionary &params,
                 const FileLoc &loc, std::span<const float> mask, bool eachPlane) {
    BendSettings s = BendSettingsFromParams(params);
    params.ReportUnused();
    try {
        if (eachPlane) ApplyBendToEachPlane(stack, planes, s, mask);
        else ApplyBend(stack, planes, s, mask);
    } catch (const std::invalid_argument &e) {
        Rethrow(e, params, loc);
    }
}

struct Entry {
    const char *name;
    void (*apply)(TextureStack &, const std::vector<int> &, const ParameterDictionary &, const FileLoc &,
                  std::span<const float>, bool);
};
const Entry kEditOps[] = {
    {"bend", ApplyBendOp},
};

}  // namespace

BendSettings BendSettingsFromParams(const ParameterDictionary &p) {
    BendSettings s;
    std::string basis = p.GetOneString("basis", "fourier");
    if (basis == "wavelet") s.basis = BendBasis::Wavelet;
    else if (basis != "fourier")
        throw UserError(p.Find("basis")->loc, "\"basis\": \"" + basis + "\" unknown (fourier, wavelet)");
    try {
        if (const ParsedParameter *w = p.Find("wavelet")) {
            s.waveletOrder = DaubechiesFilters::FromName(p.GetOneString("wavelet", "")).order;
            if (s.basis != BendBasis::Wavelet) throw UserError(w->loc, "\"wavelet\": only with \"string basis\" \"wavelet\"");
        }
        if (p.Find("boundary")) s.boundary = ParseWaveletBoundary(p.GetOneString("boundary", ""));
    } catch (const std::invalid_argument &e) {
        Rethrow(e, p, p.Find("wavelet") ? p.Find("wavelet")->loc : p.Find("boundary")->loc);
    }
    s.preset = p.GetOneString("band", "");
    if (p.Find("cpmm")) s.cpmm = Pair(p, "cpmm");
    if (p.Find("cycles_per_texel")) s.cyclesPerTexel = Pair(p, "cycles_per_texel");
    s.octaves = p.GetIntArray("octaves");
    s.gain = p.GetOneFloat("gain", 1);
    if (!(s.gain >= 0) || !std::isfinite(s.gain)) throw UserError(p.Find("gain")->loc, "\"gain\": must be >= 0");
    if (p.Find("fourier_gain")) s.fourierGain = p.GetOneFloat("fourier_gain", 1);
    if (p.Find("gain") && s.fourierGain)
        throw UserError(p.Find("fourier_gain")->loc, "\"fourier_gain\": give either \"gain\" or \"fourier_gain\"");
    std::string range = p.GetOneString("range", "log");
    if (range == "linear") s.range = BendRange::Linear;
    else if (range != "log") throw UserError(p.Find("range")->loc, "\"range\": \"" + range + "\" unknown (log, linear)");
    s.transition = p.GetOneFloat("transition", 0);
    if (s.transition < 0) throw UserError(p.Find("transition")->loc, "\"transition\": must be >= 0 (octaves)");
    return s;
}

bool IsRegisteredEditOp(const std::string &op) {
    for (const auto &e : kEditOps)
        if (op == e.name) return true;
    return false;
}

void ApplyEditOp(const std::string &op, TextureStack &stack, const std::vector<int> &planes,
                 const ParameterDictionary &params, const FileLoc &loc, std::span<const float> mask, bool eachPlane) {
    for (const auto &e : kEditOps)
        if (op == e.name) return e.apply(stack, planes, params, loc, mask, eachPlane);
    throw UserError(loc, "\"" + op + "\": edit operator unknown (bend)");
}

std::vector<float> ReadMaskImage(const std::string &path, int width, int height) {
    auto img = ReadImageCached(path, ColorEncoding::Linear);
    if (img->Width() != width || img->Height() != height)
        throw UserError(path + ": mask is " + std::to_string(img->Width()) + "x" + std::to_string(img->Height()) +
                        ", the texture " + std::to_string(width) + "x" + std::to_string(height));
    std::vector<float> m(size_t(width) * height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) m[size_t(y) * width + x] = std::clamp(img->GetChannel(x, y, 0), 0.f, 1.f);
    return m;
}

}  // namespace bendrt
