// The callbacks the SUNDIALS steppers (cvode_stepper.cpp, arkode_stepper.cpp) share, and their
// error handler.
#include "sundials_support.hpp"

#include <sunmatrix/sunmatrix_dense.h>

namespace derive_runtime {

namespace sundials_support {

void error_handler(int error_code, const char* module, const char* function, char* message, void* data) {
    auto* m = static_cast<SolverMessages*>(data);
    std::string text = std::string(module ? module : "SUNDIALS") + " " + (function ? function : "") + ": " + (message ? message : "");
    if (error_code > 0) {  // a warning: the run goes on; a later failure reports itself
        ++m->warnings;
        m->last_warning = text;
    } else {
        m->last_error = text;
    }
}

int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* data) {
    const auto* f = static_cast<const RightHandSide*>(data);
    return (*f)(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)) ? 0 : -1;
}

int jacobian(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* data, N_Vector, N_Vector, N_Vector) {
    const auto* f = static_cast<const RightHandSide*>(data);
    // SUNDenseMatrix stores column-major with leading dimension = rows: the generated layout.
    return f->jacobian(t, N_VGetArrayPointer(y), SM_DATA_D(J)) ? 0 : -1;
}

}  // namespace sundials_support

}  // namespace derive_runtime
