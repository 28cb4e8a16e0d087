// Parameter rules shared by every model: the model file's positivity rule, unknown names.
#include "derive_runtime/model.hpp"

#include <cstdio>

namespace derive_runtime {

std::string unknown_parameter_message(const ModelInfo& info, const std::string& name) {
    std::string valid;
    for (const auto& p : info.parameters) valid += (valid.empty() ? "" : ", ") + p;
    return "unknown parameter '" + name + "' of " + info.name + "; valid: " + valid;
}

std::string parameter_value_problem(const ModelInfo& info, const std::string& name, double value) {
    for (std::size_t i = 0; i < info.parameters.size() && i < info.parameter_units.size(); ++i) {
        if (info.parameters[i] != name) continue;
        const std::string& unit = info.parameter_units[i];
        // As derive's model validation: a mass or a length must be positive (NaN is not).
        if ((unit == "kg" || unit == "m") && !(value > 0)) {
            char buf[160];
            std::snprintf(buf, sizeof buf, "parameter %s = %g %s: a %s must be positive, as in the model file", name.c_str(), value,
                          unit.c_str(), unit == "kg" ? "mass" : "length");
            return buf;
        }
    }
    return "";
}

}  // namespace derive_runtime
