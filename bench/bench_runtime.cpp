// Benchmark: the paper's 5 s experiment with each solver at rtol 1e-6 (wall time, steps,
// right-hand-side evaluations), and the runtime's overhead per step against bare
// forward_dynamics calls. All figures and ratios come from this one run.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "derive_runtime/generated_api.hpp"
#include "derive_runtime/model.hpp"
#include "derive_runtime/rk4.hpp"
#include "derive_runtime/simulate.hpp"
#include "furuta_paper.hpp"

DERIVE_API(furuta_paper);

using namespace derive_runtime;
using Clock = std::chrono::steady_clock;

namespace {

template <class F>
double median_seconds(int reps, F&& f) {
    std::vector<double> t;
    for (int r = 0; r < reps; ++r) {
        auto start = Clock::now();
        f();
        t.push_back(std::chrono::duration<double>(Clock::now() - start).count());
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

volatile double sink;

}  // namespace

int main() {
    GeneratedModel<furuta_paper_api> model;
    auto tau = step_signal(0.2, 0.0, 0.5);
    const int reps = 15;

    // A bare forward_dynamics call, on states along the experiment's trajectory.
    SimulationOptions probe;
    probe.rtol = 1e-8;
    probe.atol = 1e-11;
    Trajectory states = simulate(model, {0, 0, 0, 0}, {tau.get()}, probe).trajectory;
    furuta_paper::Params<double> p;
    const long calls = 2000000;
    double fd_seconds = median_seconds(reps, [&] {
        double ddq[2], acc = 0;
        for (long i = 0; i < calls; ++i) {
            const auto& x = states.x[static_cast<std::size_t>(i) % states.x.size()];
            double u = states.u[static_cast<std::size_t>(i) % states.u.size()][0];
            furuta_paper::forward_dynamics(p, x.data(), x.data() + 2, &u, ddq);
            acc += ddq[0];
        }
        sink = acc;
    });
    const double fd_ns = fd_seconds / calls * 1e9;
    // The same calls, each one's input depending on the previous one's output, as in an
    // integrator: no overlap of consecutive calls by the out-of-order core.
    double chained_seconds = median_seconds(reps, [&] {
        double x[4] = {0.1, 0.2, 0.3, 0.4}, ddq[2], u = 0.5;
        for (long i = 0; i < calls; ++i) {
            furuta_paper::forward_dynamics(p, x, x + 2, &u, ddq);
            x[1] += 1e-9 * ddq[1];
            x[3] += 1e-9 * ddq[0];
        }
        sink = x[1];
    });
    const double chained_ns = chained_seconds / calls * 1e9;
    std::printf("bare forward_dynamics: %.2f ns per call independent, %.2f ns chained (each on the previous result)\n\n", fd_ns,
                chained_ns);

    std::printf("paper experiment (5 s, torque step at 0.2 s, output every 0.01 s), median of %d runs:\n", reps);
    std::printf("  %-14s %9s %8s %10s %9s %14s\n", "solver", "wall [ms]", "steps", "rhs evals", "jac evals", "overhead/step");
    for (Solver s : {Solver::cvode_bdf, Solver::cvode_adams, Solver::arkode_trbdf2, Solver::arkode_erk, Solver::rk4}) {
        SimulationOptions o;
        o.solver = s;
        o.rtol = 1e-6;
        o.atol = 1e-9;
        o.step = 1e-4;
        SimulationResult r;
        double wall = median_seconds(reps, [&] { r = simulate(model, {0, 0, 0, 0}, {tau.get()}, o); });
        // What the runtime adds per step beyond its right-hand-side evaluations.
        double overhead_ns = (wall - static_cast<double>(r.stats.rhs_evals) * fd_ns * 1e-9) / static_cast<double>(r.stats.steps) * 1e9;
        std::printf("  %-14s %9.3f %8ld %10ld %9ld %11.0f ns%s\n", solver_name(s), wall * 1e3, r.stats.steps, r.stats.rhs_evals,
                    r.stats.jac_evals, overhead_ns, s == Solver::rk4 ? "  (h = 1e-4)" : "");
        if (s == Solver::rk4) {
            double bound = 4.0 * static_cast<double>(r.stats.steps) * fd_ns * 1e-9;
            double chained_bound = 4.0 * static_cast<double>(r.stats.steps) * chained_ns * 1e-9;
            std::printf("\nrk4 at h = 1e-4: %.3f ms against 4 x steps x forward_dynamics = %.3f ms (independent calls): ratio %.3f;"
                        "\n                 against %.3f ms (chained calls, as RK4's stages are): ratio %.3f (target <= 1.5)\n",
                        wall * 1e3, bound * 1e3, wall / bound, chained_bound * 1e3, wall / chained_bound);
            // The header-only stepper, without the runtime (no signals, no checks).
            double bare = median_seconds(reps, [&] {
                double x[4] = {0, 0, 0, 0};
                for (long k = 0; k < 50000; ++k) {
                    double u = k < 2000 ? 0.0 : 0.5;
                    rk4_step<furuta_paper_api>(p, x, &u, 1e-4);
                }
                sink = x[0];
            });
            std::printf("header-only rk4_step, same 50000 steps: %.3f ms: ratio %.3f (independent), %.3f (chained)\n", bare * 1e3,
                        bare / bound, bare / chained_bound);
        }
    }
    return 0;
}
