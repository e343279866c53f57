// The operator file (`bendrt cortex learn -o OP.json`): which bank it belongs to (seed and
// version: the bank is rebuilt from them), the coefficient per filter, how it was trained and how
// well it fits. Also the identity operator G_I that ships with bendrt (learned once by
// `bendrt cortex learn identity`, embedded at build time), which the strength of an edit needs.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "editops/cortex/gabor_bank.h"

namespace bendrt {

struct CortexOperatorFile {
    static constexpr const char *kFormat = "bendrt-cortex-operator";
    std::string operatorName;  // identity, edge, bandpass, spotlight
    std::string fit = "svd";   // svd (Eq. 5.10–5.11) or pooled (Eq. 5.9)
    uint64_t bankSeed = GaborBank::kDefaultSeed;
    int bankVersion = GaborBank::kVersion;
    double texelsPerDegree = GaborBank::kRetinaTexelsPerDegree;  // of the training textures
    std::vector<double> coefficients;
    double residual = 0, editResidual = 0;
    nlohmann::json training;  // the training set's description (sources, size, options)
};

std::string CortexOperatorJson(const CortexOperatorFile &op);
// Parses and validates (format, bank version, coefficient count, finite values); throws
// std::invalid_argument naming the field. `what` names the source in messages.
CortexOperatorFile ParseCortexOperator(const std::string &text, const std::string &what);
CortexOperatorFile ReadCortexOperatorFile(const std::string &path);

// The shipped identity operator; throws std::runtime_error when this build has none.
const CortexOperatorFile &ShippedIdentityOperator();

}  // namespace bendrt
