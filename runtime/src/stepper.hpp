// The integrator interface the simulation loop drives, and the shared right-hand side.
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "derive_runtime/simulate.hpp"

namespace derive_runtime {

/// Evaluates f(t, x) = model.rhs(x, u(t)), with u taken from the left at the end of the
/// current segment, and refuses non-finite values (instead of integrating NaNs).
struct RightHandSide {
    const Model* model = nullptr;
    const std::vector<const Signal*>* inputs = nullptr;
    double segment_end = 0;
    mutable std::vector<double> u, B;
    mutable std::string error;  // set when an evaluation failed

    void inputs_at(double t, double* out) const {
        for (std::size_t k = 0; k < inputs->size(); ++k) out[k] = (*inputs)[k]->value(t, t >= segment_end);
    }
    /// Returns false (and sets `error`) if x, u or f(t, x) is not finite.
    bool operator()(double t, const double* x, double* dx) const;
    /// f(t, x) without the finiteness check (RK4 checks each step's result instead).
    void evaluate(double t, const double* x, double* dx) const {
        inputs_at(t, u.data());
        model->rhs(x, u.data(), dx);
    }
    /// Sets `error` and returns false if x or dx has a non-finite entry.
    bool finite(double t, const double* x, const double* dx, const char* what) const;
    bool jacobian(double t, const double* x, double* A) const;
};

/// The right-hand side and dense Jacobian callbacks, shared by CVODE and ARKODE (their
/// callback types have the same signature). `data` is the RightHandSide.
int sundials_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* data);
int sundials_jacobian(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void* data, N_Vector, N_Vector, N_Vector);

class Stepper {
public:
    virtual ~Stepper() = default;
    /// Starts (or restarts, after a discontinuity) at (t, x), integrating towards `stop`,
    /// which the solver will not pass.
    virtual void restart(double t, const double* x, double stop) = 0;
    /// Integrates to tout ≤ stop and writes x(tout) (interpolated where the solver can).
    virtual void advance(double tout, double* x) = 0;
    virtual Statistics statistics() const = 0;
};

std::unique_ptr<Stepper> make_cvode_stepper(const RightHandSide& f, int nx, const SimulationOptions& o, bool bdf);
std::unique_ptr<Stepper> make_arkode_stepper(const RightHandSide& f, int nx, const SimulationOptions& o, bool implicit);
std::unique_ptr<Stepper> make_rk4_stepper(const RightHandSide& f, int nx, const SimulationOptions& o);

}  // namespace derive_runtime
