// Integration of a Model with SUNDIALS (CVODE, ARKODE), Dormand–Prince or RK4, with output at
// fixed times; open loop (input signals) or closed loop (a controller, sampled or continuous).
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
    dp5,            // Dormand-Prince 5(4) of dopri5.hpp (header-only, no SUNDIALS)
};
Solver parse_solver(const std::string& name);  // throws std::invalid_argument
const char* solver_name(Solver s);
std::vector<std::string> solver_names();
/// One line on what the solver is, for --help texts.
const char* solver_description(Solver s);

/// The most output samples one simulation produces ((t_end − t0)/dt_out + 1): a million samples
/// of a 4-state model take ~130 MB in memory and ~90 MB of CSV. Larger grids are refused before
/// integrating (choose a larger dt_out or a shorter span).
constexpr double max_output_samples = 1e6;
/// The most RK4 steps one simulation takes ((t_end − t0)/step): ~1 min at 30 ns per step.
constexpr double max_rk4_steps = 2e9;

struct SimulationOptions {
    Solver solver = Solver::cvode_bdf;
    double t0 = 0, t_end = 5, dt_out = 0.01;
    double rtol = 1e-6, atol = 1e-9;
    double step = 1e-4;       // rk4: the largest step (steps shrink to land on output and input times)
    long max_steps = 100000;  // adaptive solvers: most internal steps between two output times
    double max_step = 0;      // adaptive solvers: largest step (0 = unlimited)
};

/// Totals over the whole simulation, summed over every restart (at input discontinuities
/// and controller samples). error_test_failures counts steps the error test rejected and
/// retried smaller: routine work of an adaptive solver, not a fault.
struct Statistics {
    long steps = 0, rhs_evals = 0, jac_evals = 0, error_test_failures = 0, nonlinear_failures = 0;
    long restarts = 0;  // integrations (re)started: 1 + the discontinuities and samples crossed
    double wall_seconds = 0;
};

/// Samples at t0 + k·dt_out (and t_end), each with the state and the inputs at that time.
struct Trajectory {
    std::vector<double> t;
    std::vector<std::vector<double>> x, u;
    std::vector<int> mode;  // closed loop: the controller's mode at each sample (empty open loop)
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

/// A feedback law u = k(t, y), y the measured state [q; dq] (see Measurement).
class Controller {
public:
    virtual ~Controller() = default;
    /// Called once per sample, before output(): advance the controller's own state (mode
    /// switches, filters) from the measurement y at time t. Continuous control calls it at
    /// every output time instead.
    virtual void update(double t, const double* y) { (void)t, (void)y; }
    /// The input u from the measurement y. Sampled control calls it once per sample and holds
    /// u until the next; continuous control calls it at every right-hand-side evaluation (so it
    /// must depend on (t, y) and the state update() leaves, nothing else).
    virtual void output(double t, const double* y, double* u) const = 0;
    /// A small integer naming what the controller is doing (recorded in Trajectory::mode).
    virtual int mode() const { return 0; }
};

/// What the controller sees of the true state x.
struct Measurement {
    /// Encoder resolution: the coordinates listed in `quantized` are rounded to multiples of
    /// 2π/counts_per_turn (0: exact). The rates pass unquantized; a controller that only has
    /// an encoder differentiates the angles itself.
    double counts_per_turn = 0;
    std::vector<int> quantized;  // indices into x; empty: every coordinate (all of q)
    /// Standard deviation of Gaussian noise added to every component of y (0: none), from a
    /// generator seeded with `seed`, so runs are reproducible.
    double noise = 0;
    unsigned seed = 1;
};

struct ControlOptions {
    /// Sample period of a digital controller: y is measured and u computed at t0 + k·period and
    /// held (zero-order hold); the integration restarts at every sample, so no step crosses a
    /// jump of u. 0: continuous control, u = k(t, y(t)) at every evaluation.
    double sample_period = 0;
    Measurement measurement;
};

/// Integrates the closed loop from x0. Throws std::invalid_argument for bad options (noise
/// or quantization without a sample period: u would jump inside steps); a failure during
/// integration returns an incomplete result with the error, as the open-loop simulate().
SimulationResult simulate(const Model& model, const std::vector<double>& x0, Controller& controller,
                          const SimulationOptions& options, const ControlOptions& control);

}  // namespace derive_runtime
