// The runtime on the paper's experiment: solver agreement, convergence, conservation, restarts
// at discontinuities, signals.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "derive_runtime/generated_api.hpp"
#include "derive_runtime/model.hpp"
#include "derive_runtime/dopri5.hpp"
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
    for (Solver s : {Solver::cvode_bdf, Solver::cvode_adams, Solver::arkode_trbdf2, Solver::arkode_erk, Solver::rk4, Solver::dp5}) {
        SimulationResult r = run(s, 1e-8, *paper_torque);
        double e = max_error(r.trajectory, reference(), 1.0);
        INFO(solver_name(s), ": error ", e, " over the first second");
        // Before the arm spins up, the global error stays within a few thousand times the
        // tolerance (measured: 2e-6 to 4e-5); after, errors are amplified by the pendulum's
        // fast oscillation (see the next test and docs/runtime.md, "Which solver").
        CHECK(e < 1e-4);
        CHECK(r.trajectory.t.size() == 501);
    }
}

TEST_CASE("the error falls with the tolerance, over the whole 5 s") {
    for (Solver s : {Solver::cvode_bdf, Solver::cvode_adams, Solver::arkode_trbdf2, Solver::arkode_erk, Solver::dp5}) {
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

TEST_CASE("statistics are totals over restarts: one segment and twenty restarts of the same motion") {
    // The same free motion; a piecewise-linear signal that stays 0 declares 20 kinks, so the
    // integration restarts 20 times without the input changing.
    auto none = constant_signal(0);
    std::vector<double> times, zeros;
    for (int k = 1; k <= 20; ++k) {
        times.push_back(0.05 * k);
        zeros.push_back(0);
    }
    auto kinks = piecewise_linear_signal(times, zeros);
    std::vector<double> x0 = {0, 2.5, 4, -3};
    for (Solver s : {Solver::cvode_bdf, Solver::cvode_adams, Solver::arkode_erk, Solver::arkode_trbdf2, Solver::dp5}) {
        Statistics one = run(s, 1e-8, *none, x0, 1.05).stats, many = run(s, 1e-8, *kinks, x0, 1.05).stats;
        INFO(std::string(solver_name(s)), ": steps ", one.steps, " in one segment, ", many.steps, " with 20 restarts; rhs ", one.rhs_evals, " / ",
             many.rhs_evals);
        CHECK(one.restarts == 1);
        CHECK(many.restarts == 21);
        // Each restart may cost the steps of a fresh start: ARKODE re-estimates h0 and climbs
        // back (measured up to 18 steps per restart, TR-BDF2; bound 20); dp5 keeps its step size
        // and pays for the cut step only (bound 2); CVODE also restarts at order 1 and raises the
        // order one step at a time (measured 13 per restart for Adams, 25 for BDF; bound 30). Never fewer steps in total than one segment minus
        // one per restart (a restart can replace a step that would have ended near it). Before
        // the fix the 20-restart run reported the last segment only (~1/21 of the steps), far
        // outside this band.
        const long per_restart = s == Solver::dp5 ? 2 : (s == Solver::cvode_bdf || s == Solver::cvode_adams) ? 30 : 20;
        CHECK(many.steps >= one.steps - 20);
        CHECK(many.steps <= one.steps + 20 * per_restart);
        CHECK(many.rhs_evals >= one.rhs_evals - 20 * 7);
    }
}

TEST_CASE("dp5: the header-only integrator alone, against the reference, with float, and with dense output") {
    furuta_paper::Params<double> p;
    const Trajectory& ref = reference();
    // The paper experiment by hand: hold u, restart at the torque step, output by interpolation.
    Dopri5<furuta_paper_api::nx> ode;
    ode.set_tolerances(1e-10, 1e-13);
    double u[1] = {0}, x[4] = {0, 0, 0, 0};
    auto f = model_rhs<furuta_paper_api>(p, u);
    double worst = 0;
    std::size_t k = 0;
    for (double stop : {0.2, 1.0}) {
        REQUIRE(ode.start(f, ode.time(), ode.statistics().steps ? ode.state() : x));
        while (k < ref.t.size() && ref.t[k] <= stop) {
            while (ode.time() < ref.t[k]) REQUIRE(ode.step(f, stop) == Dopri5Status::ok);
            double y[4];
            ode.interpolate(ref.t[k], y);
            for (int i = 0; i < 4; ++i) worst = std::max(worst, std::fabs(y[i] - ref.x[k][i]) / (1 + std::fabs(ref.x[k][i])));
            ++k;
        }
        u[0] = 0.5;
    }
    INFO("largest error over 1 s at rtol 1e-10: ", worst);
    // The reference is DP5 at 1e-13; at rtol 1e-10 the global error over the first second is
    // a few hundred times the tolerance at most (the solvers' test above: ≤ 4e-5 at 1e-8), and
    // the 4th-order dense output adds less than the step's own error.
    CHECK(worst < 1e-7);

    // float: the same code for a microcontroller's scalar, at a tolerance float can hold.
    furuta_paper::Params<float> pf;
    Dopri5<furuta_paper_api::nx, float> odef;
    odef.set_tolerances(1e-5f, 1e-7f);
    float uf[1] = {0.5f}, xf[4] = {0.1f, 0.2f, 0.3f, 0.4f};
    auto ff = model_rhs<furuta_paper_api>(pf, uf);
    REQUIRE(odef.start(ff, 0.0f, xf));
    while (odef.time() < 0.5f) REQUIRE(odef.step(ff, 0.5f) == Dopri5Status::ok);
    auto cst = constant_signal(0.5);
    Trajectory dbl = run(Solver::arkode_erk, 1e-11, *cst, {0.1, 0.2, 0.3, 0.4}, 0.5, 1e-4, 0.5).trajectory;
    for (int i = 0; i < 4; ++i) {
        INFO("component ", i);
        // rtol 1e-5 over 0.5 s of a slow motion: a few times 1e-5 relative; 1e-3 leaves room
        // for float rounding (6e-8 per operation over ~1000 steps).
        CHECK(odef.state()[i] == doctest::Approx(dbl.x.back()[static_cast<std::size_t>(i)]).epsilon(1e-3));
    }
    CHECK(sizeof(Dopri5<4>) < 1200);  // all storage inline: 15 arrays of 4 doubles and a few scalars
}

TEST_CASE("dp5 stops with a clear message on a non-finite right-hand side and on too many steps") {
    GeneratedModel<furuta_paper_api> bad;
    bad.set_parameter("g", NAN);
    auto tau = constant_signal(0);
    SimulationOptions o;
    o.solver = Solver::dp5;
    SimulationResult r = simulate(bad, {0, 0.1, 0, 0}, {tau.get()}, o);
    CHECK(!r.complete);
    CHECK(r.error.find("dp5 stopped: non-finite right-hand side at t = 0") != std::string::npos);
    o.max_steps = 2;
    SimulationResult steps = simulate(model, {0, 2.5, 4, -3}, {tau.get()}, o);
    CHECK(!steps.complete);
    CHECK(steps.error.find("dp5 took more than 2 steps") != std::string::npos);
}

TEST_CASE("parameters: an unknown name is an error, never 0.0, and a singular M stops the integration") {
    GeneratedModel<furuta_paper_api> m;
    CHECK_THROWS_WITH(m.parameter("mass"), doctest::Contains("unknown parameter 'mass' of furuta_paper; valid: I0, I1, L0"));
    CHECK(m.parameter("m1") == 0.2866);
    // With no pendulum mass and inertia M[1,1] = I1 + m1 l1² = 0: the runtime (which does not
    // apply the model file's rule, the command line does) must refuse to integrate NaNs.
    m.set_parameter("m1", 0);
    m.set_parameter("I1", 0);
    auto tau = constant_signal(0);
    SimulationOptions o;
    o.solver = Solver::cvode_bdf;
    SimulationResult r = simulate(m, {0, 0, 0, 0}, {tau.get()}, o);
    CHECK(!r.complete);
    CHECK(r.error.find("non-finite right-hand side at t = 0") != std::string::npos);
    ModelInfo info = model.info();
    info.parameter_units = {"kg*m^2", "kg*m^2", "m", "m", "m/s^2", "m", "kg"};
    CHECK(parameter_value_problem(info, "m1", -1).find("a mass must be positive") != std::string::npos);
    CHECK(parameter_value_problem(info, "L0", 0).find("a length must be positive") != std::string::npos);
    CHECK(parameter_value_problem(info, "g", -9.81).empty());
}

namespace {
/// u = −k·(θ1 error), a proportional controller with a counter of its calls.
struct Proportional final : Controller {
    double k = 0;
    mutable long outputs = 0;
    long updates = 0;
    void update(double, const double*) override { ++updates; }
    void output(double, const double* y, double* u) const override {
        ++outputs;
        u[0] = -k * y[2];
    }
};
}  // namespace

TEST_CASE("closed loop: zero-order hold samples at the period, holds u, and equals the open loop when u is constant") {
    Proportional c;
    SimulationOptions o;
    o.solver = Solver::dp5;
    o.rtol = 1e-10;
    o.atol = 1e-13;
    o.t_end = 1;
    ControlOptions zoh;
    zoh.sample_period = 0.01;
    // k = 0: u ≡ 0, so the closed loop is the free motion, whatever the restarts.
    SimulationResult closed = simulate(model, {0, 2.5, 4, -3}, c, o, zoh);
    REQUIRE(closed.complete);
    CHECK(c.updates == 100);  // t = 0, 0.01, ..., 0.99
    CHECK(closed.stats.restarts == 100);
    CHECK(closed.trajectory.mode.size() == closed.trajectory.t.size());
    auto none = constant_signal(0);
    Trajectory open = simulate(model, {0, 2.5, 4, -3}, {none.get()}, o).trajectory;
    // Restarting keeps the accuracy: both runs are within their tolerance of the true motion
    // (a few hundred × rtol over 1 s, as above), so they agree to 1e-7.
    CHECK(max_error(closed.trajectory, open) < 1e-7);

    // With feedback the held u changes only at samples: recorded u at outputs between two
    // samples equals the value of the sample before.
    c.k = 0.01;
    zoh.sample_period = 0.05;
    o.dt_out = 0.01;
    SimulationResult fb = simulate(model, {0, 2.5, 4, -3}, c, o, zoh);
    REQUIRE(fb.complete);
    for (std::size_t k = 0; k + 1 < fb.trajectory.t.size(); ++k) {
        const bool sample = std::fabs(std::remainder(fb.trajectory.t[k], 0.05)) < 1e-9;
        if (!sample && k > 0) CHECK(fb.trajectory.u[k][0] == fb.trajectory.u[k - 1][0]);
    }
    // Continuous control calls output() at every evaluation: many more calls than samples.
    c.outputs = 0;
    ControlOptions continuous;
    SimulationResult cont = simulate(model, {0, 2.5, 4, -3}, c, o, continuous);
    REQUIRE(cont.complete);
    CHECK(c.outputs >= cont.stats.rhs_evals);
}

TEST_CASE("closed loop: quantization and noise as an encoder and a noisy sensor, reproducibly, and bad options refused") {
    struct Recorder final : Controller {
        std::vector<double> seen;
        void update(double, const double* y) override { seen.push_back(y[1]); }
        void output(double, const double*, double* u) const override { u[0] = 0; }
    };
    SimulationOptions o;
    o.solver = Solver::dp5;
    o.t_end = 0.5;
    ControlOptions c;
    c.sample_period = 0.01;
    c.measurement.counts_per_turn = 2048;
    Recorder r;
    REQUIRE(simulate(model, {0, 2.5, 4, -3}, r, o, c).complete);
    const double quantum = 2 * M_PI / 2048;
    for (double v : r.seen) CHECK(std::fabs(v / quantum - std::round(v / quantum)) < 1e-9);
    c.measurement.counts_per_turn = 0;
    c.measurement.noise = 0.01;
    Recorder a, b;
    simulate(model, {0, 2.5, 4, -3}, a, o, c);
    simulate(model, {0, 2.5, 4, -3}, b, o, c);
    CHECK(a.seen == b.seen);  // seeded
    c.measurement.seed = 2;
    Recorder d;
    simulate(model, {0, 2.5, 4, -3}, d, o, c);
    CHECK(a.seen != d.seen);

    ControlOptions bad;
    bad.measurement.noise = 0.1;
    CHECK_THROWS_WITH(simulate(model, {0, 0, 0, 0}, r, o, bad), doctest::Contains("need a sample period"));
    bad.measurement.noise = 0;
    bad.sample_period = -1;
    CHECK_THROWS_WITH(simulate(model, {0, 0, 0, 0}, r, o, bad), doctest::Contains("sample period must be positive"));
    bad.sample_period = 1e-12;
    o.t_end = 100;
    CHECK_THROWS_WITH(simulate(model, {0, 0, 0, 0}, r, o, bad), doctest::Contains("the limit is 10000000"));
}
