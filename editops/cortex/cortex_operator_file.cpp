#include "editops/cortex/cortex_operator_file.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>


namespace bendrt {

std::string CortexOperatorJson(const CortexOperatorFile &op) {
    nlohmann::ordered_json j;
    j["format"] = CortexOperatorFile::kFormat;
    j["operator"] = op.operatorName;
    j["fit"] = op.fit;
    j["bank"] = {{"version", op.bankVersion}, {"seed", op.bankSeed}, {"filters", op.coefficients.size()}};
    j["texels_per_degree"] = op.texelsPerDegree;
    j["residual"] = op.residual;
    j["edit_residual"] = op.editResidual;
    j["training"] = op.training;
    j["coefficients"] = op.coefficients;
    j["identity_coefficients"] = op.identityCoefficients;
    return j.dump(1) + "\n";
}

CortexOperatorFile ParseCortexOperator(const std::string &text, const std::string &what) {
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error &e) {
        throw std::invalid_argument(what + ": not a cortex operator file (JSON: " + e.what() + ")");
    }
    auto fail = [&](const std::string &field, const std::string &msg) {
        throw std::invalid_argument(what + ": field \"" + field + "\": " + msg);
    };
    if (!j.is_object() || !j.contains("format") || j["format"] != CortexOperatorFile::kFormat)
        throw std::invalid_argument(what + ": not a cortex operator file (no \"format\": \"" +
                                    std::string(CortexOperatorFile::kFormat) + "\"; write one with bendrt cortex learn)");
    CortexOperatorFile op;
    try {
        op.operatorName = j.value("operator", "");
        op.fit = j.value("fit", "svd");
        if (!j.contains("bank") || !j["bank"].is_object()) fail("bank", "missing");
        op.bankVersion = j["bank"].value("version", 0);
        op.bankSeed = j["bank"].value("seed", uint64_t(0));
        op.texelsPerDegree = j.value("texels_per_degree", GaborBank::kRetinaTexelsPerDegree);
        op.residual = j.value("residual", 0.0);
        op.editResidual = j.value("edit_residual", 0.0);
        if (j.contains("training")) op.training = j["training"];
        if (!j.contains("coefficients") || !j["coefficients"].is_array()) fail("coefficients", "missing");
        op.coefficients = j["coefficients"].get<std::vector<double>>();
        if (!j.contains("identity_coefficients") || !j["identity_coefficients"].is_array())
            fail("identity_coefficients", "missing (written by an older bendrt: learn the operator again)");
        op.identityCoefficients = j["identity_coefficients"].get<std::vector<double>>();
    } catch (const nlohmann::json::exception &e) {
        throw std::invalid_argument(what + ": " + e.what());
    }
    if (op.bankVersion != GaborBank::kVersion)
        fail("bank", "made with bank version " + std::to_string(op.bankVersion) + "; this bendrt has version " +
                         std::to_string(GaborBank::kVersion) + " (learn the operator again)");
    if (op.coefficients.size() != size_t(GaborBank::kFilterCount))
        fail("coefficients", "expected " + std::to_string(GaborBank::kFilterCount) + " numbers, found " +
                                 std::to_string(op.coefficients.size()));
    if (op.identityCoefficients.size() != op.coefficients.size())
        fail("identity_coefficients", "expected " + std::to_string(op.coefficients.size()) + " numbers, found " +
                                          std::to_string(op.identityCoefficients.size()));
    for (size_t i = 0; i < op.coefficients.size(); ++i) {
        if (!std::isfinite(op.coefficients[i])) fail("coefficients", "value " + std::to_string(i) + " is not finite");
        if (!std::isfinite(op.identityCoefficients[i]))
            fail("identity_coefficients", "value " + std::to_string(i) + " is not finite");
    }
    if (!(op.texelsPerDegree > 0)) fail("texels_per_degree", "must be > 0");
    return op;
}

CortexOperatorFile ReadCortexOperatorFile(const std::string &path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::invalid_argument(path + ": cannot open the operator file");
    std::stringstream ss;
    ss << in.rdbuf();
    return ParseCortexOperator(ss.str(), path);
}

}  // namespace bendrt
