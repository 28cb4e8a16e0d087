// The simulation loop: segments between input discontinuities, outputs at fixed times.
#include "derive_runtime/simulate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "integration_error.hpp"
#include "stepper.hpp"

namespace derive_runtime {

namespace {
const std::pair<Solver, const char*> solver_table[] = {
    {Solver::cvode_bdf, "cvode-bdf"},   {Solver::cvode_adams, "cvode-adams"}, {Solver::arkode_trbdf2, "arkode-trbdf2"},
    {Solver::arkode_erk, "arkode-erk"}, {Solver::rk4, "rk4"},
};

std::string describe_state(const double* x, int n) {
    std::string s = "[";
    char buf[32];
    for (int i = 0; i < n; ++i) {
        std::snprintf(buf, sizeof buf, "%s%.6g", i ? ", " : "", x[i]);
        s += buf;
    }
    return s + "]";
}
}  // namespace

Solver parse_solver(const std::string& name) {
    for (const auto& [s, n] : solver_table)
        if (name == n) return s;
    throw std::invalid_argument("unknown solver '" + name + "'");
}

const char* solver_name(Solver s) {
    for (const auto& [v, n] : solver_table)
        if (v == s) return n;
    return "?";
}

std::vector<std::string> solver_names() {
    std::vector<std::string> out;
    for (const auto& entry : solver_table) out.emplace_back(entry.second);
    return out;
}

int sundials_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* data) {
    const auto* f = static_cast<const RightHandSide*>(data);
    return (*f)(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot)) ? 0 : -1;
}

int sundials_jacobian(sunrealtype t, N_Vector y, N_Vector, SUNMatrix J, void* data, N_Vector, N_Vector, N_Vector) {
    const auto* f = static_cast<const RightHandSide*>(data);
    // SUNDenseMatrix stores column-major with leading dimension = rows: the generated layout.
    return f->jacobian(t, N_VGetArrayPointer(y), SM_DATA_D(J)) ? 0 : -1;
}

bool RightHandSide::operator()(double t, const double* x, double* dx) const {
    evaluate(t, x, dx);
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
    inputs_at(t, u.data());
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

SimulationResult simulate(const Model& model, const std::vector<double>& x0, const std::vector<const Signal*>& inputs,
                          const SimulationOptions& o) {
    const ModelInfo& info = model.info();
    const int nx = info.nx();
    if (static_cast<int>(x0.size()) != nx) throw std::invalid_argument("the initial state needs " + std::to_string(nx) + " values");
    if (static_cast<int>(inputs.size()) != info.nu)
        throw std::invalid_argument("the model has " + std::to_string(info.nu) + " inputs, got " + std::to_string(inputs.size()) + " signals");
    if (!(o.rtol > 0) || !(o.atol > 0) || !std::isfinite(o.rtol) || !std::isfinite(o.atol))
        throw std::invalid_argument("tolerances must be positive and finite (rtol " + std::to_string(o.rtol) + ", atol " +
                                    std::to_string(o.atol) + ")");
    if (!(o.t_end > o.t0) || !std::isfinite(o.t_end)) throw std::invalid_argument("t_end must be finite and after t0");
    if (!(o.dt_out > 0) || !std::isfinite(o.dt_out)) throw std::invalid_argument("dt_out must be positive");
    if (o.max_steps <= 0) throw std::invalid_argument("max_steps must be positive");
    for (double v : x0)
        if (!std::isfinite(v)) throw std::invalid_argument("the initial state is not finite: " + describe_state(x0.data(), nx));

    RightHandSide f;
    f.model = &model;
    f.inputs = &inputs;
    f.u.resize(std::max(1, info.nu));
    f.B.resize(static_cast<std::size_t>(nx) * std::max(1, info.nu));

    // Output times t0 + k·dt_out computed by multiplication (no drift), and t_end.
    std::vector<double> outputs;
    for (long k = 0;; ++k) {
        double t = o.t0 + static_cast<double>(k) * o.dt_out;
        if (t > o.t_end - 1e-12 * o.dt_out) break;
        outputs.push_back(t);
    }
    outputs.push_back(o.t_end);
    std::vector<double> breaks;
    for (const Signal* s : inputs)
        for (double t : s->discontinuities(o.t0, o.t_end)) breaks.push_back(t);
    std::sort(breaks.begin(), breaks.end());
    breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
    breaks.push_back(o.t_end);

    SimulationResult result;
    auto record = [&](double t, const std::vector<double>& x) {
        result.trajectory.t.push_back(t);
        result.trajectory.x.push_back(x);
        std::vector<double> u(info.nu);
        for (int k = 0; k < info.nu; ++k) u[k] = inputs[k]->value(t);
        result.trajectory.u.push_back(u);
    };

    auto start = std::chrono::steady_clock::now();
    std::unique_ptr<Stepper> stepper;
    switch (o.solver) {
        case Solver::cvode_bdf: stepper = make_cvode_stepper(f, nx, o, true); break;
        case Solver::cvode_adams: stepper = make_cvode_stepper(f, nx, o, false); break;
        case Solver::arkode_trbdf2: stepper = make_arkode_stepper(f, nx, o, true); break;
        case Solver::arkode_erk: stepper = make_arkode_stepper(f, nx, o, false); break;
        case Solver::rk4: stepper = make_rk4_stepper(f, nx, o); break;
    }
    std::vector<double> x = x0;
    record(o.t0, x);
    std::size_t next_output = 1;
    double t = o.t0;
    try {
        for (double segment_end : breaks) {
            if (segment_end <= t) continue;
            f.segment_end = segment_end;
            stepper->restart(t, x.data(), segment_end);
            while (next_output < outputs.size() && outputs[next_output] <= segment_end) {
                stepper->advance(outputs[next_output], x.data());
                record(outputs[next_output], x);
                ++next_output;
            }
            if (result.trajectory.t.back() < segment_end) stepper->advance(segment_end, x.data());
            t = segment_end;
        }
    } catch (const IntegrationError& e) {
        result.complete = false;
        result.error = e.what();
    }
    result.stats = stepper->statistics();
    result.stats.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace derive_runtime
