// A generated model behind a runtime interface, with its parameter values (Model/Data apart:
// the generated functions are pure; this object only holds the parameters).
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "derive_runtime/rk4.hpp"
#include "derive_runtime/signals.hpp"

namespace derive_runtime {

struct ModelInfo {
    std::string name;
    int nq = 0, nu = 0;
    std::vector<std::string> coordinates, inputs, parameters;
    int nx() const { return 2 * nq; }
};

class Model {
public:
    virtual ~Model() = default;
    virtual const ModelInfo& info() const = 0;
    /// dx = f(x, u) for x = [q; dq].
    virtual void rhs(const double* x, const double* u, double* dx) const = 0;
    /// A = ∂f/∂x (nx × nx), B = ∂f/∂u (nx × nu), column-major.
    virtual void rhs_jacobian(const double* x, const double* u, double* A, double* B) const = 0;
    virtual void mass_matrix(const double* q, double* M) const = 0;
    virtual double kinetic_energy(const double* x) const = 0;
    virtual double potential_energy(const double* x) const = 0;
    /// Sets a parameter by name; false if the model has no such parameter.
    virtual bool set_parameter(const std::string& name, double value) = 0;
    virtual double parameter(const std::string& name) const = 0;
    virtual std::unique_ptr<Model> clone() const = 0;
    /// `steps` RK4 steps of size h from (t, x), inputs sampled at every stage time (from the
    /// left at `segment_end`). Compiled against the generated code, so no virtual call per
    /// stage. Returns the number of steps completed; fewer than `steps` if a step produced a
    /// non-finite state (x is then the last finite state).
    virtual long rk4_steps(double t, double h, long steps, const std::vector<const Signal*>& inputs, double segment_end,
                           double* x) const = 0;
};

/// Adapts the struct made by DERIVE_API(ns) (see generated_api.hpp).
template <class Api>
class GeneratedModel final : public Model {
public:
    GeneratedModel() {
        info_.name = Api::name;
        info_.nq = Api::nq;
        info_.nu = Api::nu;
        for (int i = 0; i < Api::nq; ++i) info_.coordinates.push_back(Api::coordinate_name(i));
        for (int i = 0; i < Api::nu; ++i) info_.inputs.push_back(Api::input_name(i));
        for (int i = 0; i < Api::np; ++i) info_.parameters.push_back(Api::parameter_name(i));
    }
    const ModelInfo& info() const override { return info_; }
    void rhs(const double* x, const double* u, double* dx) const override { Api::rhs(p_, x, u, dx); }
    void rhs_jacobian(const double* x, const double* u, double* A, double* B) const override {
        Api::rhs_jacobian(p_, x, u, A, B);
    }
    void mass_matrix(const double* q, double* M) const override { Api::mass_matrix(p_, q, M); }
    double kinetic_energy(const double* x) const override { return Api::kinetic_energy(p_, x, x + Api::nq); }
    double potential_energy(const double* x) const override { return Api::potential_energy(p_, x); }
    bool set_parameter(const std::string& name, double value) override {
        double* slot = find(name);
        if (slot) *slot = value;
        return slot != nullptr;
    }
    double parameter(const std::string& name) const override {
        double* slot = const_cast<GeneratedModel*>(this)->find(name);
        return slot ? *slot : 0.0;
    }
    std::unique_ptr<Model> clone() const override { return std::make_unique<GeneratedModel>(*this); }

    long rk4_steps(double t, double h, long steps, const std::vector<const Signal*>& inputs, double segment_end,
                   double* x) const override {
        constexpr int n = Api::nx, nu = Api::nu > 0 ? Api::nu : 1;
        double k1[n], k2[n], k3[n], k4[n], y[n], next[n], u[nu] = {};
        auto sample = [&](double at) {
            for (int j = 0; j < Api::nu; ++j) u[j] = inputs[static_cast<std::size_t>(j)]->value(at, at >= segment_end);
        };
        for (long k = 0; k < steps; ++k) {
            const double s = t + static_cast<double>(k) * h;
            sample(s);
            Api::rhs(p_, x, u, k1);
            for (int i = 0; i < n; ++i) y[i] = x[i] + h / 2 * k1[i];
            sample(s + h / 2);
            Api::rhs(p_, y, u, k2);
            for (int i = 0; i < n; ++i) y[i] = x[i] + h / 2 * k2[i];
            Api::rhs(p_, y, u, k3);
            for (int i = 0; i < n; ++i) y[i] = x[i] + h * k3[i];
            sample(s + h);
            Api::rhs(p_, y, u, k4);
            bool finite = true;
            for (int i = 0; i < n; ++i) {
                next[i] = x[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
                finite = finite && std::isfinite(next[i]);
            }
            if (!finite) return k;
            for (int i = 0; i < n; ++i) x[i] = next[i];
        }
        return steps;
    }
    typename Api::template Params<double>& params() { return p_; }

private:
    double* find(const std::string& name) {
        for (int i = 0; i < Api::np; ++i)
            if (name == Api::parameter_name(i)) return Api::parameter(p_, i);
        return nullptr;
    }
    ModelInfo info_;
    typename Api::template Params<double> p_;
};

}  // namespace derive_runtime
