// libFuzzer entry: any exception other than InputError, any crash, leak or hang is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "codegen/lagrangian_code.hpp"
#include "codegen/recursive_code.hpp"
#include "mechanics/mechanics.hpp"
#include "io/model_file.hpp"
#include "checks/numeric_checks.hpp"
#include "report/equations_report.hpp"
#include "checks/structural_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string text(reinterpret_cast<const char*>(data), size);
    try {
        derive::Model model = derive::load_model_text(text, "fuzz.toml");
        derive::GenerateOptions options;
        options.source_name = "fuzz.toml";
        if (model.tree_form) {
            // The recursive formulation, as derive generate runs it (numeric checks first).
            derive::numeric_structural_checks(model, 2, model.nq() <= derive::recursive_unrolled_limit);
            derive::generate_recursive_header(model, options);
            // The symbolic forms of a tree grow as 2^joints (the test models go to 12 joints):
            // only small trees go on, and under a time budget, as `derive equations` would.
            if (model.nq() > 3) return 0;
        }
        derive::Mechanics mech = derive::derive_mechanics(model, 2000, 3.0);
        std::string where;
        if (!derive::mass_matrix_positive_definite(model, mech.M, where)) return 0;  // generate refuses these
        derive::structural_checks(model, mech);
        derive::equations_report(model, mech, nullptr, derive::ReportFormat::latex);
        derive::generate_header(model, mech, options);
    } catch (const derive::InputError&) {
        // The expected outcome for bad input: a message with a position.
    }
    return 0;
}
