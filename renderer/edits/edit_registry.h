// The scene's side of the edit-operator registry (editops/edit_operators.cpp holds the rows):
// one function runs an Edit on any EditableData — scene files, `bendrt edit` and
// `bendrt btf edit` all go through it, so they share parameters, errors and semantics.
#pragma once
#include <span>
#include <string>

#include "editops/edit_operator.h"
#include "materials/editable_data.h"
#include "core/paramdict.h"
#include "core/registry.h"

namespace bendrt {

const Registry<const EditOperator *> &EditOperatorRegistry();

// The parameters every Edit takes besides the operator's own, as a markdown block (README,
// `bendrt help edits`).
extern const char kEditCommonDoc[];
// The same parameters as rows (the studio's controls; "group" takes the texture's groups).
std::span<const EditParamSpec> EditCommonParams();

// Applies operator `op` to a copy of `data`: reads "group" (default: the data's first group) and
// "range" (default: the group's), the operator's parameters, reports unused ones, runs the edit
// pipeline and validates the result. "mask" must already have been read by the caller, which
// passes the alpha values (or nothing). Every error is a UserError at the offending parameter.
// Relative file parameters (an operator file) resolve against `searchDirectory`.
EditedData EditMaterialData(const EditableData &data, const std::string &op, const ParameterDictionary &params,
                            const FileLoc &loc, std::span<const float> mask, const std::string &searchDirectory = "");

// How that edit resolves on `data` (operator, group, range, blend), without applying it.
std::string ExplainEdit(const EditableData &data, const std::string &op, const ParameterDictionary &params,
                        const FileLoc &loc, bool masked, const std::string &searchDirectory = "");

}  // namespace bendrt
