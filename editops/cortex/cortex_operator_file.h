// The operator file (`bendrt cortex learn -o OP.json`): which bank it belongs to (seed and
// version: the bank is rebuilt from them), the coefficient per filter, the identity G_I learned on
// the same textures at the same sampling (an edit's strength is measured from it), how it was
// trained and how well it fits.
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
    std::vector<double> coefficients, identityCoefficients;
    double residual = 0, editResidual = 0;
    nlohmann::json training;  // the training set's description (sources, size, options)
};

std::string CortexOperatorJson(const CortexOperatorFile &op);
// Parses and validates (format, bank version, coefficient count, finite values); throws
// std::invalid_argument naming the field. `what` names the source in messages.
CortexOperatorFile ParseCortexOperator(const std::string &text, const std::string &what);
CortexOperatorFile ReadCortexOperatorFile(const std::string &path);

}  // namespace bendrt
