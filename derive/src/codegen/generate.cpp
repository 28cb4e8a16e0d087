// Code generation as one call: the formulation policy, the checks before emitting, the builders of both formulations.
#include "codegen/generate.hpp"

#include <algorithm>
#include <stdexcept>

#include "checks/numeric_checks.hpp"
#include "checks/singularities.hpp"
#include "codegen/lagrangian_code.hpp"
#include "codegen/recursive_code.hpp"
#include "mechanics/mechanics.hpp"

namespace derive {

std::string to_string(Formulation formulation) {
    switch (formulation) {
        case Formulation::automatic: return "auto";
        case Formulation::lagrange: return "lagrange";
        case Formulation::recursive: return "recursive";
    }
    return "auto";
}

std::optional<Formulation> parse_formulation(const std::string& text) {
    for (Formulation f : {Formulation::automatic, Formulation::lagrange, Formulation::recursive})
        if (text == to_string(f)) return f;
    return std::nullopt;
}

namespace {

/// Reports to the caller's callbacks, when given.
struct Listener {
    const GenerateProgress& progress;
    void stage(const char* name) const {
        if (progress.stage) progress.stage(name);
    }
    void warnings(const std::vector<Diagnostic>& w) const {
        if (progress.warnings) progress.warnings(w);
    }
};

/// The Lagrangian files, after refusing a singular or indefinite M.
GeneratedHeader lagrangian_files(const Model& model, const GenerateOptions& options, const SymbolicBudget& budget,
                                 const Listener& listen, bool warn_singularities) {
    Mechanics mech = derive_mechanics(model, budget.max_terms, budget.max_seconds);
    listen.stage("derive");
    for (std::size_t i = 0; i < model.nq(); ++i)
        if (mech.M(static_cast<unsigned>(i), static_cast<unsigned>(i)).is_zero())
            throw InputError(model.coordinates[i].pos, "coordinate '" + model.coordinates[i].name +
                                                           "' has no inertia (M[" + std::to_string(i) + "," + std::to_string(i) +
                                                           "] = 0): the mass matrix is singular");
    std::string where;
    unsigned pivot = 0;
    if (!mass_matrix_positive_definite(model, mech.M, where, &pivot))
        throw InputError(model.coordinates[pivot].pos, "the mass matrix is singular or indefinite in the direction of coordinate '" +
                                                           model.coordinates[pivot].name + "': " + where);
    listen.stage("check M");
    if (warn_singularities) listen.warnings(singularity_warnings(model, symbolic_mass_matrix(model, mech.M)));
    note_symbolic_stage({model.file, 0, 0}, "the generated code (common subexpressions, printing)");
    GeneratedHeader h = generate_header(model, mech, options);
    listen.stage("emit (lagrange)");
    return h;
}

long forward_dynamics_ops(const GeneratedHeader& h) {
    for (const auto& s : h.stats)
        if (s.function == "forward_dynamics") return s.after.total();
    return 0;
}

}  // namespace

Generated generate(const Model& model, Formulation formulation, const GenerateOptions& options, const SymbolicBudget& budget,
                   const GenerateProgress& progress) {
    const Listener listen{progress};
    if (formulation == Formulation::recursive && !model.tree_form)
        throw InputError({model.file, 0, 0}, "--formulation recursive needs tree-form bodies (parent, joint, origin, com); "
                                             "this model gives world-frame positions");
    // World-form models have no tree to recurse over; a tree is derived both ways when the
    // symbolic form stays small ("auto"), and the fewer operations in forward_dynamics win.
    Generated out;
    if (formulation != Formulation::lagrange && model.tree_form) {
        out.checks = numeric_structural_checks(model, 16, model.nq() <= recursive_unrolled_limit);
        listen.stage("numeric checks");
        for (const auto& c : out.checks)
            if (!c.passed) throw std::logic_error("the recursive formulation fails its own check '" + c.name + "': " + c.detail);
        listen.warnings(singularity_warnings(model, recursive_mass_matrix(model)));
        out.files = generate_recursive_header(model, options);
        listen.stage("emit (recursive)");
        out.formulation = Formulation::recursive;
        // Measured on chains: from nq = 3 on the recursive form has fewer operations (and the
        // symbolic one takes seconds at nq = 4), so only the smallest trees are derived both ways.
        bool tilted = false;  // origin angles multiply every symbolic entry: the recursive form wins
        for (const Body& b : model.bodies)
            for (const auto& a : b.origin_rpy) tilted = tilted || !a.is_zero();
        if (formulation == Formulation::automatic && model.nq() <= 3 && !tilted) {
            // In a child process with a time limit: GiNaC cannot be interrupted, and a tree
            // with symbolic origin angles can be small in joints yet huge symbolically. The
            // child reports forward_dynamics' operation count; the winner is rebuilt here.
            const GenerateProgress quiet;
            std::optional<std::string> text = run_in_child(std::min(budget.max_seconds, 3.0), [&] {
                return std::to_string(forward_dynamics_ops(lagrangian_files(model, options, budget, Listener{quiet}, false)));
            });
            listen.stage(text ? "lagrange (compared)" : "lagrange (too large, skipped)");
            // A tie goes to the Lagrangian form: its closed form was chosen at equal counts before
            // the recursive programs folded constants (spherical_pendulum_tree, 29 and 29).
            if (text && std::stol(*text) <= forward_dynamics_ops(out.files)) {
                out.files = lagrangian_files(model, options, budget, Listener{quiet}, false);
                out.formulation = Formulation::lagrange;
            }
        }
    } else {
        // The symbolic path ends within max_seconds and max_memory even inside one long GiNaC
        // call; the recursive one is linear in the tree's size.
        Watchdog watchdog(budget.max_seconds, budget.max_memory, model.file);
        out.files = lagrangian_files(model, options, budget, listen, true);
        out.formulation = Formulation::lagrange;
    }
    return out;
}

}  // namespace derive
