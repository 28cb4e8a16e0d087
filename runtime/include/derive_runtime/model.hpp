// A generated model behind a runtime interface, with its parameter values (Model/Data apart:
// the generated functions are pure; this object only holds the parameters).
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <stdexcept>

namespace derive_runtime {

struct ModelInfo {
    std::string name;
    int nq = 0, nu = 0;
    std::vector<std::string> coordinates, inputs, parameters;
    /// The unit of each parameter as the model file states it ("kg", "m", "kg*m^2", ...), in
    /// `parameters` order; empty when the model did not provide them.
    std::vector<std::string> parameter_units;
    int nx() const { return 2 * nq; }
};

/// The model file's rule for a parameter value: a parameter in kg or m (a mass, a length) must
/// be positive. Returns the reason it is refused ("" if it is fine). NaN and other values of
/// other units pass: they are how tests force failures inside the integration.
std::string parameter_value_problem(const ModelInfo& info, const std::string& name, double value);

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
    /// The parameter's value; throws std::invalid_argument naming the valid ones if there is
    /// no such parameter.
    virtual double parameter(const std::string& name) const = 0;
    virtual std::unique_ptr<Model> clone() const = 0;
};

/// The message for an unknown parameter: "unknown parameter 'x' of model; valid: a, b".
std::string unknown_parameter_message(const ModelInfo& info, const std::string& name);

/// Adapts the struct made by DERIVE_API(ns) (see generated_api.hpp).
template <class Api>
class GeneratedModel final : public Model {
public:
    /// `units`: the parameters' units in parameter order (see ModelInfo::parameter_units).
    explicit GeneratedModel(std::vector<std::string> units = {}) {
        info_.parameter_units = std::move(units);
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
        if (!slot) throw std::invalid_argument(unknown_parameter_message(info_, name));
        return *slot;
    }
    std::unique_ptr<Model> clone() const override { return std::make_unique<GeneratedModel>(*this); }

    typename Api::template Params<double>& params() { return p_; }
    const typename Api::template Params<double>& params() const { return p_; }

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
