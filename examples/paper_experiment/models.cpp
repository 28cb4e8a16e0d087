// Registry of the generated models (headers made by derive_generate in CMakeLists.txt).
#include "models.hpp"

#include "derive_runtime/generated_api.hpp"
#include "furuta_full.hpp"
#include "furuta_full_units.hpp"
#include "furuta_paper.hpp"
#include "furuta_paper_units.hpp"

DERIVE_API(furuta_paper);
DERIVE_API(furuta_full);

namespace {
// The units in the generated parameter order, looked up by name in the model file's table.
template <class Api>
std::vector<std::string> units(const std::pair<const char*, const char*>* table) {
    std::vector<std::string> out;
    for (int i = 0; i < Api::np; ++i) {
        std::string unit;
        for (const auto* e = table; e->first; ++e)
            if (std::string(e->first) == Api::parameter_name(i)) unit = e->second;
        out.push_back(unit);
    }
    return out;
}
}  // namespace

const std::vector<ModelEntry>& available_models() {
    using derive_runtime::GeneratedModel;
    static const std::vector<ModelEntry> models = {
        {"furuta_paper", [] { return std::make_unique<GeneratedModel<furuta_paper_api>>(units<furuta_paper_api>(furuta_paper_parameter_units)); }},
        {"furuta_full", [] { return std::make_unique<GeneratedModel<furuta_full_api>>(units<furuta_full_api>(furuta_full_parameter_units)); }},
    };
    return models;
}
