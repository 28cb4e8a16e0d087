// RK4 behind the Stepper interface: equal substeps of at most `step` between requested times.
#include <cmath>

#include "integration_error.hpp"
#include "stepper.hpp"

namespace derive_runtime {
namespace {

class Rk4Stepper final : public Stepper {
public:
    Rk4Stepper(const RightHandSide& f, int nx, const SimulationOptions& o)
        : f_(f), nx_(nx), h_(o.step), x_(nx) {
        if (!(h_ > 0) || !std::isfinite(h_)) throw std::invalid_argument("rk4 needs a positive step (--step), got " + std::to_string(h_));
    }

    void restart(double t, const double* x, double) override {
        t_ = t;
        x_.assign(x, x + nx_);
    }

    void advance(double tout, double* x) override {
        const double span = tout - t_;
        const long n = std::max(1L, static_cast<long>(std::ceil(span / h_ * (1 - 1e-12))));
        const double h = span / static_cast<double>(n);
        long done = f_.model->rk4_steps(t_, h, n, *f_.inputs, f_.segment_end, x_.data());
        steps_ += done;
        if (done < n) {
            // Name the evaluation that went non-finite: the failing step's first stage if it was
            // that one (it sets the error), otherwise a later stage.
            double t = t_ + static_cast<double>(done) * h;
            std::vector<double> dx(static_cast<std::size_t>(nx_));
            if (f_(t, x_.data(), dx.data())) f_.error = "non-finite state from a later stage of the step";
            fail(t);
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
    [[noreturn]] void fail(double t) const {
        char where[96];
        std::snprintf(where, sizeof where, " (rk4 step from t = %.9g s, step size h = %.3g s)", t, h_);
        throw IntegrationError("rk4 stopped: " + f_.error + where);
    }

    const RightHandSide& f_;
    int nx_;
    double h_, t_ = 0;
    long steps_ = 0;
    std::vector<double> x_;
};

}  // namespace

std::unique_ptr<Stepper> make_rk4_stepper(const RightHandSide& f, int nx, const SimulationOptions& o) {
    return std::make_unique<Rk4Stepper>(f, nx, o);
}

}  // namespace derive_runtime
