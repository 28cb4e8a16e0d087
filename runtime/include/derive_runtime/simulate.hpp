// Integration of a Model with SUNDIALS (CVODE, ARKODE) or RK4, with output at fixed times.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "derive_runtime/model.hpp"
#include "derive_runtime/signals.hpp"

namespace derive_runtime {

enum class Solver {
    cvode_bdf,      // CVODE, BDF orders 1-5, Newton with the dense analytic Jacobian
    cvode_adams,    // CVODE, Adams-Moulton orders 1-12, fixed-point iteration (no Jacobian)
    arkode_trbdf2,  // ARKODE DIRK, ARKODE_TRBDF2_3_3_2: the method of MATLAB's ode23tb
    arkode_erk,     // ARKODE explicit, Dormand-Prince 5(4)
    rk4,            // fixed-step classical Runge-Kutta 4
};
Solver parse_solver(const std::string& name);  // throws std::invalid_argument
const char* solver_name(Solver s);
std::vector<std::string> solver_names();

struct SimulationOptions {
    Solver solver = Solver::cvode_bdf;
    double t0 = 0, t_end = 5, dt_out = 0.01;
    double rtol = 1e-6, atol = 1e-9;
    double step = 1e-4;       // rk4: the largest step (steps shrink to land on output and input times)
    long max_steps = 100000;  // adaptive solvers: most internal steps between two output times
    double max_step = 0;      // adaptive solvers: largest step (0 = unlimited)
};

struct Statistics {
    long steps = 0, rhs_evals = 0, jac_evals = 0, error_test_failures = 0, nonlinear_failures = 0;
    double wall_seconds = 0;
};

/// Samples at t0 + k·dt_out (and t_end), each with the state and the inputs at that time.
struct Trajectory {
    std::vector<double> t;
    std::vector<std::vector<double>> x, u;
};

struct SimulationResult {
    Trajectory trajectory;  // up to the failure, if any
    Statistics stats;
    bool complete = true;
    std::string error;  // names the solver's flag, the time and the step size
};

/// Integrates from x0 over [t0, t_end]. One signal per model input. The integration restarts
/// at every discontinuity of the inputs, so no step crosses one. Errors in the options (a
/// negative tolerance, a wrong number of inputs) throw std::invalid_argument; a failure during
/// integration returns an incomplete result with the error.
SimulationResult simulate(const Model& model, const std::vector<double>& x0,
                          const std::vector<const Signal*>& inputs, const SimulationOptions& options);

}  // namespace derive_runtime
