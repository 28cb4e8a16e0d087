// Per-equation status, and the text and JSON reports of `derive check`.
#include "checks/paper_diff.hpp"

#include "base/json.hpp"

#include <sstream>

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

std::string to_json(const PaperDiff& diff, const std::vector<CheckResult>* checks) {
    std::ostringstream s;
    s << "{\"model\": " << json_string(diff.model) << ", \"paper\": " << json_string(diff.paper) << ", \"equations\": [";
    for (std::size_t i = 0; i < diff.equations.size(); ++i) {
        const EquationDiff& e = diff.equations[i];
        s << (i ? ",\n  " : "\n  ") << "{\"number\": " << json_string(e.number) << ", \"quantity\": " << json_string(e.quantity)
          << ", \"status\": " << json_string(to_string(e.status)) << ", \"difference\": " << json_string(e.terms.difference)
          << ", \"only_in_paper\": " << json_list(e.terms.only_in_a) << ", \"only_in_derived\": " << json_list(e.terms.only_in_b);
        if (!e.detail.empty()) s << ", \"detail\": " << json_string(e.detail);
        if (!e.notation_used.empty()) s << ", \"notation\": " << json_list(e.notation_used);
        s << "}";
    }
    s << "\n], \"not_checked\": [";
    for (std::size_t i = 0; i < diff.not_checked.size(); ++i)
        s << (i ? ", " : "") << "{\"number\": " << json_string(diff.not_checked[i].number)
          << ", \"reason\": " << json_string(diff.not_checked[i].reason) << "}";
    s << "]";
    if (checks) {
        s << ", \"structural_checks\": [";
        for (std::size_t i = 0; i < checks->size(); ++i)
            s << (i ? ", " : "") << "{\"check\": " << json_string((*checks)[i].name)
              << ", \"passed\": " << ((*checks)[i].passed ? "true" : "false") << ", \"detail\": " << json_string((*checks)[i].detail) << "}";
        s << "]";
    }
    s << "}\n";
    return s.str();
}

std::string to_text(const PaperDiff& diff) {
    std::ostringstream s;
    int counts[3] = {0, 0, 0};
    s << "model " << diff.model << " against " << diff.paper << "\n\n";
    for (const EquationDiff& e : diff.equations) {
        ++counts[static_cast<int>(e.status)];
        std::string label = "(" + e.number + ")";
        s << label << std::string(label.size() < 6 ? 6 - label.size() : 1, ' ') << e.quantity
          << std::string(e.quantity.size() < 16 ? 16 - e.quantity.size() : 1, ' ') << to_string(e.status);
        if (!e.notation_used.empty()) {
            s << "  (reading";
            for (std::size_t i = 0; i < e.notation_used.size(); ++i) s << (i ? "," : "") << " " << e.notation_used[i];
            s << ")";
        }
        s << "\n";
        if (!e.detail.empty()) s << "      " << e.detail << "\n";
        if (e.status == DiffStatus::differs) {
            s << "      printed - derived = " << e.terms.difference << "\n";
            for (const auto& t : e.terms.only_in_a) s << "      only in paper:   " << t << "\n";
            for (const auto& t : e.terms.only_in_b) s << "      only in derived: " << t << "\n";
        }
    }
    s << "\n" << counts[0] << " match, " << counts[1] << " equivalent, " << counts[2] << " differ";
    if (!diff.not_checked.empty()) {
        s << "; not checked:";
        for (const auto& n : diff.not_checked) s << " (" << n.number << ")";
    }
    s << "\n";
    return s.str();
}

}  // namespace derive
