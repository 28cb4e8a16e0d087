// The integrator interface the simulation loop drives, the right-hand side it integrates, and
// the one table of solvers.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "derive_runtime/simulate.hpp"

namespace derive_runtime {

/// Where u comes from: input signals (open loop), a held controller output (sampled control)
/// or the controller itself (continuous control).
class InputSource {
public:
    virtual ~InputSource() = default;
    /// u at (t, x); `left`: the limit from the left (at the end of a segment).
    virtual void at(double t, const double* x, bool left, double* u) const = 0;
    /// A segment starts at (t, x) (after a discontinuity or at a sample).
    virtual void segment_start(double t, const double* x) { (void)t, (void)x; }
    virtual int mode() const { return 0; }
};

/// Evaluates f(t, x) = model.rhs(x, u(t, x)), with u taken from the left at the end of the
/// current segment, and refuses non-finite values (instead of integrating NaNs).
struct RightHandSide {
    const Model* model = nullptr;
    const InputSource* inputs = nullptr;
    double segment_end = 0;
    mutable std::vector<double> u, B;
    mutable std::string error;  // set when an evaluation failed

    void inputs_at(double t, const double* x, double* out) const { inputs->at(t, x, t >= segment_end, out); }
    /// Returns false (and sets `error`) if x, u or f(t, x) is not finite.
    bool operator()(double t, const double* x, double* dx) const;
    /// Sets `error` and returns false if x or dx has a non-finite entry.
    bool finite(double t, const double* x, const double* dx, const char* what) const;
    bool jacobian(double t, const double* x, double* A) const;
};

class Stepper {
public:
    virtual ~Stepper() = default;
    /// Starts (or restarts, after a discontinuity) at (t, x), integrating towards `stop`,
    /// which the solver will not pass.
    virtual void restart(double t, const double* x, double stop) = 0;
    /// Integrates to tout ≤ stop and writes x(tout) (interpolated where the solver can).
    virtual void advance(double tout, double* x) = 0;
    /// Totals since construction, over every restart.
    virtual Statistics statistics() const = 0;
};

using StepperFactory = std::unique_ptr<Stepper> (*)(const RightHandSide& f, int nx, const SimulationOptions& o);

/// A registered solver. Adding one: a file with its Stepper and factory, and one row in
/// solver_table (solvers.cpp).
struct SolverEntry {
    Solver solver;
    const char* name;
    const char* description;
    StepperFactory make;
};
const std::vector<SolverEntry>& solver_table();
const SolverEntry& solver_entry(Solver s);

// The factories, one per solver file.
std::unique_ptr<Stepper> make_cvode_bdf_stepper(const RightHandSide& f, int nx, const SimulationOptions& o);
std::unique_ptr<Stepper> make_cvode_adams_stepper(const RightHandSide& f, int nx, const SimulationOptions& o);
std::unique_ptr<Stepper> make_arkode_trbdf2_stepper(const RightHandSide& f, int nx, const SimulationOptions& o);
std::unique_ptr<Stepper> make_arkode_erk_stepper(const RightHandSide& f, int nx, const SimulationOptions& o);
std::unique_ptr<Stepper> make_rk4_stepper(const RightHandSide& f, int nx, const SimulationOptions& o);
std::unique_ptr<Stepper> make_dp5_stepper(const RightHandSide& f, int nx, const SimulationOptions& o);

/// "[0.1, 0.2]" with %.6g per entry, for messages.
std::string describe_state(const double* x, int n);

}  // namespace derive_runtime
