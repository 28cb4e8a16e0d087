// Dissipative forces, input maps and the sampled sign of the dissipated power.
#include "model/generalized_forces.hpp"

#include <cmath>
#include <random>
#include <sstream>

namespace derive {

using GiNaC::ex;

ex smoothed_sign(const ex& v, const ex& epsilon) { return v / GiNaC::sqrt(v * v + epsilon * epsilon); }

std::vector<ex> dissipative_forces(const Model& model) {
    std::vector<ex> Qd;
    for (const Coordinate& c : model.coordinates) {
        ex f = -c.damping * c.dq;
        if (!c.coulomb.is_zero()) f -= c.coulomb * smoothed_sign(c.dq, c.coulomb_smoothing);
        if (!model.dissipation.is_zero()) f -= model.dissipation.diff(c.dq);
        Qd.push_back(f);
    }
    return Qd;
}

std::vector<ex> input_forces(const Model& model) {
    std::vector<ex> Q(model.nq(), ex(0));
    for (const Input& u : model.inputs)
        for (std::size_t i = 0; i < model.nq(); ++i) Q[i] += u.generalized_force[i];
    return Q;
}

std::vector<ex> generalized_forces(const Model& model) {
    std::vector<ex> Q = input_forces(model), Qd = dissipative_forces(model);
    for (std::size_t i = 0; i < Q.size(); ++i) Q[i] += Qd[i];
    return Q;
}

std::vector<std::vector<ex>> input_map(const Model& model) {
    std::vector<std::vector<ex>> B;
    for (const Input& u : model.inputs) {
        std::vector<ex> column;
        for (const ex& f : u.generalized_force) column.push_back(GiNaC::normal(GiNaC::expand(f.diff(u.symbol))));
        B.push_back(column);
    }
    return B;
}

DissipationPower dissipation_power(const Model& model, int samples) {
    DissipationPower result;
    std::vector<ex> Qd = dissipative_forces(model);
    bool any = false;
    for (const ex& f : Qd) any = any || !f.is_zero();
    if (!any) return result;
    // The same seed as the other structural checks: the states are the same everywhere.
    std::mt19937_64 rng(20261214);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-3, 3);
    const GiNaC::exmap parameters = model.parameter_values();
    for (int s = 0; s < samples; ++s) {
        GiNaC::exmap at = parameters;
        for (const Coordinate& c : model.coordinates) {
            at[c.q] = angle(rng);
            at[c.dq] = rate(rng);
        }
        double power = 0, scale = 0;
        for (std::size_t i = 0; i < Qd.size(); ++i) {
            ex v = GiNaC::evalf(Qd[i].subs(at) * model.coordinates[i].dq.subs(at));
            double term = GiNaC::is_a<GiNaC::numeric>(v) && GiNaC::ex_to<GiNaC::numeric>(v).is_real()
                              ? GiNaC::ex_to<GiNaC::numeric>(v).to_double()
                              : NAN;
            power += term;
            scale += std::fabs(term);
        }
        // Round-off of a sum of nq terms: 1e-12 of their magnitudes is far above it.
        double relative = scale > 0 ? power / scale : power;
        if (!(relative <= result.largest) || s == 0) {
            std::ostringstream where;
            where << "at";
            for (const Coordinate& c : model.coordinates)
                where << (&c == &model.coordinates.front() ? " " : ", ") << c.name << " = " << GiNaC::ex_to<GiNaC::numeric>(at[c.q]).to_double() << ", d" << c.name << " = "
                      << GiNaC::ex_to<GiNaC::numeric>(at[c.dq]).to_double();
            result.largest = relative;
            result.where = where.str();
        }
        if (!(relative <= 1e-12)) result.passed = false;
    }
    return result;
}

}  // namespace derive
