// Registry of the generated models (headers made by derive_generate in CMakeLists.txt).
#include "models.hpp"

#include "derive_runtime/generated_api.hpp"
#include "furuta_paper.hpp"

DERIVE_API(furuta_paper);

const std::vector<ModelEntry>& available_models() {
    using derive_runtime::GeneratedModel;
    static const std::vector<ModelEntry> models = {
        {"furuta_paper", [] { return std::make_unique<GeneratedModel<furuta_paper_api>>(); }},
    };
    return models;
}
