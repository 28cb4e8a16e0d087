// Symbolic identities and sampled definiteness of M, C, G.
#include "checks/structural_checks.hpp"

#include "model/generalized_forces.hpp"

#include <cmath>
#include <cstdint>
#include <sstream>

namespace derive {

using GiNaC::ex;
using GiNaC::matrix;

matrix time_derivative(const Model& model, const matrix& m) {
    matrix d(m.rows(), m.cols());
    for (unsigned i = 0; i < m.rows(); ++i)
        for (unsigned j = 0; j < m.cols(); ++j) d(i, j) = time_derivative(model, m(i, j));
    return d;
}

namespace {

// splitmix64: a fixed, portable sequence, so the sampled states are the same everywhere.
struct Sampler {
    std::uint64_t state;
    double uniform(double lo, double hi) {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        z ^= z >> 31;
        return lo + (hi - lo) * static_cast<double>(z >> 11) * 0x1.0p-53;
    }
};

bool all_zero(const TrigCanonical& trig, const matrix& m, std::string& first) {
    for (unsigned i = 0; i < m.rows(); ++i)
        for (unsigned j = 0; j < m.cols(); ++j)
            if (!trig.is_zero(m(i, j))) {
                std::ostringstream s;
                s << "entry [" << i << "," << j << "] is " << trig.simplest(m(i, j));
                first = s.str();
                return false;
            }
    return true;
}

CheckResult symbolic(const std::string& name, const TrigCanonical& trig, const matrix& must_vanish) {
    CheckResult r{name, false, ""};
    r.passed = all_zero(trig, must_vanish, r.detail);
    return r;
}

}  // namespace

CheckResult dissipation_check(const Model& model) {
    DissipationPower power = dissipation_power(model, dissipation_samples);
    std::ostringstream d;
    d << "largest Qd.dq / sum |Qd_i dq_i| = " << power.largest << " over " << dissipation_samples << " seeded states ("
      << power.where << ")";
    return {"dissipation removes energy: Qd . dq <= 0", power.passed, d.str()};
}

bool mass_matrix_positive_definite(const Model& model, const matrix& M, std::string& where, unsigned* pivot) {
    const unsigned n = M.rows();
    Sampler rng{20261214};
    GiNaC::exmap values = model.parameter_values();
    for (int sample = 0; sample < structural_check_samples; ++sample) {
        GiNaC::exmap at = values;
        for (const auto& c : model.coordinates) at[c.q] = rng.uniform(-M_PI, M_PI);
        std::vector<double> A(n * n);
        for (unsigned i = 0; i < n; ++i)
            for (unsigned j = 0; j < n; ++j) {
                ex v = GiNaC::evalf(M(i, j).subs(at));
                A[i * n + j] = GiNaC::is_a<GiNaC::numeric>(v) ? GiNaC::ex_to<GiNaC::numeric>(v).to_double() : NAN;
            }
        // Cholesky; a non-positive pivot (relative to the diagonal's scale) means not definite.
        double scale = 0;
        for (unsigned i = 0; i < n; ++i) scale = std::max(scale, std::fabs(A[i * n + i]));
        for (unsigned j = 0; j < n; ++j) {
            double d = A[j * n + j];
            for (unsigned k = 0; k < j; ++k) d -= A[j * n + k] * A[j * n + k];
            if (!(d > 1e-12 * scale)) {
                std::ostringstream s;
                s << "M is not positive definite at";
                for (const auto& c : model.coordinates)
                    s << " " << c.name << " = " << GiNaC::ex_to<GiNaC::numeric>(at[c.q]).to_double();
                s << " (pivot " << j << " is " << d << ")";
                where = s.str();
                if (pivot) *pivot = j;
                return false;
            }
            A[j * n + j] = std::sqrt(d);
            for (unsigned i = j + 1; i < n; ++i) {
                double v = A[i * n + j];
                for (unsigned k = 0; k < j; ++k) v -= A[i * n + k] * A[j * n + k];
                A[i * n + j] = v / A[j * n + j];
            }
        }
    }
    where = std::to_string(structural_check_samples) + " seeded random configurations";
    return true;
}

std::vector<CheckResult> structural_checks(const Model& model, const Mechanics& mech) {
    TrigCanonical trig = trig_canonical_for(model);
    const unsigned n = static_cast<unsigned>(model.nq());
    std::vector<CheckResult> out;

    out.push_back(symbolic("M symmetric", trig, mech.M.sub(mech.M.transpose())));

    CheckResult depends{"M depends on q only", true, ""};
    for (unsigned i = 0; i < n && depends.passed; ++i)
        for (unsigned j = 0; j < n && depends.passed; ++j)
            for (const auto& c : model.coordinates)
                if (mech.M(i, j).has(c.dq) || mech.M(i, j).has(c.ddq)) {
                    depends.passed = false;
                    depends.detail = "entry [" + std::to_string(i) + "," + std::to_string(j) + "] depends on d" + c.name;
                }
    out.push_back(depends);

    CheckResult pd{"M positive definite", false, ""};
    pd.passed = mass_matrix_positive_definite(model, mech.M, pd.detail);
    out.push_back(pd);

    matrix N = time_derivative(model, mech.M).sub(mech.C.mul_scalar(2));
    out.push_back(symbolic("dM/dt - 2C skew-symmetric", trig, N.add(N.transpose())));

    GiNaC::exmap at_rest;
    for (const auto& c : model.coordinates) at_rest[c.dq] = 0;
    matrix C0(n, n), h0(n, 1), qdot(n, 1), qddot(n, 1);
    for (unsigned i = 0; i < n; ++i) {
        for (unsigned j = 0; j < n; ++j) C0(i, j) = mech.C(i, j).subs(at_rest);
        h0(i, 0) = mech.h(i, 0).subs(at_rest);
        qdot(i, 0) = model.coordinates[i].dq;
        qddot(i, 0) = model.coordinates[i].ddq;
    }
    out.push_back(symbolic("C(q, 0) = 0", trig, C0));
    out.push_back(symbolic("G = dU/dq = h(q, 0)", trig, h0.sub(mech.G)));

    matrix lhs = mech.M.mul(qddot).add(mech.C.mul(qdot)).add(mech.G).sub(mech.Q);
    out.push_back(symbolic("M ddq + C dq + G - Q = Euler-Lagrange residual", trig, lhs.sub(mech.euler_lagrange.sub(mech.Q))));
    // Only for models with dissipation: the reports of the others stay as they were.
    bool dissipative = false;
    for (unsigned i = 0; i < n; ++i) dissipative = dissipative || !mech.Qd(i, 0).is_zero();
    if (dissipative) out.push_back(dissipation_check(model));
    return out;
}

}  // namespace derive
