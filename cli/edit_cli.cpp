#include "cli/edit_cli.h"

#include <iostream>

#include "renderer/edits/edit_registry.h"
#include "renderer/edits/mask_registry.h"
#include "renderer/scene/parser.h"

namespace bendrt {

void AddEditOptions(CLI::App *cmd, CliEditArgs &a) {
    cmd->add_option("op", a.op, "operator: " + EditOperatorRegistry().NameList() + " (bendrt help edits)")->required();
    cmd->add_option("params", a.params, "the operator's parameters in scene syntax (one quoted argument)");
    cmd->add_option("--mask", a.mask, "alpha image of the texture's size, blended in the edit's range domain");
    cmd->add_flag("--explain", a.explain, "print how the edit resolves (group, band, octaves, gain, range)");
}

EditedData RunCliEdit(const EditableData &data, const CliEditArgs &a) {
    const std::string where = "<" + a.op + " parameters>";
    FileLoc loc{InternFilename(where), 1, 1};
    EditOperatorRegistry().Get(a.op, loc);
    ParameterDictionary params = ParseParameterList(a.params, where);
    if (const ParsedParameter *m = params.Find("mask"))
        throw UserError(m->loc, "\"mask\": give the mask image with --mask M.png");
    MaskImage mask;
    if (!a.mask.empty()) {
        mask = ReadMaskFile(a.mask);
        CheckMaskSize(mask, data.Width(), data.Height(), a.mask);
    }
    if (a.explain) std::cout << ExplainEdit(data, a.op, params, loc, !a.mask.empty());
    EditedData r = EditMaterialData(data, a.op, params, loc, mask.alpha);
    if (!r.warning.empty()) Warning(r.warning);
    return r;
}

}  // namespace bendrt
