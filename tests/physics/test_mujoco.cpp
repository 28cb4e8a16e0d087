// The full rigid-body model against MuJoCo, an independent multibody engine; and the paper's
// model against MuJoCo, which must not agree.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "derive_runtime/generated_api.hpp"
#include "derive_runtime/model.hpp"
#include "derive_runtime/simulate.hpp"
#include "furuta_full.hpp"
#include "furuta_rig.hpp"
#include "furuta_paper.hpp"
#include "mujoco_furuta.hpp"

DERIVE_API(furuta_full);
DERIVE_API(furuta_paper);

using namespace derive_runtime;

namespace {

// MuJoCo rejects inertias below ~1e-15; the rod's axial inertia is this in both models. Its
// effect is Ia/I1 ≈ 4e-8 of the arm's inertia, far below every tolerance here.
constexpr double axial = 1e-10;

validation::FurutaMachine machine() {
    furuta_full::Params<double> p;
    return {p.m1, p.L0, p.l1, p.I0, p.I1, axial, p.g};
}

furuta_full::Params<double> full_params() {
    furuta_full::Params<double> p;
    p.Ia = axial;
    return p;
}

double rel(double a, double b, double scale) { return std::fabs(a - b) / scale; }

template <class Traj>
double max_difference(const Trajectory& a, const Traj& b) {
    REQUIRE(a.t.size() == b.t.size());
    double e = 0;
    for (std::size_t k = 0; k < a.t.size(); ++k) {
        REQUIRE(std::fabs(a.t[k] - b.t[k]) < 1e-9);
        for (int i = 0; i < 4; ++i) e = std::max(e, std::fabs(a.x[k][i] - b.x[k][i]) / (1 + std::fabs(b.x[k][i])));
    }
    return e;
}

double max_difference(const validation::MujocoTrajectory& a, const validation::MujocoTrajectory& b) {
    double e = 0;
    for (std::size_t k = 0; k < a.t.size(); ++k)
        for (int i = 0; i < 4; ++i) e = std::max(e, std::fabs(a.x[k][i] - b.x[k][i]) / (1 + std::fabs(b.x[k][i])));
    return e;
}

Trajectory ours(Model& model, double t_end, double rtol = 1e-12) {
    model.set_parameter("Ia", axial);
    auto tau = step_signal(0.2, 0.0, 0.5);
    SimulationOptions o;
    o.solver = Solver::arkode_erk;
    o.rtol = rtol;
    o.atol = rtol * 1e-2;
    o.t_end = t_end;
    o.max_steps = 10000000;
    SimulationResult r = simulate(model, {0, 0, 0, 0}, {tau.get()}, o);
    REQUIRE(r.complete);
    return r.trajectory;
}

}  // namespace

TEST_CASE("MuJoCo's mass matrix equals the generated M of the full model at 50 random states") {
    validation::MujocoFuruta mj(machine(), 1e-4);
    auto p = full_params();
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI);
    for (int k = 0; k < 50; ++k) {
        double q[2] = {angle(rng), angle(rng)}, Mm[4], Mg[4];
        mj.mass_matrix(q, Mm);
        furuta_full::mass_matrix(p, q, Mg);
        double scale = std::max({std::fabs(Mg[0]), std::fabs(Mg[1]), std::fabs(Mg[3])});
        for (int i = 0; i < 4; ++i) {
            INFO("state ", k, " entry ", i, ": MuJoCo ", Mm[i], " generated ", Mg[i]);
            // Both are exact formulas evaluated in double: agreement to rounding, 1e-10 relative.
            CHECK(rel(Mm[i], Mg[i], scale) < 1e-10);
        }
    }
}

TEST_CASE("MuJoCo's bias forces equal C dq + G of the full model at 50 random states") {
    validation::MujocoFuruta mj(machine(), 1e-4);
    auto p = full_params();
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-20, 20);
    for (int k = 0; k < 50; ++k) {
        double q[2] = {angle(rng), angle(rng)}, dq[2] = {rate(rng), rate(rng)}, h[2], C[4], G[2];
        mj.bias(q, dq, h);
        furuta_full::coriolis_matrix(p, q, dq, C);
        furuta_full::gravity(p, q, G);
        double ours0 = C[0] * dq[0] + C[2] * dq[1] + G[0], ours1 = C[1] * dq[0] + C[3] * dq[1] + G[1];
        double scale = std::max({std::fabs(ours0), std::fabs(ours1), 1e-12});
        INFO("state ", k, ": MuJoCo ", h[0], " ", h[1], ", generated ", ours0, " ", ours1);
        CHECK(rel(h[0], ours0, scale) < 1e-10);
        CHECK(rel(h[1], ours1, scale) < 1e-10);
    }
}

TEST_CASE("the paper experiment: the full model follows MuJoCo, the paper's model does not") {
    const double t_end = 5;
    // MuJoCo's RK4 at two steps: the difference bounds its own error (4th order: the finer run
    // is ~16× closer to the exact solution than the two are to each other).
    validation::MujocoFuruta coarse(machine(), 1e-4), fine(machine(), 5e-5);
    auto mj_coarse = coarse.simulate({0, 0, 0, 0}, t_end, 0.01, 0.2, 0.5);
    auto mj_fine = fine.simulate({0, 0, 0, 0}, t_end, 0.01, 0.2, 0.5);
    double mujoco_error = max_difference(mj_coarse, mj_fine) / 15;
    // Ours: Dormand–Prince at rtol 1e-12; its error is bounded the same way, against rtol 1e-10.
    GeneratedModel<furuta_full_api> full;
    Trajectory full_tight = ours(full, t_end);
    double our_error = max_difference(ours(full, t_end, 1e-10), full_tight);

    double tolerance = 10 * (mujoco_error + our_error);
    double full_vs_mujoco = max_difference(full_tight, mj_fine);

    GeneratedModel<furuta_paper_api> paper;
    auto paper_tight = ours(paper, t_end);  // ("Ia" is not a parameter of the paper's model)
    double paper_vs_mujoco = max_difference(paper_tight, mj_fine);

    // Over the first second only, before the arm's spin-up amplifies every difference.
    auto first_second = [](const auto& traj) {
        std::remove_cv_t<std::remove_reference_t<decltype(traj)>> out;
        for (std::size_t k = 0; k < traj.t.size() && traj.t[k] <= 1.0 + 1e-12; ++k) {
            out.t.push_back(traj.t[k]);
            out.x.push_back(traj.x[k]);
        }
        return out;
    };
    Trajectory paper_1s = first_second(paper_tight);
    paper_1s.u.resize(paper_1s.t.size());
    double paper_vs_mujoco_1s = max_difference(paper_1s, first_second(mj_fine));

    std::printf("MuJoCo validation, 5 s experiment: MuJoCo RK4 error estimate %.2e, ours %.2e, tolerance %.2e;\n"
                "  full model vs MuJoCo %.2e (relative to 1 + |x|); paper model vs MuJoCo %.2e (first second: %.2e)\n",
                mujoco_error, our_error, tolerance, full_vs_mujoco, paper_vs_mujoco, paper_vs_mujoco_1s);
    CHECK(full_vs_mujoco <= tolerance);
    // The paper's model misses ½ I1 dθ0² sin²θ1: its trajectory leaves MuJoCo's by far more
    // than both integrators' errors: at least 1000 times the tolerance.
    CHECK(paper_vs_mujoco > 1000 * tolerance);
    CHECK(paper_vs_mujoco_1s > 100 * tolerance);
}

// MuJoCo's joint damping against the model's `damping`, and its motor driven by the
// torque the DC motor gives (kt (V - ke dtheta0)/R, computed here by hand) against furuta_rig's
// voltage input. MuJoCo's frictionloss is a hard constraint, unlike the smoothed Coulomb
// friction, so only viscous damping is compared.
TEST_CASE("furuta_rig: viscous damping and the DC motor equal MuJoCo's joint damping and motor torque") {
    furuta_rig::Params<double> p;
    p.Ia = axial;
    validation::MujocoFuruta mj(machine(), 1e-4);
    mj.set_damping(p.b0, p.b1);
    std::mt19937_64 rng(31);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI), rate(-5, 5), volts(-10, 10);
    double worst = 0;
    for (int s = 0; s < 50; ++s) {
        double q[2] = {angle(rng), angle(rng)}, dq[2] = {rate(rng), rate(rng)}, V = volts(rng), ddq[2], ddq_mj[2];
        furuta_rig::forward_dynamics(p, q, dq, &V, ddq);
        mj.accelerations(q, dq, p.kt * (V - p.ke * dq[0]) / p.R, ddq_mj);
        double scale = 1 + std::max(std::fabs(ddq_mj[0]), std::fabs(ddq_mj[1]));
        worst = std::max({worst, rel(ddq[0], ddq_mj[0], scale), rel(ddq[1], ddq_mj[1], scale)});
    }
    std::printf("furuta_rig vs MuJoCo with damping and the motor torque: largest relative difference in ddq %.2e\n", worst);
    // As for M and the bias above: two exact computations in double, 1e-10 with margin.
    CHECK(worst <= 1e-10);
}
