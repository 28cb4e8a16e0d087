// Dissipation and input maps against derivations written here by hand: generated
// headers of both formulations (and the loop forms, nq > 8), their Jacobians against central
// differences, and the energy of a damped run.
#include <doctest/doctest.h>

#include <Eigen/Dense>

#include <cmath>
#include <random>
#include <vector>

#include "chain_planar_9_driven.hpp"
#include "damped_pendulum.hpp"
#include "damped_pendulum_tree.hpp"
#include "derive_runtime/generated_api.hpp"
#include "derive_runtime/rk4.hpp"
#include "furuta_full.hpp"
#include "furuta_rig.hpp"
#include "geared_double_pendulum.hpp"
#include "mechanics/mechanics.hpp"
#include "io/load_model.hpp"
#include "io/model_file.hpp"
#include "checks/structural_checks.hpp"
#include "test_support.hpp"

DERIVE_API(damped_pendulum);
DERIVE_API(damped_pendulum_tree);
DERIVE_API(geared_double_pendulum);
DERIVE_API(chain_planar_9_driven);
DERIVE_API(furuta_rig);

namespace {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;

double smoothed_sign(double v, double eps) { return v / std::sqrt(v * v + eps * eps); }

/// The pendulum of tests/data/damped_pendulum.toml, by hand (the formula in its comment).
template <class P>
double pendulum_ddth(const P& p, double th, double dth, double V) {
    double torque = -p.m * p.g * p.l * std::sin(th) - p.b * dth - p.Fc * smoothed_sign(dth, p.eps) - p.c * dth * dth * dth +
                    p.kt * (V - p.ke * dth) / p.Rm;
    return torque / (p.m * p.l * p.l);
}

template <class Api>
void check_pendulum() {
    typename Api::template Params<double> p;
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-3, 3), volts(-10, 10);
    for (int s = 0; s < 50; ++s) {
        double q = angle(rng), dq = rate(rng), u = volts(rng), ddq = 0, Qd = 0, Q = 0;
        Api::forward_dynamics(p, &q, &dq, &u, &ddq);
        // ~20 flops on values of order 100: 1e-12 relative is far above round-off.
        CHECK(ddq == doctest::Approx(pendulum_ddth(p, q, dq, u)).epsilon(1e-12));
        Api::dissipative_forces(p, &q, &dq, &Qd);
        CHECK(Qd == doctest::Approx(-p.b * dq - p.Fc * smoothed_sign(dq, p.eps) - p.c * dq * dq * dq).epsilon(1e-12));
        // Inverse dynamics returns what the input must supply: the motor's generalized force.
        Api::inverse_dynamics(p, &q, &dq, &ddq, &Q);
        CHECK(Q == doctest::Approx(p.kt * (u - p.ke * dq) / p.Rm).epsilon(1e-10));
    }
}

/// Central differences of rhs in x and u. Step 1e-6: truncation h² f''' and round-off
/// 1e-16 |f| / h are both about 1e-10 relative; the states stay clear of |dq| < 0.3, where
/// the Coulomb smoothing's curvature (1/eps² for eps = 0.01) would dominate the truncation.
template <class Api>
void check_jacobian_against_differences(std::uint64_t seed) {
    constexpr int nx = Api::nx, nu = Api::nu, nq = Api::nq;
    typename Api::template Params<double> p;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(0.3, 2.5), input(-2, 2), coin(0, 1);
    for (int s = 0; s < 10; ++s) {
        Vec x(nx), u(nu + 1);
        for (int i = 0; i < nq; ++i) {
            x[i] = angle(rng);
            x[nq + i] = rate(rng) * (coin(rng) < 0.5 ? -1 : 1);
        }
        for (int j = 0; j < nu; ++j) u[j] = input(rng);
        Mat A(nx, nx), B(nx, nu + 1), A_fd(nx, nx), B_fd(nx, nu + 1);
        Api::rhs_jacobian(p, x.data(), u.data(), A.data(), B.data());
        const double h = 1e-6;
        auto rhs = [&](const Vec& xs, const Vec& us) {
            Vec dx(nx);
            Api::rhs(p, xs.data(), us.data(), dx.data());
            return dx;
        };
        for (int k = 0; k < nx; ++k) {
            Vec e = Vec::Zero(nx);
            e[k] = h;
            A_fd.col(k) = (rhs(x + e, u) - rhs(x - e, u)) / (2 * h);
        }
        for (int j = 0; j < nu; ++j) {
            Vec e = Vec::Zero(nu + 1);
            e[j] = h;
            B_fd.col(j) = (rhs(x, u + e) - rhs(x, u - e)) / (2 * h);
        }
        INFO(Api::name, " sample ", s);
        CHECK((A - A_fd).cwiseAbs().maxCoeff() <= 1e-6 * (1 + A.cwiseAbs().maxCoeff()));
        if (nu > 0) CHECK((B - B_fd).leftCols(nu).cwiseAbs().maxCoeff() <= 1e-6 * (1 + B.leftCols(nu).cwiseAbs().maxCoeff()));
    }
}

}  // namespace

TEST_CASE("damped DC-motor pendulum: forward and inverse dynamics and dissipative forces equal the hand formula, Lagrangian") {
    check_pendulum<damped_pendulum_api>();
}

TEST_CASE("damped DC-motor pendulum: forward and inverse dynamics and dissipative forces equal the hand formula, recursive") {
    check_pendulum<damped_pendulum_tree_api>();
}

TEST_CASE("geared double pendulum: a gearbox and a torque between two links through their input maps, by hand") {
    geared_double_pendulum::Params<double> p;
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-3, 3), torque(-1, 1);
    for (int s = 0; s < 50; ++s) {
        double q[2] = {angle(rng), angle(rng)}, dq[2] = {rate(rng), rate(rng)}, u[2] = {torque(rng), torque(rng)}, ddq[2];
        geared_double_pendulum::forward_dynamics(p, q, dq, u, ddq);
        // Absolute angles: M = [[(m1 + m2) l1², m2 l1 l2 cos(th1 − th2)], [·, m2 l2²]],
        // h = [m2 l1 l2 sin(th1 − th2) dth2² + (m1 + m2) g l1 sin th1, −m2 l1 l2 sin(th1 − th2) dth1² + m2 g l2 sin th2],
        // Q = [N tau_m − tau − b1 dth1 + be (dth2 − dth1), tau − be (dth2 − dth1)].
        const double d = q[0] - q[1], rel = dq[1] - dq[0], a = p.m2 * p.l1 * p.l2;
        Eigen::Matrix2d M;
        M << (p.m1 + p.m2) * p.l1 * p.l1, a * std::cos(d), a * std::cos(d), p.m2 * p.l2 * p.l2;
        Eigen::Vector2d h(a * std::sin(d) * dq[1] * dq[1] + (p.m1 + p.m2) * p.g * p.l1 * std::sin(q[0]),
                          -a * std::sin(d) * dq[0] * dq[0] + p.m2 * p.g * p.l2 * std::sin(q[1]));
        Eigen::Vector2d Q(p.N * u[0] - u[1] - p.b1 * dq[0] + p.be * rel, u[1] - p.be * rel);
        Eigen::Vector2d expected = M.ldlt().solve(Q - h);
        // A 2×2 solve of O(10) values, condition < 100: 1e-11 relative is round-off with margin.
        CHECK(ddq[0] == doctest::Approx(expected[0]).epsilon(1e-11));
        CHECK(ddq[1] == doctest::Approx(expected[1]).epsilon(1e-11));
    }
}

TEST_CASE("nine-link chain with friction and input maps: the loop forms equal M ddq = Qu + Qd - C dq - G written by hand") {
    namespace c9 = chain_planar_9_driven;
    c9::Params<double> p;
    constexpr int n = c9::nq;
    std::mt19937_64 rng(13);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-2, 2), input(-1, 1);
    for (int s = 0; s < 20; ++s) {
        Vec q(n), dq(n), u(c9::nu), ddq(n), G(n), Qd(n), Q(n);
        Mat M(n, n), C(n, n);
        for (int i = 0; i < n; ++i) {
            q[i] = angle(rng);
            dq[i] = rate(rng);
        }
        for (int j = 0; j < c9::nu; ++j) u[j] = input(rng);
        c9::forward_dynamics(p, q.data(), dq.data(), u.data(), ddq.data());
        c9::mass_matrix(p, q.data(), M.data());
        c9::coriolis_matrix(p, q.data(), dq.data(), C.data());
        c9::gravity(p, q.data(), G.data());
        c9::dissipative_forces(p, q.data(), dq.data(), Qd.data());
        // The model file's dissipation and inputs, by hand (u = [tau1, V, tau_m, tau68]).
        Vec Qd_hand = -p.b * dq, Qu = Vec::Zero(n);
        Qd_hand[2] -= p.Fc * smoothed_sign(dq[2], p.eps);
        Qd_hand[4] -= p.c * dq[4] * dq[4] * dq[4];
        Qu[0] = u[0];
        Qu[1] = p.kt * (u[1] - p.ke * dq[1]) / p.Rm;
        Qu[3] = p.N * u[2];
        Qu[6] = Qu[7] = u[3];
        INFO("sample ", s);
        CHECK((Qd - Qd_hand).cwiseAbs().maxCoeff() <= 1e-14);
        // Residual of M ddq = Qu + Qd − C dq − G relative to its largest term (round-off of
        // the recursions and the solve: ~1e-13; the chain's M has condition ~1e3).
        Vec residual = M * ddq - (Qu + Qd_hand - C * dq - G);
        double scale = (M * ddq).cwiseAbs().maxCoeff() + (C * dq).cwiseAbs().maxCoeff() + G.cwiseAbs().maxCoeff();
        CHECK(residual.cwiseAbs().maxCoeff() <= 1e-10 * scale);
        c9::inverse_dynamics(p, q.data(), dq.data(), ddq.data(), Q.data());
        CHECK((Q - Qu).cwiseAbs().maxCoeff() <= 1e-10 * scale);
    }
}

TEST_CASE("furuta_rig: the frictionless full model's M, C, G with the motor and the friction written by hand") {
    furuta_rig::Params<double> p;
    furuta_full::Params<double> full;  // the same Table 2 values
    CHECK(p.m1 == full.m1);
    CHECK(p.I0 == full.I0);
    std::mt19937_64 rng(14);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-5, 5), volts(-10, 10);
    for (int s = 0; s < 50; ++s) {
        double q[2] = {angle(rng), angle(rng)}, dq[2] = {rate(rng), rate(rng)}, V = volts(rng), ddq[2], M[4], C[4], G[2];
        furuta_rig::forward_dynamics(p, q, dq, &V, ddq);
        furuta_full::mass_matrix(full, q, M);
        furuta_full::coriolis_matrix(full, q, dq, C);
        furuta_full::gravity(full, q, G);
        // M q̈ = [kt (V − ke θ̇0)/R − b0 θ̇0; −b1 θ̇1] − C q̇ − G.
        Eigen::Map<Eigen::Matrix2d> Mm(M), Cm(C);
        Eigen::Vector2d Q(p.kt * (V - p.ke * dq[0]) / p.R - p.b0 * dq[0], -p.b1 * dq[1]);
        Eigen::Vector2d expected = Mm.ldlt().solve(Q - Cm * Eigen::Vector2d(dq[0], dq[1]) - Eigen::Vector2d(G[0], G[1]));
        // Two generated headers, each within round-off of exact: 1e-11 relative with margin.
        CHECK(ddq[0] == doctest::Approx(expected[0]).epsilon(1e-11));
        CHECK(ddq[1] == doctest::Approx(expected[1]).epsilon(1e-11));
    }
}

TEST_CASE("rhs_jacobian's A and B equal central differences of rhs with dissipation and input maps") {
    check_jacobian_against_differences<damped_pendulum_api>(21);
    check_jacobian_against_differences<damped_pendulum_tree_api>(22);
    check_jacobian_against_differences<geared_double_pendulum_api>(23);
    check_jacobian_against_differences<chain_planar_9_driven_api>(24);
    check_jacobian_against_differences<furuta_rig_api>(25);
}

TEST_CASE("a damped run loses energy at the rate of the dissipative forces and never gains any") {
    // RK4 at h = 1e-3 s over 10 s, input off (the motor's back-EMF then brakes too).
    using Api = damped_pendulum_api;
    Api::Params<double> p;
    double x[2] = {2.5, 0.0}, u = 0, h = 1e-3;
    auto energy = [&](const double* s) { return Api::kinetic_energy(p, s, s + 1) + Api::potential_energy(p, s); };
    auto power = [&](const double* s) {  // (Qd + Qu(u = 0)) · dq: what the damping and the braking motor take
        double Qd = 0;
        Api::dissipative_forces(p, s, s + 1, &Qd);
        return (Qd - p.kt * p.ke * s[1] / p.Rm) * s[1];
    };
    const double E0 = energy(x);
    double E = E0, work = 0, largest_rise = 0;
    for (int k = 0; k < 10000; ++k) {
        double before = power(x);
        derive_runtime::rk4_step<Api>(p, x, &u, h);
        double after = power(x), E1 = energy(x);
        work += h * (before + after) / 2;
        largest_rise = std::max(largest_rise, E1 - E);
        E = E1;
    }
    // RK4's energy error per step is ~h⁵ ≈ 1e-15 J here: any rise above 1e-12 J would be the
    // model adding energy, not the integrator.
    CHECK(largest_rise <= 1e-12);
    CHECK(E < E0 - 0.5 * (E0 - (-p.m * p.g * p.l)));  // it lost more than half of what it had above rest
    // E(T) − E(0) = ∫ Q·dq dt; trapezoid at h = 1e-3 on a smooth power: error ~1e-6 of the work.
    CHECK(E - E0 == doctest::Approx(work).epsilon(1e-5));
}

TEST_CASE("equations and structural checks of a model with dissipation and input maps") {
    derive::Model model = derive::load_model_file(test_support::source_path("tests/data/geared_double_pendulum.toml"));
    derive::Mechanics mech = derive::derive_mechanics(model);
    bool found = false;
    for (const derive::CheckResult& r : derive::structural_checks(model, mech)) {
        INFO(r.name, ": ", r.detail);
        CHECK(r.passed);
        found = found || r.name == "dissipation removes energy: Qd . dq <= 0";
    }
    CHECK(found);
    // Q = Qu + Qd exactly as written in the file's comment.
    const auto sym = model.symbols();
    GiNaC::ex rel = sym.at("dth2") - sym.at("dth1");
    GiNaC::ex Q0 = sym.at("N") * sym.at("tau_m") - sym.at("tau") - sym.at("b1") * sym.at("dth1") + sym.at("be") * rel;
    GiNaC::ex Q1 = sym.at("tau") - sym.at("be") * rel;
    CHECK(GiNaC::expand(mech.Q(0, 0) - Q0).is_zero());
    CHECK(GiNaC::expand(mech.Q(1, 0) - Q1).is_zero());
    CHECK(GiNaC::expand(mech.Qu(0, 0) - (sym.at("N") * sym.at("tau_m") - sym.at("tau"))).is_zero());
}

TEST_CASE("derive equations prints Q, its parts and R in text, LaTeX and HTML") {
    using test_support::derive_binary;
    using test_support::run;
    const std::string model = test_support::source_path("tests/data/damped_pendulum.toml");
    auto text = run(derive_binary() + " equations '" + model + "'");
    REQUIRE(text.status == 0);
    // Expanded, not under a common denominator.
    CHECK(text.out.find("Q_u = kt*V/Rm - dth*ke*kt/Rm") != std::string::npos);
    CHECK(text.out.find("Q_d = -b*dth - c*dth^3 - dth*Fc/sqrt(dth^2 + eps^2)") != std::string::npos);
    CHECK(text.out.find("R = c*dth^4/4") != std::string::npos);
    auto latex = run(derive_binary() + " equations '" + model + "' --format latex");
    REQUIRE(latex.status == 0);
    CHECK(latex.out.find("Q_d = ") != std::string::npos);
    CHECK(latex.out.find("\\sqrt{") != std::string::npos);
    auto html = run(derive_binary() + " equations '" + model + "' --format html");
    REQUIRE(html.status == 0);
    CHECK(html.out.find("<msub><mi>Q</mi><mi>d</mi></msub><mo>=</mo>") != std::string::npos);
    CHECK(html.out.find("Dissipation function") != std::string::npos);
}
