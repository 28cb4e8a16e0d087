// The one table of solvers, and the right-hand side every stepper integrates.
#include <cmath>
#include <cstdio>

#include "stepper.hpp"

namespace derive_runtime {

const std::vector<SolverEntry>& solver_table() {
    static const std::vector<SolverEntry> table = {
        {Solver::cvode_bdf, "cvode-bdf", "CVODE BDF 1-5, Newton with the generated Jacobian (stiff problems)",
         make_cvode_bdf_stepper},
        {Solver::cvode_adams, "cvode-adams", "CVODE Adams-Moulton 1-12, fixed-point iteration", make_cvode_adams_stepper},
        {Solver::arkode_trbdf2, "arkode-trbdf2", "ARKODE DIRK TR-BDF2, the method of MATLAB's ode23tb",
         make_arkode_trbdf2_stepper},
        {Solver::arkode_erk, "arkode-erk", "ARKODE explicit Dormand-Prince 5(4)", make_arkode_erk_stepper},
        {Solver::rk4, "rk4", "classical Runge-Kutta 4, fixed step --step", make_rk4_stepper},
        {Solver::dp5, "dp5", "Dormand-Prince 5(4) of the header-only dopri5.hpp (no SUNDIALS)", make_dp5_stepper},
    };
    return table;
}

const SolverEntry& solver_entry(Solver s) {
    for (const auto& e : solver_table())
        if (e.solver == s) return e;
    throw std::invalid_argument("solver " + std::to_string(static_cast<int>(s)) + " is not registered");
}

Solver parse_solver(const std::string& name) {
    for (const auto& e : solver_table())
        if (name == e.name) return e.solver;
    std::string valid;
    for (const auto& e : solver_table()) valid += (valid.empty() ? "" : ", ") + std::string(e.name);
    throw std::invalid_argument("unknown solver '" + name + "'; valid: " + valid);
}

const char* solver_name(Solver s) {
    for (const auto& e : solver_table())
        if (e.solver == s) return e.name;
    return "?";
}

const char* solver_description(Solver s) { return solver_entry(s).description; }

std::vector<std::string> solver_names() {
    std::vector<std::string> out;
    for (const auto& e : solver_table()) out.emplace_back(e.name);
    return out;
}

std::string describe_state(const double* x, int n) {
    std::string s = "[";
    char buf[32];
    for (int i = 0; i < n; ++i) {
        std::snprintf(buf, sizeof buf, "%s%.6g", i ? ", " : "", x[i]);
        s += buf;
    }
    return s + "]";
}

bool RightHandSide::operator()(double t, const double* x, double* dx) const {
    inputs_at(t, x, u.data());
    model->rhs(x, u.data(), dx);
    return finite(t, x, dx, "right-hand side");
}

bool RightHandSide::finite(double t, const double* x, const double* dx, const char* what) const {
    const int nx = model->info().nx();
    for (int i = 0; i < nx; ++i)
        if (!std::isfinite(dx[i]) || !std::isfinite(x[i])) {
            char buf[96];
            std::snprintf(buf, sizeof buf, "non-finite %s at t = %.9g s", what, t);
            error = std::string(buf) + " (state " + describe_state(x, nx) + ", derivative " + describe_state(dx, nx) + ")";
            return false;
        }
    return true;
}

bool RightHandSide::jacobian(double t, const double* x, double* A) const {
    const int nx = model->info().nx();
    inputs_at(t, x, u.data());
    model->rhs_jacobian(x, u.data(), A, B.data());
    for (int i = 0; i < nx * nx; ++i)
        if (!std::isfinite(A[i])) {
            char buf[64];
            std::snprintf(buf, sizeof buf, "non-finite Jacobian at t = %.9g s", t);
            error = std::string(buf) + " (state " + describe_state(x, nx) + ")";
            return false;
        }
    return true;
}

}  // namespace derive_runtime
