// Registry of the generated models (headers made by derive_generate in CMakeLists.txt).
#include "models.hpp"

#include "derive_runtime/generated_api.hpp"
#include "furuta_full.hpp"
#include "furuta_paper.hpp"

DERIVE_API(furuta_paper);
DERIVE_API(furuta_full);

const std::vector<ModelEntry>& available_models() {
    using derive_runtime::GeneratedModel;
    static const std::vector<ModelEntry> models = {
        {"furuta_paper", [] { return std::make_unique<GeneratedModel<furuta_paper_api>>(); }},
        {"furuta_full", [] { return std::make_unique<GeneratedModel<furuta_full_api>>(); }},
    };
    return models;
}
