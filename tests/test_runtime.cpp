// The runtime on the paper's experiment: solver agreement, convergence, conservation, restarts
// at discontinuities, signals.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "derive_runtime/generated_api.hpp"
#include "derive_runtime/model.hpp"
#include "derive_runtime/rk4.hpp"
#include "derive_runtime/simulate.hpp"
#include "furuta_paper.hpp"
#include "test_support.hpp"

DERIVE_API(furuta_paper);

using namespace derive_runtime;

namespace {

GeneratedModel<furuta_paper_api> model;

SimulationResult run(Solver s, double rtol, const Signal& tau, std::vector<double> x0 = {0, 0, 0, 0}, double t_end = 5,
                     double step = 1e-4, double dt_out = 0.01) {
    SimulationOptions o;
    o.solver = s;
    o.rtol = rtol;
    o.atol = rtol * 1e-3;
    o.t_end = t_end;
    o.step = step;
    o.dt_out = dt_out;
    o.max_steps = 10000000;
    SimulationResult r = simulate(model, x0, {&tau}, o);
    REQUIRE(r.complete);
    return r;
}

/// Largest |a − b| / (1 + |b|) over the samples with t ≤ t_max (angles grow to ~250 rad, so
/// an error is judged against the size of what it is an error of).
double max_error(const Trajectory& a, const Trajectory& b, double t_max = 1e300) {
    REQUIRE(a.t.size() == b.t.size());
    double e = 0;
    for (std::size_t k = 0; k < a.t.size() && a.t[k] <= t_max; ++k)
        for (std::size_t i = 0; i < a.x[k].size(); ++i) e = std::max(e, std::fabs(a.x[k][i] - b.x[k][i]) / (1 + std::fabs(b.x[k][i])));
    return e;
}

const auto paper_torque = step_signal(0.2, 0.0, 0.5);

// Reference: Dormand–Prince at rtol 1e-13 (it agrees with CVODE BDF at 1e-12 to 2e-6).
const Trajectory& reference() {
    static const Trajectory ref = run(Solver::arkode_erk, 1e-13, *paper_torque).trajectory;
    return ref;
}

double energy(const double* x) { return model.kinetic_energy(x) + model.potential_energy(x); }
double arm_momentum(const double* x) {
    double M[4];
    model.mass_matrix(x, M);
    return M[0] * x[2] + M[2] * x[3];  // ∂L/∂dθ0 = (M dq)_0
}
/// Σᵢ |xᵢ ∂E/∂xᵢ|: how much E moves under a relative error of 1 in every state component,
/// to first order. A relative tolerance rtol on the state allows rtol times this.
double energy_scale(const std::vector<double>& x) {
    double s = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        std::vector<double> p = x, m = x;
        double h = 1e-6 * std::max(1.0, std::fabs(x[i]));
        p[i] += h;
        m[i] -= h;
        s += std::fabs(x[i] * (energy(p.data()) - energy(m.data())) / (2 * h));
    }
    return s;
}

}  // namespace

TEST_CASE("all solvers agree with the reference on the paper experiment") {
    for (Solver s : {Solver::cvode_bdf, Solver::cvode_adams, Solver::arkode_trbdf2, Solver::arkode_erk, Solver::rk4}) {
        SimulationResult r = run(s, 1e-8, *paper_torque);
        double e = max_error(r.trajectory, reference(), 1.0);
        INFO(solver_name(s), ": error ", e, " over the first second");
        // Before the arm spins up, the global error stays within a few thousand times the
        // tolerance (measured: 2e-6 to 4e-5); after, errors are amplified by the pendulum's
        // fast oscillation (see the next test and the README).
        CHECK(e < 1e-4);
        CHECK(r.trajectory.t.size() == 501);
    }
}

TEST_CASE("the error falls with the tolerance, over the whole 5 s") {
    for (Solver s : {Solver::cvode_bdf, Solver::cvode_adams, Solver::arkode_trbdf2, Solver::arkode_erk}) {
        double loose = max_error(run(s, 1e-6, *paper_torque).trajectory, reference());
        double tight = max_error(run(s, 1e-9, *paper_torque).trajectory, reference());
        INFO(solver_name(s), ": error ", loose, " at rtol 1e-6, ", tight, " at rtol 1e-9");
        // A method of order p gains ~1000^(p/(p+1)) ≥ 100 for p ≥ 2 from a 1000× tighter
        // tolerance; asking for 10 leaves room for the error estimators' imprecision.
        CHECK(tight * 10 < loose);
    }
}

TEST_CASE("RK4 converges at fourth order in the step") {
    // Free motion (no torque, so no input jump) from a swinging state, over 1 s.
    auto none = constant_signal(0);
    std::vector<double> x0 = {0, 2.5, 4, -3};
    Trajectory ref = run(Solver::arkode_erk, 1e-13, *none, x0, 1).trajectory;
    double e1 = max_error(run(Solver::rk4, 1e-6, *none, x0, 1, 0.01).trajectory, ref);
    double e2 = max_error(run(Solver::rk4, 1e-6, *none, x0, 1, 0.005).trajectory, ref);
    double e3 = max_error(run(Solver::rk4, 1e-6, *none, x0, 1, 0.0025).trajectory, ref);
    double order12 = std::log2(e1 / e2), order23 = std::log2(e2 / e3);
    INFO("errors ", e1, " ", e2, " ", e3, "; observed orders ", order12, " ", order23);
    // Asymptotically 4; ±0.3 allows for the steps not yet being fully in the asymptotic range.
    CHECK(order12 == doctest::Approx(4).epsilon(0.3 / 4));
    CHECK(order23 == doctest::Approx(4).epsilon(0.3 / 4));
}

TEST_CASE("with no torque, energy and the arm's momentum are conserved over 20 s") {
    auto none = constant_signal(0);
    const std::vector<std::vector<double>> starts = {{0.3, 2.0, 3.0, -1.0}, {0, 3.0, -2, 5}, {1, 0.5, 0, 0}, {0, -1.0, 8, 2}};
    for (double rtol : {1e-8, 1e-10})
        for (const auto& x0 : starts) {
            Trajectory tr = run(Solver::arkode_erk, rtol, *none, x0, 20).trajectory;
            double E0 = energy(x0.data()), p0 = arm_momentum(x0.data()), dE = 0, dp = 0, scale = 0, p_scale = 0;
            for (const auto& x : tr.x) {
                dE = std::max(dE, std::fabs(energy(x.data()) - E0));
                dp = std::max(dp, std::fabs(arm_momentum(x.data()) - p0));
                scale = std::max(scale, energy_scale(x));
                double M[4];
                model.mass_matrix(x.data(), M);
                p_scale = std::max(p_scale, std::fabs(M[0] * x[2]) + std::fabs(M[2] * x[3]));
            }
            INFO("rtol ", rtol, " x0 ", x0[0], " ", x0[1], " ", x0[2], " ", x0[3], ": |dE| ", dE, " (", dE / (rtol * scale),
                 " rtol*scale), |dp0| ", dp, " (", dp / (rtol * p_scale), " rtol*scale)");
            CHECK(dE <= 10 * rtol * scale);
            CHECK(dp <= 10 * rtol * p_scale);
        }
}

TEST_CASE("the result does not depend on whether an output time falls on the torque step") {
    for (Solver s : {Solver::cvode_bdf, Solver::arkode_trbdf2, Solver::rk4}) {
        // dt_out 0.01 has an output at t = 0.2; 0.03 has none there. Compare at 0.03 k.
        Trajectory on = run(s, 1e-8, *paper_torque, {0, 0, 0, 0}, 5, 1e-4, 0.01).trajectory;
        Trajectory off = run(s, 1e-8, *paper_torque, {0, 0, 0, 0}, 5, 1e-4, 0.03).trajectory;
        double e = 0;
        for (std::size_t k = 0; k < off.t.size() && off.t[k] <= 1.0; ++k) {
            std::size_t j = static_cast<std::size_t>(std::lround(off.t[k] / 0.01));
            REQUIRE(std::fabs(on.t[j] - off.t[k]) < 1e-12);
            for (int i = 0; i < 4; ++i) e = std::max(e, std::fabs(on.x[j][i] - off.x[k][i]));
        }
        INFO(solver_name(s), ": difference ", e);
        // Output times are reached by interpolation, not by stepping, and both runs restart at
        // t = 0.2: they take the same steps (rk4 lands on 0.03 k instead: rtol-level).
        CHECK(e < 1e-9);
    }
}

TEST_CASE("torque applied before 0.2 s is zero, after it 0.5, and the CSV column shows it") {
    Trajectory tr = run(Solver::cvode_bdf, 1e-8, *paper_torque).trajectory;
    for (std::size_t k = 0; k < tr.t.size(); ++k) CHECK(tr.u[k][0] == (tr.t[k] < 0.2 - 1e-12 ? 0.0 : 0.5));
    // At rest and upright with no torque, nothing moves until 0.2 s.
    for (std::size_t k = 0; tr.t[k] < 0.2 - 1e-12; ++k)
        for (double v : tr.x[k]) CHECK(v == 0.0);
}

TEST_CASE("signals: values on both sides of a jump, and declared discontinuities") {
    auto s = step_signal(0.2, 0, 0.5);
    CHECK(s->value(0.2) == 0.5);
    CHECK(s->value(0.2, true) == 0.0);
    CHECK(s->discontinuities(0, 5) == std::vector<double>{0.2});
    CHECK(s->discontinuities(0.3, 5).empty());
    auto p = pulse_signal(1, 0.5, 2, 2);
    CHECK(p->value(1.2) == 2);
    CHECK(p->value(1.6) == 0);
    CHECK(p->value(3.1) == 2);
    CHECK(p->discontinuities(0, 4) == std::vector<double>{1, 1.5, 3, 3.5});
    auto pwl = piecewise_linear_signal({0, 1, 1, 2}, {0, 1, 3, 3});
    CHECK(pwl->value(0.5) == doctest::Approx(0.5));
    CHECK(pwl->value(1, true) == 1);
    CHECK(pwl->value(1) == 3);
    CHECK(pwl->value(5) == 3);
    CHECK(pwl->discontinuities(0, 2) == std::vector<double>{1});
    auto sine = sine_signal(2, 0.5, 0, 1);
    CHECK(sine->value(0.5) == doctest::Approx(3));
    CHECK(sine->discontinuities(0, 10).empty());

    std::string dir = test_support::temp_folder("signals");
    test_support::write_file(dir + "/u.csv", "t,tau\n0,0\n1,0.5\n1,1\n");
    auto csv = piecewise_linear_from_csv(dir + "/u.csv");
    CHECK(csv->value(0.5) == doctest::Approx(0.25));
    CHECK(csv->value(1) == 1);
    test_support::write_file(dir + "/bad.csv", "t,tau\n0,0\n1;2\n");
    CHECK_THROWS_WITH(piecewise_linear_from_csv(dir + "/bad.csv"), doctest::Contains("bad.csv:3: expected \"t,value\""));
}

TEST_CASE("the header-only RK4 step matches the runtime's RK4") {
    furuta_paper::Params<double> p;
    double x[4] = {0.1, 0.2, 0.3, 0.4}, u[1] = {0.5};
    rk4_step<furuta_paper_api>(p, x, u, 1e-3);
    auto tau = constant_signal(0.5);
    Trajectory tr = run(Solver::rk4, 1e-6, *tau, {0.1, 0.2, 0.3, 0.4}, 1e-3, 1e-3, 1e-3).trajectory;
    for (int i = 0; i < 4; ++i) CHECK(x[i] == doctest::Approx(tr.x.back()[i]).epsilon(1e-14));
}

TEST_CASE("bad options are rejected before integrating") {
    auto tau = constant_signal(0);
    SimulationOptions o;
    o.rtol = -1;
    CHECK_THROWS_WITH(simulate(model, {0, 0, 0, 0}, {tau.get()}, o), doctest::Contains("tolerances must be positive"));
    o.rtol = 1e-6;
    CHECK_THROWS_WITH(simulate(model, {0, NAN, 0, 0}, {tau.get()}, o), doctest::Contains("initial state is not finite"));
    CHECK_THROWS_WITH(simulate(model, {0, 0, 0, 0}, {}, o), doctest::Contains("1 inputs"));
}
