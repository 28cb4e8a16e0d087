// libFuzzer entry: any exception other than InputError, any crash, leak or hang is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "codegen.hpp"
#include "mechanics.hpp"
#include "model_file.hpp"
#include "report.hpp"
#include "structural_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string text(reinterpret_cast<const char*>(data), size);
    try {
        derive::Model model = derive::load_model_text(text, "fuzz.toml");
        derive::Mechanics mech = derive::derive_mechanics(model);
        std::string where;
        if (!derive::mass_matrix_positive_definite(model, mech.M, where)) return 0;  // generate refuses these
        derive::structural_checks(model, mech);
        derive::equations_report(model, mech, nullptr, derive::ReportFormat::latex);
        derive::GenerateOptions options;
        options.source_name = "fuzz.toml";
        derive::generate_header(model, mech, options);
    } catch (const derive::InputError&) {
        // The expected outcome for bad input: a message with a position.
    }
    return 0;
}
