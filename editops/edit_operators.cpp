// The edit-operator registry: one row per operator (its file defines the row). Everything that
// lists operators — `bendrt help edits`, the README reference, error messages, --help texts,
// --explain — derives from this table.
#include "editops/appearance_bending.h"
#include "editops/edit_operator.h"

namespace bendrt {

namespace {
const EditOperator *const kEditOperators[] = {
    &kBendOperator,
};
}  // namespace

std::span<const EditOperator *const> EditOperators() { return kEditOperators; }

const EditOperator *FindEditOperator(const std::string &name) {
    for (const EditOperator *op : kEditOperators)
        if (name == op->name) return op;
    return nullptr;
}

}  // namespace bendrt
