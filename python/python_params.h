// How Python values become the scene's parameters: `tex.edit("bend", band="roughen", gain=2)`
// turns into the EditEntity that `Edit "tex" "bend" "string band" "roughen" "float gain" 2`
// parses to, so the operator's registry row validates both with the same errors. Python has
// no float/integer declaration, so an int is a "number": read as float or integer, whichever the
// operator asks for (the integer lookup still checks it is whole).
#pragma once
#include <pybind11/pybind11.h>

#include <string>

#include "renderer/edits/edit_locations.h"
#include "renderer/scene/scene_description.h"

namespace bendrt {

// Python values' locations: EditLocations over "<python>".
class PythonEditLocations : public EditLocations {
  public:
    explicit PythonEditLocations(std::string texture, bool material = false)
        : EditLocations("<python>", std::move(texture), material) {}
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
