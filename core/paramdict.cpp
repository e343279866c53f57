#include "core/paramdict.h"

#include "core/color_space.h"

#include "core/spectra.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string_view>

#include "core/spectrum.h"

namespace bendrt {

namespace {
// A whole number that fits an int; tested before converting (converting 1e51 is undefined
// behaviour: a fuzzed "integer" parameter found it).
bool IsInt32(double v) {
    return v >= double(std::numeric_limits<int>::min()) && v <= double(std::numeric_limits<int>::max()) &&
           v == std::floor(v);
}
}  // namespace

std::string ParsedParameter::ToString() const {
    std::ostringstream s;
    s << "\"" << type << " " << name << "\" [";
    for (double d : numbers) s << " " << d;
    for (const auto &str : strings) s << " \"" << str << "\"";
    for (bool b : bools) s << (b ? " true" : " false");
    s << " ]";
    return s.str();
}

std::string SceneQuoted(const std::string &s) {
    std::string q = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') q += '\\';
        q += c;
    }
    return q + "\"";
}

std::string ParsedParameter::ToSceneText() const {
    std::string s = "\"" + std::string(type == "number" ? (readAs ? readAs : "float") : type) + " " + name + "\" [";
    char buf[32];
    for (double d : numbers) {
        std::snprintf(buf, sizeof buf, " %.17g", d);
        s += buf;
    }
    for (const auto &str : strings) s += " " + SceneQuoted(str);
    for (bool b : bools) s += b ? " true" : " false";
    return s + " ]";
}

ParameterDictionary::ParameterDictionary(std::vector<ParsedParameter> params)
    : params_(std::move(params)) {}

const RGBColorSpace &ParameterDictionary::ColorSpace() const {
    return colorSpace_ ? *colorSpace_ : RGBColorSpace::SRGB();
}

const ParsedParameter *ParameterDictionary::Find(const std::string &name) const {
    for (const auto &p : params_)
        if (p.name == name) return &p;
    return nullptr;
}

const ParsedParameter *ParameterDictionary::Lookup(const std::string &name,
                                                   std::initializer_list<const char *> types,
                                                   const char *wanted) const {
    const ParsedParameter *p = Find(name);
    if (!p) return nullptr;
    for (const char *t : types)
        if (p->type == t || (p->type == "number" && (std::string_view(t) == "float" || std::string_view(t) == "integer"))) {
            // "number": a value from Python, which does not say float or integer.
            if (p->type == "number") p->readAs = t;
            p->lookedUp = true;
            return p;
        }
    p->lookedUp = true;  // reported here; do not report it again as unused
    throw UserError(p->loc, "\"" + name + "\": parameter has type \"" + p->type +
                                "\" but \"" + wanted + "\" is expected");
}

std::vector<double> ParameterDictionary::Numbers(const std::string &name, const char *type,
                                                 int groupSize) const {
    const ParsedParameter *p = Lookup(name, {type}, type);
    if (!p) return {};
    if (p->numbers.size() % groupSize)
        throw UserError(p->loc, "\"" + name + "\": number of values (" +
                                    std::to_string(p->numbers.size()) + ") is not a multiple of " +
                                    std::to_string(groupSize));
    return p->numbers;
}

template <typename T>
static T One(const ParsedParameter *p, const std::vector<T> &values, T def) {
    if (!p) return def;
    if (values.size() != 1)
        throw UserError(p->loc, "\"" + p->name + "\": expected a single value, got " +
                                    std::to_string(values.size()));
    return values[0];
}

float ParameterDictionary::GetOneFloat(const std::string &name, float def) const {
    const ParsedParameter *p = Lookup(name, {"float"}, "float");
    return p ? float(One(p, p->numbers, 0.0)) : def;
}

int ParameterDictionary::GetOneInt(const std::string &name, int def) const {
    const ParsedParameter *p = Lookup(name, {"integer"}, "integer");
    if (!p) return def;
    double v = One(p, p->numbers, 0.0);
    if (!IsInt32(v)) throw UserError(p->loc, "\"" + name + "\": value is not an integer");
    return int(v);
}

bool ParameterDictionary::GetOneBool(const std::string &name, bool def) const {
    const ParsedParameter *p = Lookup(name, {"bool"}, "bool");
    if (!p) return def;
    if (p->bools.size() != 1)
        throw UserError(p->loc, "\"" + name + "\": expected a single true/false value");
    return p->bools[0];
}

std::string ParameterDictionary::GetOneString(const std::string &name, const std::string &def) const {
    const ParsedParameter *p = Lookup(name, {"string"}, "string");
    return p ? One(p, p->strings, std::string()) : def;
}

std::string ParameterDictionary::GetTexture(const std::string &name) const {
    const ParsedParameter *p = Find(name);
    if (!p || p->type != "texture") return "";
    p->lookedUp = true;
    return One(p, p->strings, std::string());
}

Point2f ParameterDictionary::GetOnePoint2f(const std::string &name, Point2f def) const {
    auto v = GetPoint2fArray(name);
    if (v.empty()) return def;
    if (v.size() != 1) throw UserError(Find(name)->loc, "\"" + name + "\": expected one point2");
    return v[0];
}

Point3f ParameterDictionary::GetOnePoint3f(const std::string &name, Point3f def) const {
    auto v = GetPoint3fArray(name);
    if (v.empty()) return def;
    if (v.size() != 1) throw UserError(Find(name)->loc, "\"" + name + "\": expected one point3");
    return v[0];
}

Vector3f ParameterDictionary::GetOneVector3f(const std::string &name, Vector3f def) const {
    auto v = GetVector3fArray(name);
    if (v.empty()) return def;
    if (v.size() != 1) throw UserError(Find(name)->loc, "\"" + name + "\": expected one vector3");
    return v[0];
}

bool ParameterDictionary::HasRGB(const std::string &name) const {
    const ParsedParameter *p = Find(name);
    return p && (p->type == "rgb" || p->type == "blackbody" || p->type == "spectrum");
}

RGB ParameterDictionary::GetOneRGB(const std::string &name, RGB def, bool albedo) const {
    const ParsedParameter *p = Lookup(name, {"rgb", "blackbody", "spectrum"}, "rgb");
    if (!p) return def;
    RGB c;
    if (p->type == "rgb") {
        if (p->numbers.size() != 3)
            throw UserError(p->loc, "\"" + name + "\": rgb needs exactly three values, got " +
                                        std::to_string(p->numbers.size()));
        c = RGB(float(p->numbers[0]), float(p->numbers[1]), float(p->numbers[2]));
    } else if (p->type == "blackbody") {
        if (p->numbers.size() != 1 || !(p->numbers[0] > 0))
            throw UserError(p->loc, "\"" + name + "\": blackbody needs one positive temperature");
        c = BlackbodyToRGB(float(p->numbers[0]));
    } else if (!p->strings.empty()) {
        auto named = NamedSpectrumRGB(p->strings[0]);
        if (!named || p->strings.size() != 1)
            throw UserError(p->loc, "\"" + name + "\": unknown named spectrum \"" +
                                        p->strings[0] + "\"");
        c = *named;
    } else {
        std::vector<float> v(p->numbers.begin(), p->numbers.end());
        try {
            c = SampledSpectrumToRGB(v);
        } catch (const std::exception &e) {
            throw UserError(p->loc, "\"" + name + "\": " + e.what());
        }
    }
    if (!c.IsFinite()) throw UserError(p->loc, "\"" + name + "\": non-finite value");
    if (albedo && (c.r < 0 || c.g < 0 || c.b < 0 || c.r > 1 || c.g > 1 || c.b > 1))
        throw UserError(p->loc, "\"" + name + "\": reflectance values must lie in [0, 1]");
    return c;
}

std::shared_ptr<const Spectrum> ParameterDictionary::GetOneSpectrum(const std::string &name) const {
    const ParsedParameter *p = Lookup(name, {"rgb", "blackbody", "spectrum"}, "rgb");
    if (!p || p->type == "rgb") return nullptr;
    GetOneRGB(name, RGB());  // the same checks and messages
    if (p->type == "blackbody") return std::make_shared<BlackbodySpectrum>(float(p->numbers[0]));
    if (!p->strings.empty()) return NamedSpectrum(p->strings[0]);
    std::vector<float> v(p->numbers.begin(), p->numbers.end());
    return std::make_shared<PiecewiseLinearSpectrum>(v);
}

std::vector<float> ParameterDictionary::GetFloatArray(const std::string &name) const {
    auto n = Numbers(name, "float", 1);
    return {n.begin(), n.end()};
}

std::vector<int> ParameterDictionary::GetIntArray(const std::string &name) const {
    auto n = Numbers(name, "integer", 1);
    std::vector<int> r;
    r.reserve(n.size());
    for (double d : n) {
        if (!IsInt32(d)) throw UserError(Find(name)->loc, "\"" + name + "\": value is not an integer");
        r.push_back(int(d));
    }
    return r;
}

std::vector<std::string> ParameterDictionary::GetStringArray(const std::string &name) const {
    const ParsedParameter *p = Lookup(name, {"string"}, "string");
    return p ? p->strings : std::vector<std::string>{};
}

std::vector<Point2f> ParameterDictionary::GetPoint2fArray(const std::string &name) const {
    const ParsedParameter *p = Find(name);
    const char *type = p && p->type == "vector2" ? "vector2" : "point2";
    auto n = Numbers(name, type, 2);
    std::vector<Point2f> r;
    for (size_t i = 0; i < n.size(); i += 2) r.emplace_back(float(n[i]), float(n[i + 1]));
    return r;
}

static std::vector<Vector3f> Triples(const std::vector<double> &n) {
    std::vector<Vector3f> r;
    r.reserve(n.size() / 3);
    for (size_t i = 0; i < n.size(); i += 3)
        r.emplace_back(float(n[i]), float(n[i + 1]), float(n[i + 2]));
    return r;
}

std::vector<Point3f> ParameterDictionary::GetPoint3fArray(const std::string &name) const {
    return Triples(Numbers(name, "point3", 3));
}
std::vector<Normal3f> ParameterDictionary::GetNormal3fArray(const std::string &name) const {
    return Triples(Numbers(name, "normal", 3));
}
std::vector<Vector3f> ParameterDictionary::GetVector3fArray(const std::string &name) const {
    return Triples(Numbers(name, "vector3", 3));
}

std::vector<RGB> ParameterDictionary::GetRGBArray(const std::string &name) const {
    std::vector<RGB> r;
    for (const Vector3f &v : Triples(Numbers(name, "rgb", 3))) r.emplace_back(v.x, v.y, v.z);
    return r;
}

void ParameterDictionary::AddDefaults(const ParameterDictionary &defaults) {
    for (const auto &p : defaults.params_)
        if (!Find(p.name)) params_.push_back(p);
}

void ParameterDictionary::Ignore(const std::string &name, const std::string &instead) const {
    for (const auto &p : params_)
        if (p.name == name) {
            p.lookedUp = true;
            Warning(&p.loc, "\"" + name + "\": ignored: " + instead);
        }
}

void ParameterDictionary::ReportUnused() const {
    ErrorCollector errors;
    for (const auto &p : params_)
        if (!p.lookedUp) errors.Add(p.loc, "\"" + p.name + "\": unused parameter.", {ErrorKind::UnusedParameter, p.name});
    errors.ThrowIfAny();
}

std::string ParameterDictionary::ToString() const {
    std::string s;
    for (const auto &p : params_) s += (s.empty() ? "" : " ") + p.ToString();
    return s;
}

}  // namespace bendrt
