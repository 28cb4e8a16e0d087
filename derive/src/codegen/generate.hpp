// Code generation as one call: the formulation (chosen by operation count for "auto"), the checks
// each formulation needs before it emits, and the files.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "base/diagnostics.hpp"
#include "base/time_budget.hpp"
#include "checks/structural_checks.hpp"
#include "codegen/codegen.hpp"
#include "mechanics/tree.hpp"
#include "model/model.hpp"

namespace derive {

/// How the dynamics are formulated: the symbolic M, C, G of the Lagrangian ("lagrange"), the
/// tree recursions ("recursive", tree-form models only), or whichever has fewer operations in
/// forward_dynamics ("auto").
enum class Formulation { automatic, lagrange, recursive };

/// "auto", "lagrange", "recursive": the spelling of --formulation and of --stats.
std::string to_string(Formulation formulation);
/// The formulation spelled `text` (as to_string), or nothing.
std::optional<Formulation> parse_formulation(const std::string& text);

/// Bounds on the symbolic (Lagrangian) work: GiNaC cannot be interrupted, so they are enforced
/// by a watchdog, or by a child process when the Lagrangian form is only compared.
struct SymbolicBudget {
    std::size_t max_terms = default_max_terms;  // size limit of a tree model's world pose entries
    double max_seconds = 10;                    // time budget of the symbolic derivation
    std::size_t max_memory = default_max_memory_mib;  // MiB
};

/// What the caller hears while generate() works; either may be empty.
struct GenerateProgress {
    std::function<void(const char*)> stage;  // a stage ended (derive --verbose times them)
    std::function<void(const std::vector<Diagnostic>&)> warnings;  // warnings, as they arise
};

struct Generated {
    GeneratedHeader files;
    Formulation formulation = Formulation::lagrange;  // the one emitted: never automatic
    std::vector<CheckResult> checks;  // the recursive formulation's own numeric checks, when it was built
};

/// The generated files of `model`. "recursive" needs a tree-form model (InputError otherwise);
/// "auto" takes the recursive form of a tree and, for trees of at most 3 coordinates without
/// origin angles, also derives the Lagrangian form (in a child process bounded by
/// min(max_seconds, 3 s)) and keeps whichever has fewer operations in forward_dynamics; a
/// world-form model always takes the Lagrangian form. Before emitting, the Lagrangian form
/// refuses a singular or indefinite M (InputError at the coordinate), the recursive form runs
/// its numeric checks (std::logic_error on a failure). Both report singularities as warnings.
/// Deriving only the Lagrangian form runs under a Watchdog (base/time_budget.hpp): past its
/// budget the process ends with a message, as `derive generate` always has.
Generated generate(const Model& model, Formulation formulation, const GenerateOptions& options,
                   const SymbolicBudget& budget = {}, const GenerateProgress& progress = {});

}  // namespace derive
