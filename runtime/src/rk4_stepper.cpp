// RK4 behind the Stepper interface: equal substeps of at most `step` between requested times.
#include <cmath>
#include <cstdio>

#include "derive_runtime/rk4.hpp"
#include "integration_error.hpp"
#include "stepper.hpp"

namespace derive_runtime {
namespace {

class Rk4Stepper final : public Stepper {
public:
    Rk4Stepper(const RightHandSide& f, int nx, const SimulationOptions& o)
        : f_(f), nx_(nx), h_(o.step), x_(static_cast<std::size_t>(nx)), k_(5 * static_cast<std::size_t>(nx)) {
        if (!(h_ > 0) || !std::isfinite(h_)) {
            char buf[96];
            std::snprintf(buf, sizeof buf, "rk4 needs a positive, finite step (--step), got %g", h_);
            throw std::invalid_argument(buf);
        }
    }

    void restart(double t, const double* x, double) override {
        t_ = t;
        x_.assign(x, x + nx_);
        ++restarts_;
    }

    void advance(double tout, double* x) override {
        const double span = tout - t_;
        // simulate() bounds span/h (max_rk4_steps), so the count fits a long.
        const long n = std::max(1L, static_cast<long>(std::ceil(span / h_ * (1 - 1e-12))));
        const double h = span / static_cast<double>(n);
        double* k1 = k_.data();
        double *k2 = k1 + nx_, *k3 = k2 + nx_, *k4 = k3 + nx_, *y = k4 + nx_;
        double* u = f_.u.data();
        const Model& m = *f_.model;
        for (long k = 0; k < n; ++k) {
            const double s = t_ + static_cast<double>(k) * h;
            // Inputs at every stage time (from the left at the segment's end), as the
            // header-only rk4_step does with u held: the same arithmetic.
            f_.inputs_at(s, x_.data(), u);
            m.rhs(x_.data(), u, k1);
            for (int i = 0; i < nx_; ++i) y[i] = x_[i] + h / 2 * k1[i];
            f_.inputs_at(s + h / 2, y, u);
            m.rhs(y, u, k2);
            for (int i = 0; i < nx_; ++i) y[i] = x_[i] + h / 2 * k2[i];
            m.rhs(y, u, k3);
            for (int i = 0; i < nx_; ++i) y[i] = x_[i] + h * k3[i];
            f_.inputs_at(s + h, y, u);
            m.rhs(y, u, k4);
            bool finite = true;
            for (int i = 0; i < nx_; ++i) {
                y[i] = x_[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
                finite = finite && std::isfinite(y[i]);
            }
            if (!finite) {
                // Name the evaluation that went non-finite: the failing step's first stage if it
                // was that one (it sets the error), otherwise a later stage.
                std::vector<double> dx(static_cast<std::size_t>(nx_));
                if (f_(s, x_.data(), dx.data())) f_.error = "non-finite state from a later stage of the step";
                steps_ += k;
                fail(s, h);
            }
            for (int i = 0; i < nx_; ++i) x_[i] = y[i];
        }
        steps_ += n;
        t_ = tout;
        for (int i = 0; i < nx_; ++i) x[i] = x_[i];
    }

    Statistics statistics() const override {
        Statistics s;
        s.steps = steps_;
        s.rhs_evals = 4 * steps_;
        s.restarts = restarts_;
        return s;
    }

private:
    [[noreturn]] void fail(double t, double h) const {
        char where[96];
        std::snprintf(where, sizeof where, " (rk4 step from t = %.9g s, step size h = %.3g s)", t, h);
        throw IntegrationError("rk4 stopped: " + f_.error + where);
    }

    const RightHandSide& f_;
    int nx_;
    double h_, t_ = 0;
    long steps_ = 0, restarts_ = 0;
    std::vector<double> x_, k_;
};

}  // namespace

std::unique_ptr<Stepper> make_rk4_stepper(const RightHandSide& f, int nx, const SimulationOptions& o) {
    return std::make_unique<Rk4Stepper>(f, nx, o);
}

}  // namespace derive_runtime
