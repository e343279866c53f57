// What `bendrt edit` and `bendrt btf edit` share: the operator and its parameters in scene
// syntax, --mask, --explain, the operator list in --help; both run EditMaterialData.
#pragma once
#include <CLI/CLI.hpp>

#include <string>

#include "materials/editable_data.h"

namespace bendrt {

struct CliEditArgs {
    std::string op, params, mask;
    bool explain = false;
};

// Adds the positional "op" and "params" and the --mask / --explain options to `cmd`.
void AddEditOptions(CLI::App *cmd, CliEditArgs &a);

// Parses the parameters, reads the mask, prints the explanation when asked, edits and prints
// the edit's warning. Throws UserError (the parameters' locations are "<OP parameters>:1:col").
EditedData RunCliEdit(const EditableData &data, const CliEditArgs &a);

}  // namespace bendrt
