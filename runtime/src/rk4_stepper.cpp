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
        // Fixed-size kernels for the usual sizes: the state in local arrays the compiler can
        // keep in registers (with heap vectors it must assume the rhs aliases them).
        long done;
        switch (nx_) {
            case 2: done = steps<2>(h, n); break;
            case 4: done = steps<4>(h, n); break;
            case 6: done = steps<6>(h, n); break;
            case 8: done = steps<8>(h, n); break;
            default: done = steps<0>(h, n); break;
        }
        steps_ += done;
        if (done < n) {
            // Name the evaluation that went non-finite: the failing step's first stage if it
            // was that one (it sets the error), otherwise a later stage.
            const double s = t_ + static_cast<double>(done) * h;
            std::vector<double> dx(static_cast<std::size_t>(nx_));
            if (f_(s, x_.data(), dx.data())) f_.error = "non-finite state from a later stage of the step";
            fail(s, h);
        }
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
    // n steps of size h from (t_, x_); returns the steps completed (fewer if one went
    // non-finite; x_ is then the last finite state). N = 0: any size, on the heap.
    template <int N>
    long steps(double h, long n) {
        constexpr int cap = N > 0 ? N : 1;
        const int nx = N > 0 ? N : nx_;
        double local[5][cap], state[cap];
        double *k1, *k2, *k3, *k4, *y, *x;
        if constexpr (N > 0) {
            k1 = local[0], k2 = local[1], k3 = local[2], k4 = local[3], y = local[4], x = state;
            for (int i = 0; i < N; ++i) x[i] = x_[static_cast<std::size_t>(i)];
        } else {
            k1 = k_.data(), k2 = k1 + nx, k3 = k2 + nx, k4 = k3 + nx, y = k4 + nx, x = x_.data();
        }
        double* u = f_.u.data();
        const Model& m = *f_.model;
        long k = 0;
        for (; k < n; ++k) {
            const double s = t_ + static_cast<double>(k) * h;
            // Inputs at every stage time (from the left at the segment's end), as the
            // header-only rk4_step does with u held: the same arithmetic.
            f_.inputs_at(s, x, u);
            m.rhs(x, u, k1);
            for (int i = 0; i < nx; ++i) y[i] = x[i] + h / 2 * k1[i];
            f_.inputs_at(s + h / 2, y, u);
            m.rhs(y, u, k2);
            for (int i = 0; i < nx; ++i) y[i] = x[i] + h / 2 * k2[i];
            m.rhs(y, u, k3);
            for (int i = 0; i < nx; ++i) y[i] = x[i] + h * k3[i];
            f_.inputs_at(s + h, y, u);
            m.rhs(y, u, k4);
            bool finite = true;
            for (int i = 0; i < nx; ++i) {
                y[i] = x[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
                finite = finite && std::isfinite(y[i]);
            }
            if (!finite) break;
            for (int i = 0; i < nx; ++i) x[i] = y[i];
        }
        if constexpr (N > 0)
            for (int i = 0; i < N; ++i) x_[static_cast<std::size_t>(i)] = x[i];
        return k;
    }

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
