// Renames model B's symbols to model A's, then compares quantity by quantity.
#include "checks/model_diff.hpp"

namespace derive {

using GiNaC::ex;
using GiNaC::matrix;

bool ModelDiff::any_differs() const {
    for (const auto& q : quantities)
        if (!q.terms.equal) return true;
    return false;
}

ModelDiff diff_models(const Model& a, const Mechanics& ma, const Model& b, const Mechanics& mb) {
    if (a.nq() != b.nq())
        throw InputError({b.file, 0, 0}, "model '" + b.name + "' has " + std::to_string(b.nq()) + " coordinates, '" + a.name + "' has " +
                                             std::to_string(a.nq()));
    GiNaC::exmap to_a;
    for (std::size_t i = 0; i < a.nq(); ++i) {
        const Coordinate &ca = a.coordinates[i], &cb = b.coordinates[i];
        if (ca.name != cb.name)
            throw InputError(cb.pos, "coordinate " + std::to_string(i) + " is '" + cb.name + "' here but '" + ca.name + "' in " + a.file);
        to_a[cb.q] = ca.q;
        to_a[cb.dq] = ca.dq;
        to_a[cb.ddq] = ca.ddq;
    }
    for (const auto& pb : b.parameters)
        for (const auto& pa : a.parameters)
            if (pa.name == pb.name) to_a[pb.symbol] = pa.symbol;
    for (const auto& ub : b.inputs)
        for (const auto& ua : a.inputs)
            if (ua.name == ub.name) to_a[ub.symbol] = ua.symbol;
    auto renamed = [&](const matrix& m) { return GiNaC::ex_to<matrix>(m.subs(to_a)); };

    TrigCanonical trig = trig_canonical_for(a);
    ModelDiff out{a.name, b.name, {}};
    auto compare = [&](const std::string& name, const matrix& qa, const matrix& qb) {
        QuantityDiff d{name, compare_terms(trig, qa, renamed(qb)), ""};
        if (!d.terms.equal && qa.rows() == 1 && qa.cols() == 1) {
            ex gap = trig.canonical(qa(0, 0) - renamed(qb)(0, 0));
            bool constant = true;
            for (const auto& c : a.coordinates) constant = constant && !gap.has(c.q) && !gap.has(c.dq);
            if (constant) d.detail = "differs by a constant only: no effect on the equations of motion";
        }
        out.quantities.push_back(std::move(d));
    };
    compare("K", matrix{{ma.K}}, matrix{{mb.K}});
    compare("U", matrix{{ma.U}}, matrix{{mb.U}});
    compare("L", matrix{{ma.L}}, matrix{{mb.L}});
    compare("M", ma.M, mb.M);
    compare("C", ma.C, mb.C);
    compare("G", ma.G, mb.G);
    compare("Q", ma.Q, mb.Q);
    return out;
}

}  // namespace derive
