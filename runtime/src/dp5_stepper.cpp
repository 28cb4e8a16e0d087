// The header-only Dormand–Prince 5(4) of dopri5.hpp behind the Stepper interface.
#include <cstdio>

#include "derive_runtime/dopri5.hpp"
#include "integration_error.hpp"
#include "stepper.hpp"

namespace derive_runtime {
namespace {

/// The largest model the runtime's dp5 integrates (the header is sized at compile time; an
/// embedded user instantiates Dopri5<Api::nx> for exactly their model).
constexpr int max_states = 64;

class Dp5Stepper final : public Stepper {
public:
    Dp5Stepper(const RightHandSide& f, int nx, const SimulationOptions& o) : f_(f), ode_(nx), max_steps_(o.max_steps) {
        if (nx > max_states)
            throw std::invalid_argument("dp5 integrates at most " + std::to_string(max_states) + " states; the model has " +
                                        std::to_string(nx) + " (use arkode-erk)");
        ode_.set_tolerances(o.rtol, o.atol);
        ode_.set_max_step(o.max_step);
    }

    void restart(double t, const double* x, double stop) override {
        stop_ = stop;
        ++restarts_;
        // The step size carries over: the solution is as smooth after an input jump as before.
        if (!ode_.start(rhs_, t, x)) fail("dp5 stopped: ");
    }

    void advance(double tout, double* x) override {
        long taken = 0;
        while (ode_.time() < tout) {
            if (++taken > max_steps_) {
                char buf[160];
                std::snprintf(buf, sizeof buf, "dp5 took more than %ld steps (--max-steps) before t = %.9g s", max_steps_, tout);
                fail(std::string(buf) + ", at ");
            }
            Dopri5Status s = ode_.step(rhs_, stop_);
            if (s == Dopri5Status::rhs_failed) fail("dp5 stopped: ");
            if (s == Dopri5Status::step_too_small) fail("dp5 failed: the step size fell below the resolution of t at ");
        }
        ode_.interpolate(tout, x);
    }

    Statistics statistics() const override {
        const Dopri5Statistics& d = ode_.statistics();
        Statistics s;
        s.steps = d.steps;
        s.rhs_evals = d.rhs_evals;
        s.error_test_failures = d.rejected;
        s.restarts = restarts_;
        return s;
    }

private:
    struct Rhs {
        const RightHandSide* f;
        bool operator()(double t, const double* x, double* dx) const { return (*f)(t, x, dx); }
    };

    [[noreturn]] void fail(const std::string& what) const {
        char where[96];
        std::snprintf(where, sizeof where, "t = %.9g s, step size h = %.3g s", ode_.time(), ode_.step_size());
        if (what.rfind("dp5 stopped", 0) == 0 && !f_.error.empty())
            throw IntegrationError(what + f_.error + " (" + where + ")");
        throw IntegrationError(what + where);
    }

    const RightHandSide& f_;
    Rhs rhs_{&f_};
    Dopri5<max_states> ode_;
    long max_steps_;
    double stop_ = 0;
    long restarts_ = 0;
};

}  // namespace

std::unique_ptr<Stepper> make_dp5_stepper(const RightHandSide& f, int nx, const SimulationOptions& o) {
    return std::make_unique<Dp5Stepper>(f, nx, o);
}

}  // namespace derive_runtime
