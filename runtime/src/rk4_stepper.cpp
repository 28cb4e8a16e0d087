// RK4 behind the Stepper interface: equal substeps of at most `step` between requested times.
#include <cmath>

#include "integration_error.hpp"
#include "stepper.hpp"

namespace derive_runtime {
namespace {

class Rk4Stepper final : public Stepper {
public:
    Rk4Stepper(const RightHandSide& f, int nx, const SimulationOptions& o)
        : f_(f), nx_(nx), h_(o.step), k1_(nx), k2_(nx), k3_(nx), k4_(nx), y_(nx), x_(nx) {
        if (!(h_ > 0) || !std::isfinite(h_)) throw std::invalid_argument("rk4 needs a positive step (--step), got " + std::to_string(h_));
    }

    void restart(double t, const double* x, double) override {
        t_ = t;
        x_.assign(x, x + nx_);
    }

    // The model's rhs is autonomous in x; the inputs are evaluated once per stage time.
    void advance(double tout, double* x) override {
        const double span = tout - t_;
        const long n = std::max(1L, static_cast<long>(std::ceil(span / h_ * (1 - 1e-12))));
        const double h = span / static_cast<double>(n);
        for (long k = 0; k < n; ++k) {
            const double t = t_ + static_cast<double>(k) * h;
            stage(t, x_.data(), k1_);
            for (int i = 0; i < nx_; ++i) y_[i] = x_[i] + h / 2 * k1_[i];
            stage(t + h / 2, y_.data(), k2_);
            for (int i = 0; i < nx_; ++i) y_[i] = x_[i] + h / 2 * k2_[i];
            stage(t + h / 2, y_.data(), k3_);
            for (int i = 0; i < nx_; ++i) y_[i] = x_[i] + h * k3_[i];
            stage(t + h, y_.data(), k4_);
            for (int i = 0; i < nx_; ++i) x_[i] += h / 6 * (k1_[i] + 2 * k2_[i] + 2 * k3_[i] + k4_[i]);
            ++steps_;
        }
        t_ = tout;
        for (int i = 0; i < nx_; ++i) x[i] = x_[i];
    }

    Statistics statistics() const override {
        Statistics s;
        s.steps = steps_;
        s.rhs_evals = 4 * steps_;
        return s;
    }

private:
    void stage(double t, const double* x, std::vector<double>& k) {
        if (!f_(t, x, k.data())) {
            char where[96];
            std::snprintf(where, sizeof where, " (rk4 at t = %.9g s, step size h = %.3g s)", t_, h_);
            throw IntegrationError("rk4 stopped: " + f_.error + where);
        }
    }

    const RightHandSide& f_;
    int nx_;
    double h_, t_ = 0;
    long steps_ = 0;
    std::vector<double> k1_, k2_, k3_, k4_, y_, x_;
};

}  // namespace

std::unique_ptr<Stepper> make_rk4_stepper(const RightHandSide& f, int nx, const SimulationOptions& o) {
    return std::make_unique<Rk4Stepper>(f, nx, o);
}

}  // namespace derive_runtime
