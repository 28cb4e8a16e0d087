// The one checking helper every SUNDIALS call goes through.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace derive_runtime {

/// A failure during integration: the message names the call, the flag, t and the step size.
class IntegrationError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Where a failing call happened, read only when it failed.
struct SolverState {
    double t = 0, h = 0;
};

/// Throws IntegrationError if `flag` is negative. `flag_name` is the solver's
/// *GetReturnFlagName (it returns a malloc'ed string, freed here). When the failure came from
/// our right-hand side (`rhs_error` set), that reason is the message: the flag adds nothing.
/// `solver_message` is the text the solver passed to its error handler, if any.
inline void check_flag(int flag, const char* call, char* (*flag_name)(long), const SolverState& at,
                       const std::string& rhs_error, const std::string& solver_message = "") {
    if (flag >= 0) return;
    if (!rhs_error.empty()) throw IntegrationError(std::string(call) + " stopped: " + rhs_error);
    char* name = flag_name(flag);
    char where[96];
    std::snprintf(where, sizeof where, " at t = %.9g s, step size h = %.3g s", at.t, at.h);
    std::string message = std::string(call) + " failed with " + (name ? name : "an unknown flag") + " (" +
                          std::to_string(flag) + ")" + where;
    if (!solver_message.empty()) message += " (" + solver_message + ")";
    std::free(name);
    throw IntegrationError(message);
}

}  // namespace derive_runtime
