// SUNDIALS handles owned by RAII types, the right-hand-side callbacks the SUNDIALS steppers
// share, and SUNDIALS' own error messages routed into ours.
#pragma once

#include <memory>
#include <string>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nonlinearsolver.h>

#include "integration_error.hpp"
#include "stepper.hpp"

namespace derive_runtime::sundials_support {

struct VectorFree {
    void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixFree {
    void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinearSolverFree {
    void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct NonlinearSolverFree {
    void operator()(SUNNonlinearSolver s) const { SUNNonlinSolFree(s); }
};
using Vector = std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorFree>;
using Matrix = std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixFree>;
using LinearSolver = std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverFree>;
using NonlinearSolver = std::unique_ptr<std::remove_pointer_t<SUNNonlinearSolver>, NonlinearSolverFree>;

/// A solver's memory block, freed by its *Free(void**) function.
template <void (*Free)(void**)>
struct MemoryFree {
    void operator()(void* mem) const { Free(&mem); }
};
template <void (*Free)(void**)>
using Memory = std::unique_ptr<void, MemoryFree<Free>>;

/// Throws IntegrationError("<what>: out of memory") if `p` is null; returns it otherwise.
template <class P>
P require(P p, const char* what) {
    if (!p) throw IntegrationError(std::string(what) + " failed (out of memory)");
    return p;
}

/// What SUNDIALS reported through its error handler (instead of printing it to stderr).
struct SolverMessages {
    std::string last_error;   // the text of the last error
    long warnings = 0;        // warnings seen (e.g. "t + h = t on the next step")
    std::string last_warning;
};

/// The handler every solver gets (CVodeSetErrHandlerFn and ARKODE's): records, never prints.
void error_handler(int error_code, const char* module, const char* function, char* message, void* data);

/// The right-hand side and dense Jacobian callbacks, shared by CVODE and ARKODE (their
/// callback types have the same signature). `data` is the RightHandSide.
int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* data);
int jacobian(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void* data, N_Vector, N_Vector, N_Vector);

/// Statistics of a solver whose counters restart at each ReInit: the totals of the segments
/// before, to which the current segment's counters are added.
inline Statistics add(const Statistics& a, const Statistics& b) {
    Statistics s;
    s.steps = a.steps + b.steps;
    s.rhs_evals = a.rhs_evals + b.rhs_evals;
    s.jac_evals = a.jac_evals + b.jac_evals;
    s.error_test_failures = a.error_test_failures + b.error_test_failures;
    s.nonlinear_failures = a.nonlinear_failures + b.nonlinear_failures;
    s.restarts = a.restarts + b.restarts;
    return s;
}

}  // namespace derive_runtime::sundials_support
