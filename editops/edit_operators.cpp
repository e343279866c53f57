// The edit-operator registry: one row per operator (its file defines the row). Everything that
// lists operators — `bendrt help edits`, the README reference, error messages, --help texts,
// --explain — derives from this table.
#include "editops/appearance_bending.h"
#include "editops/edit_operator.h"

namespace bendrt {

extern const EditOperator kCortexOperator;  // editops/cortex/cortex_edit_operator.cpp

namespace {
const EditOperator *const kEditOperators[] = {
    &kBendOperator,
    &kCortexOperator,
};
}  // namespace

std::span<const EditOperator *const> EditOperators() { return kEditOperators; }

const EditOperator *FindEditOperator(const std::string &name) {
    for (const EditOperator *op : kEditOperators)
        if (name == op->name) return op;
    return nullptr;
}

}  // namespace bendrt
