// Per-equation status of a paper's printed equations against the derivation.
#include "checks/paper_diff.hpp"

#include "checks/structural_checks.hpp"
#include "base/time_budget.hpp"

namespace derive {

using GiNaC::matrix;

const char* to_string(DiffStatus s) {
    switch (s) {
        case DiffStatus::match: return "match";
        case DiffStatus::equivalent: return "equivalent";
        default: return "differs";
    }
}

bool PaperDiff::any_differs() const {
    for (const auto& e : equations)
        if (e.status == DiffStatus::differs) return true;
    return false;
}

namespace {

// The Coriolis matrix is not unique: any C with the same C q̇ gives the same equations.
bool coriolis_equivalent(const Model& model, const Mechanics& mech, const TrigCanonical& trig, const matrix& printed,
                         std::string& detail) {
    const unsigned n = static_cast<unsigned>(model.nq());
    if (printed.rows() != n || printed.cols() != n) return false;
    matrix qdot(n, 1);
    for (unsigned i = 0; i < n; ++i) qdot(i, 0) = model.coordinates[i].dq;
    matrix gap = printed.sub(mech.C).mul(qdot);
    for (unsigned i = 0; i < n; ++i)
        if (!trig.is_zero(gap(i, 0))) return false;
    matrix N = time_derivative(model, mech.M).sub(printed.mul_scalar(2));
    matrix sym = N.add(N.transpose());
    bool skew = true;
    for (unsigned i = 0; i < n; ++i)
        for (unsigned j = 0; j < n; ++j) skew = skew && trig.is_zero(sym(i, j));
    detail = "C(q, dq)*dq equals the Christoffel C(q, dq)*dq, so the equations of motion agree; the printed C " +
             std::string(skew ? "keeps" : "breaks") + " the skew-symmetry of dM/dt - 2C" +
             (skew ? "" : " (dM/dt - 2C + its transpose = " + format_matrix(trig.simplest(sym)) + ")");
    return true;
}

}  // namespace

PaperDiff diff_against_paper(const Model& model, const Mechanics& mech, const Paper& paper) {
    TrigCanonical trig = trig_canonical_for(model);
    PaperDiff out;
    out.model = model.name;
    out.paper = paper.file;
    out.not_checked = paper.not_checked;
    for (const PaperEquation& eq : paper.equations) {
        note_symbolic_stage(eq.pos, "the comparison of equation (" + eq.number + ") with the derivation");
        EquationDiff d;
        d.number = eq.number;
        d.quantity = eq.quantity;
        d.notation_used = eq.notation_used;
        d.terms = compare_terms(trig, eq.printed, eq.derived);
        if (d.terms.equal) {
            d.status = DiffStatus::match;
        } else if (eq.quantity == "C" && coriolis_equivalent(model, mech, trig, eq.printed, d.detail)) {
            d.status = DiffStatus::equivalent;
        }
        out.equations.push_back(std::move(d));
    }
    return out;
}

}  // namespace derive
