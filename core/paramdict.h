// The one parameter-dictionary type from scene text to every Create(): typed lookups with
// defaults, each parameter remembers whether it was used, and ReportUnused() turns a
// misspelt parameter into an error at its own location.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "core/color.h"
#include "core/vecmath.h"
#include "core/error.h"

namespace bendrt {

class RGBColorSpace;

// `s` as a quoted string of scene text ("a \"b\""), which the tokenizer reads back as `s`.
std::string SceneQuoted(const std::string &s);

struct ParsedParameter {
    // "float", "integer", "string", "rgb", ...; "number" (never parsed from scene text) is a value
    // from Python, which does not say float or integer: it answers both lookups.
    std::string type, name;
    FileLoc loc;
    std::vector<double> numbers;
    std::vector<std::string> strings;
    std::vector<bool> bools;
    mutable bool lookedUp = false;
    // For a "number": the type its reader asked for ("float", "integer"), once read; what a
    // writer of scene text declares it as.
    mutable const char *readAs = nullptr;
    std::string ToString() const;
    // The parameter in scene syntax, every number exact ("float gain" [ 2.5 ]): for scene writers.
    std::string ToSceneText() const;
};

class ParameterDictionary {
  public:
    ParameterDictionary() = default;
    explicit ParameterDictionary(std::vector<ParsedParameter> params);

    // Single values: the default when absent. A parameter of the same name but another
    // type, or with the wrong number of values, is a UserError at the parameter.
    float GetOneFloat(const std::string &name, float def) const;
    int GetOneInt(const std::string &name, int def) const;
    bool GetOneBool(const std::string &name, bool def) const;
    std::string GetOneString(const std::string &name, const std::string &def) const;
    Point2f GetOnePoint2f(const std::string &name, Point2f def) const;
    Point3f GetOnePoint3f(const std::string &name, Point3f def) const;
    Vector3f GetOneVector3f(const std::string &name, Vector3f def) const;
    // rgb, blackbody or spectrum (pairs or a named spectrum); albedo-like values are
    // checked to lie in [0,1] when `albedo` is true.
    RGB GetOneRGB(const std::string &name, RGB def, bool albedo = false) const;
    bool HasRGB(const std::string &name) const;
    // The same parameter as a spectrum where the file gave one (blackbody, a named spectrum
    // bendrt has data for, wavelength-value pairs); nullptr for rgb or an absent parameter.
    std::shared_ptr<const class Spectrum> GetOneSpectrum(const std::string &name) const;

    std::vector<float> GetFloatArray(const std::string &name) const;
    std::vector<int> GetIntArray(const std::string &name) const;
    std::vector<std::string> GetStringArray(const std::string &name) const;
    std::vector<Point2f> GetPoint2fArray(const std::string &name) const;
    std::vector<Point3f> GetPoint3fArray(const std::string &name) const;
    std::vector<Normal3f> GetNormal3fArray(const std::string &name) const;
    std::vector<Vector3f> GetVector3fArray(const std::string &name) const;
    // "rgb" values in threes (pbrt-v4's rgbgrid medium); empty when absent.
    std::vector<RGB> GetRGBArray(const std::string &name) const;
    // The texture name of a "texture NAME" parameter, or "" when absent.
    std::string GetTexture(const std::string &name) const;

    // The parameter of that name (any type), or nullptr; does not mark it used.
    const ParsedParameter *Find(const std::string &name) const;
    // Adds parameters from `defaults` whose names are not already present.
    void AddDefaults(const ParameterDictionary &defaults);
    // A parameter bendrt reads but does not implement: when present, marks it used and warns
    // once at its location, "\"name\": ignored: <instead>" (say what is done instead). Every
    // accepted-but-unimplemented parameter goes through here, so none is silently dropped.
    void Ignore(const std::string &name, const std::string &instead) const;
    // Throws a UserError listing every parameter no lookup touched.
    void ReportUnused() const;
    const std::vector<ParsedParameter> &Parameters() const { return params_; }
    std::string ToString() const;
    // The colour space the directive's RGB values are in (the scene's ColorSpace when it was
    // read, as pbrt-v4's graphics state); sRGB unless set.
    const RGBColorSpace &ColorSpace() const;
    void SetColorSpace(const RGBColorSpace &cs) { colorSpace_ = &cs; }

  private:
    const ParsedParameter *Lookup(const std::string &name, std::initializer_list<const char *> types,
                                  const char *wanted) const;
    std::vector<double> Numbers(const std::string &name, const char *type, int groupSize) const;
    std::vector<ParsedParameter> params_;
    const RGBColorSpace *colorSpace_ = nullptr;
};

}  // namespace bendrt
