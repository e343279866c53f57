// How Python values become the scene's parameters: `tex.edit("bend", band="roughen", gain=2)`
// turns into the EditEntity that `Edit "tex" "bend" "string band" "roughen" "float gain" 2`
// parses to, so the operator's registry row validates both with the same errors. Python has
// no float/integer declaration, so an int is a "number": read as float or integer, whichever the
// operator asks for (the integer lookup still checks it is whole).
#pragma once
#include <pybind11/pybind11.h>

#include <map>
#include <string>

#include "renderer/scene/scene_description.h"

namespace bendrt {

// Locations of Python values: edit i of a stack is line i + 1 of "<python>" (a material's
// parameters line 1), parameter k column k + 2, so an error's location says which parameter it
// is about.
class PythonEditLocations {
  public:
    // `texture`: the stack's texture; `material`: instead, the material whose parameters these are.
    explicit PythonEditLocations(std::string texture, bool material = false);
    FileLoc Directive(size_t edit) const;
    FileLoc Parameter(size_t edit, size_t k, const std::string &name);
    // "<python>:L:C: text" as `edit 1 of "leather": text`; *parameter (when given) is set to the
    // parameter the location names. Other messages are returned as they are.
    std::string Describe(const std::string &message, std::string *parameter) const;

  private:
    std::string texture_;
    bool material_;
    std::string_view file_;
    std::map<std::pair<int, int>, std::string> names_;
};

// An (operator, {name: value}, mask name or None) tuple as edit `index` of the stack.
EditEntity EditFromPython(pybind11::handle edit, size_t index, PythonEditLocations *where);

// A Python value as parameter `name`: of `type` when given ("rgb", "texture", ...; pbrt's names),
// else a bool, string, "number" (ints) or float (scalar or list) by the value's own kind.
ParsedParameter ParameterFromPython(const std::string &name, pybind11::handle value, const FileLoc &loc,
                                    const std::string &type = "");

// A parameter's value as Python sees it: a scalar for one value, else a list.
pybind11::object PythonValueOf(const ParsedParameter &p);

}  // namespace bendrt
