// EditOperator: one row of the edit-operator registry (editops/edit_operators.cpp). An operator
// is a documentation block, a settings parser over EditParams, a pure `apply` over planes that
// are already in the edit's range domain, an `explain` text and one trait: whether it is linear
// in that domain. Range transform, RGB luminance and mask blending are not the operator's
// business: edit_pipeline does them the same way for every operator and every material.
//
// editops must not include renderer code, so operators read their parameters through the
// EditParams interface; the renderer implements it over the scene's ParameterDictionary and turns
// Fail() into an error at the parameter's file location.
#pragma once
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace bendrt {

// Read access to one edit's operator parameters (scene syntax: "float gain" 2).
class EditParams {
  public:
    virtual ~EditParams() = default;
    virtual bool Has(const std::string &name) const = 0;
    // Typed lookups; absent parameters give nullopt / empty. A parameter of the wrong type or
    // count is reported (at its location) by the implementation.
    virtual std::optional<double> Float(const std::string &name) const = 0;
    virtual std::optional<int> Int(const std::string &name) const = 0;
    virtual std::optional<std::string> String(const std::string &name) const = 0;
    virtual std::vector<double> Floats(const std::string &name) const = 0;
    virtual std::vector<int> Ints(const std::string &name) const = 0;
    // A file-name parameter resolved against the scene file's directory (the working directory
    // on the command line); nullopt when absent.
    virtual std::optional<std::string> Path(const std::string &name) const = 0;
    // Reports `message` at parameter `name` (at the directive when it is absent) and does not return.
    [[noreturn]] virtual void Fail(const std::string &name, const std::string &message) const = 0;
};

// An error found while applying (it depends on the plane size or texel size), attributed to
// the parameter that caused it, so the renderer can point at it without parsing messages.
class EditParamError : public std::invalid_argument {
  public:
    EditParamError(std::string param, const std::string &message)
        : std::invalid_argument("\"" + param + "\": " + message), param_(std::move(param)) {}
    const std::string &Param() const { return param_; }

  private:
    std::string param_;
};

// Settings parsed once per Edit directive; each operator derives its own.
struct EditOpSettings {
    virtual ~EditOpSettings() = default;
};

// The planes an operator edits: H x W each, in the range domain (ln(x + 1e-5) or x), all with
// the same settings (an RGB edit hands over one luminance plane; a BTF group every eigen-texture).
struct EditPlanes {
    std::vector<std::span<float>> planes;
    int rows = 0, cols = 0;
    float mmPerTexel = 0;  // 0 when unknown
};

// One parameter of an operator as a front end shows it (the studio's controls are made from
// these): a row of the doc's parameter table with what a control needs. tests/docs_test.cpp
// checks that the rows and the doc's table name the same typed parameters.
struct EditParamSpec {
    const char *type;  // "float", "integer" or "string"
    const char *name;
    int count;              // values: 1, 2 for a [lo hi] pair, 0 for a list
    const char *value;      // the control's first value ("" none: the parameter is left out)
    double min, max;        // a slider's range (min < max); min == max: a number field
    const char *choices;    // "a|b|c": the values a string takes ("" any text, e.g. a file)
    const char *meaning;    // one line
};

struct EditOperator {
    const char *name;
    const char *doc;  // markdown, opens with "### edit `name`"
    // Linear in the range domain (apply(a x + b y) = a apply(x) + b apply(y)). Only linear
    // operators run on a BTF's eigen-textures: there they are exact.
    bool linear;
    std::shared_ptr<const EditOpSettings> (*parse)(const EditParams &params);
    // Throws EditParamError for settings that do not fit the planes.
    void (*apply)(EditPlanes &planes, const EditOpSettings &settings);
    // How the settings resolve for planes of this size (bands in cycles/texel, octaves, gains).
    std::string (*explain)(const EditOpSettings &settings, int rows, int cols, float mmPerTexel);
    std::span<const EditParamSpec> params;  // in the doc table's order
};

// The registry: every operator, in documentation order.
std::span<const EditOperator *const> EditOperators();
const EditOperator *FindEditOperator(const std::string &name);

}  // namespace bendrt
