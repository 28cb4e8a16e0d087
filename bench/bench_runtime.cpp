// Benchmark: the paper's 5 s experiment with each solver at rtol 1e-6 (wall time, steps,
// right-hand-side evaluations), the runtime's overhead per step against bare
// forward_dynamics calls, the header-only dopri5 against its right-hand-side floor, and
// against SciPy's LSODA on the same problem (python3 run by this program, timed in-process
// there). All figures and ratios come from this one run.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "derive_runtime/generated_api.hpp"
#include "derive_runtime/dopri5.hpp"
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

// The same experiment for SciPy: the paper's eqs. (32)-(33) solved for ddq (as
// hand_written_furuta.hpp), scipy.integrate.solve_ivp with LSODA at rtol 1e-6, atol 1e-9,
// restarted at the torque step, output every 0.01 s; the median of 15 runs, timed inside
// Python (so the interpreter's start-up does not count). Prints "<ms> <rhs evaluations>".
const char* scipy_script = R"(
import math, time
import numpy as np
from scipy.integrate import solve_ivp
m1, L0, l1, g, I0, I1 = 0.2866, 0.201, 0.154985, 9.81, 0.0052, 0.0023
a, b, c, d, e, mgl = I0 + m1*L0*L0, m1*l1*l1, m1*L0*l1, I1 + m1*l1*l1, 2*m1*l1*l1, m1*g*l1
calls = [0]
def f(t, x, tau):
    calls[0] += 1
    s, co = math.sin(x[1]), math.cos(x[1])
    m00, m01 = a + b*s*s, c*co
    b0 = tau + s*x[3]*(c*x[3] - e*co*x[2])
    b1 = s*(b*co*x[2]*x[2] + mgl)
    inv = 1/(m00*d - m01*m01)
    return [x[2], x[3], (d*b0 - m01*b1)*inv, (m00*b1 - m01*b0)*inv]
def run():
    r1 = solve_ivp(f, (0, 0.2), [0, 0, 0, 0], method='LSODA', rtol=1e-6, atol=1e-9, t_eval=np.arange(0, 21)/100, args=(0.0,))
    r2 = solve_ivp(f, (0.2, 5), r1.y[:, -1], method='LSODA', rtol=1e-6, atol=1e-9, t_eval=np.arange(20, 501)/100, args=(0.5,))
    return r2.y[:, -1]
times = []
for _ in range(15):
    calls[0] = 0
    start = time.perf_counter()
    end = run()
    times.append(time.perf_counter() - start)
times.sort()
print('%.4f %d %.6f' % (times[len(times)//2]*1e3, calls[0], end[1]))
)";

/// Runs the script with the python3 that has SciPy (found by CMake); "" if it cannot.
std::string run_scipy() {
    std::string command = std::string(DERIVE_PYTHON3) + " -c \"$DERIVE_BENCH_SCRIPT\" 2>/dev/null";
    ::setenv("DERIVE_BENCH_SCRIPT", scipy_script, 1);
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) return "";
    std::array<char, 256> buf{};
    std::string out;
    while (std::fgets(buf.data(), buf.size(), pipe)) out += buf.data();
    return ::pclose(pipe) == 0 ? out : "";
}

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
    double erk_wall = 0, dp5_runtime_wall = 0;
    for (Solver s : {Solver::cvode_bdf, Solver::cvode_adams, Solver::arkode_trbdf2, Solver::arkode_erk, Solver::dp5, Solver::rk4}) {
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
        if (s == Solver::arkode_erk) erk_wall = wall;
        if (s == Solver::dp5) dp5_runtime_wall = wall;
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

    // The header-only Dormand–Prince alone, as an embedded user runs it: u held, a restart at
    // the torque step, outputs every 0.01 s by its dense output (into a fixed array).
    long dp5_evals = 0, dp5_steps = 0;
    static double samples[501][4];
    double dp5_wall = median_seconds(reps, [&] {
        Dopri5<furuta_paper_api::nx> ode;
        ode.set_tolerances(1e-6, 1e-9);
        double u[1] = {0}, x0[4] = {0, 0, 0, 0};
        auto f = model_rhs<furuta_paper_api>(p, u);
        int k = 0;
        ode.start(f, 0.0, x0);
        for (double stop : {0.2, 5.0}) {
            if (stop > 0.2) {
                u[0] = 0.5;
                ode.start(f, ode.time(), ode.state());
            }
            for (; k <= 500 && k / 100.0 <= stop; ++k) {
                while (ode.time() < k / 100.0) ode.step(f, stop);
                ode.interpolate(k / 100.0, samples[k]);
            }
        }
        dp5_evals = ode.statistics().rhs_evals;
        dp5_steps = ode.statistics().steps;
        sink = samples[500][1];
    });
    // One rhs call (forward_dynamics plus the copy of dq), independent and chained.
    double rhs_seconds = median_seconds(reps, [&] {
        double dx[4], acc = 0;
        for (long i = 0; i < calls; ++i) {
            const auto& x = states.x[static_cast<std::size_t>(i) % states.x.size()];
            double u = states.u[static_cast<std::size_t>(i) % states.u.size()][0];
            furuta_paper::rhs(p, x.data(), &u, dx);
            acc += dx[2];
        }
        sink = acc;
    });
    double rhs_chained_seconds = median_seconds(reps, [&] {
        double x[4] = {0.1, 0.2, 0.3, 0.4}, dx[4], u = 0.5;
        for (long i = 0; i < calls; ++i) {
            furuta_paper::rhs(p, x, &u, dx);
            x[1] += 1e-9 * dx[3];
            x[3] += 1e-9 * dx[2];
        }
        sink = x[1];
    });
    const double rhs_ns = rhs_seconds / calls * 1e9, rhs_chained_ns = rhs_chained_seconds / calls * 1e9;
    const double floor_independent = static_cast<double>(dp5_evals) * rhs_ns * 1e-9;
    const double floor_chained = static_cast<double>(dp5_evals) * rhs_chained_ns * 1e-9;
    std::printf("\nheader-only dopri5 (Dopri5<4>), the same experiment at rtol 1e-6: %.3f ms, %ld steps, %ld rhs evaluations\n",
                dp5_wall * 1e3, dp5_steps, dp5_evals);
    std::printf("  one rhs call: %.2f ns independent, %.2f ns chained\n", rhs_ns, rhs_chained_ns);
    std::printf("  ratio to the right-hand-side floor (evaluations x one call): %.3f (independent calls), %.3f (chained, as the "
                "stages are) (target <= 1.5)\n",
                dp5_wall / floor_independent, dp5_wall / floor_chained);
    std::printf("  against arkode-erk (SUNDIALS, same method): %.1fx faster; the runtime's dp5 stepper: %.3f ms (%.1fx the bare header)\n",
                erk_wall / dp5_wall, dp5_runtime_wall * 1e3, dp5_runtime_wall / dp5_wall);

    std::string scipy = run_scipy();
    double scipy_ms = 0, scipy_theta1 = 0;
    long scipy_evals = 0;
    if (!scipy.empty() && std::sscanf(scipy.c_str(), "%lf %ld %lf", &scipy_ms, &scipy_evals, &scipy_theta1) == 3) {
        std::printf("SciPy solve_ivp LSODA, same problem and tolerances, in-process (median of 15): %.3f ms, %ld rhs evaluations, "
                    "theta1(5) = %.4f (dopri5: %.4f)\n",
                    scipy_ms, scipy_evals, scipy_theta1, samples[500][1]);
        std::printf("  dopri5 is %.0fx faster than SciPy's LSODA (target >= 50)\n", scipy_ms * 1e-3 / dp5_wall);
    } else {
        std::printf("SciPy: not measured (%s with scipy not found: install python3-scipy)\n", DERIVE_PYTHON3);
    }
    return 0;
}
