// CVODE: BDF with Newton and the dense analytic Jacobian, or Adams with fixed-point iteration.
#include <cvode/cvode.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "sundials_support.hpp"

namespace derive_runtime {
namespace {

using namespace sundials_support;

class CvodeStepper final : public Stepper {
public:
    CvodeStepper(const RightHandSide& f, int nx, const SimulationOptions& o, bool bdf)
        : f_(f), nx_(nx), y_(require(N_VNew_Serial(nx, ctx_), "N_VNew_Serial")),
          mem_(require(CVodeCreate(bdf ? CV_BDF : CV_ADAMS, ctx_), "CVodeCreate")) {
        N_VConst(0.0, y_.get());
        check(CVodeInit(mem(), rhs, o.t0, y_.get()), "CVodeInit");
        check(CVodeSetErrHandlerFn(mem(), error_handler, &messages_), "CVodeSetErrHandlerFn");
        check(CVodeSStolerances(mem(), o.rtol, o.atol), "CVodeSStolerances");
        check(CVodeSetUserData(mem(), const_cast<RightHandSide*>(&f_)), "CVodeSetUserData");
        check(CVodeSetMaxNumSteps(mem(), o.max_steps), "CVodeSetMaxNumSteps");
        if (o.max_step > 0) check(CVodeSetMaxStep(mem(), o.max_step), "CVodeSetMaxStep");
        if (bdf) {
            A_.reset(require(SUNDenseMatrix(nx, nx, ctx_), "SUNDenseMatrix"));
            ls_.reset(require(SUNLinSol_Dense(y_.get(), A_.get(), ctx_), "SUNLinSol_Dense"));
            check(CVodeSetLinearSolver(mem(), ls_.get(), A_.get()), "CVodeSetLinearSolver");
            check(CVodeSetJacFn(mem(), jacobian), "CVodeSetJacFn");
        } else {
            nls_.reset(require(SUNNonlinSol_FixedPoint(y_.get(), 0, ctx_), "SUNNonlinSol_FixedPoint"));
            check(CVodeSetNonlinearSolver(mem(), nls_.get()), "CVodeSetNonlinearSolver");
        }
    }

    void restart(double t, const double* x, double stop) override {
        if (started_) before_ = add(before_, current());
        started_ = true;
        ++before_.restarts;
        for (int i = 0; i < nx_; ++i) NV_Ith_S(y_.get(), i) = x[i];
        check(CVodeReInit(mem(), t, y_.get()), "CVodeReInit");
        check(CVodeSetStopTime(mem(), stop), "CVodeSetStopTime");
    }

    void advance(double tout, double* x) override {
        sunrealtype reached = 0;
        check(CVode(mem(), tout, y_.get(), &reached, CV_NORMAL), "CVode");
        for (int i = 0; i < nx_; ++i) x[i] = NV_Ith_S(y_.get(), i);
    }

    Statistics statistics() const override { return started_ ? add(before_, current()) : before_; }

private:
    void* mem() const { return mem_.get(); }
    // CVODE's counters since the last CVodeReInit.
    Statistics current() const {
        long steps = 0, fevals = 0, jevals = 0, etf = 0, ncf = 0;
        CVodeGetNumSteps(mem(), &steps);
        CVodeGetNumRhsEvals(mem(), &fevals);
        CVodeGetNumErrTestFails(mem(), &etf);
        CVodeGetNumNonlinSolvConvFails(mem(), &ncf);
        if (ls_) CVodeGetNumJacEvals(mem(), &jevals);
        Statistics s;
        s.steps = steps;
        s.rhs_evals = fevals;
        s.jac_evals = jevals;
        s.error_test_failures = etf;
        s.nonlinear_failures = ncf;
        return s;
    }
    void check(int flag, const char* call) const {
        if (flag >= 0) return;
        SolverState at;
        CVodeGetCurrentTime(mem(), &at.t);
        CVodeGetCurrentStep(mem(), &at.h);
        check_flag(flag, call, CVodeGetReturnFlagName, at, f_.error, messages_.last_error);
    }

    sundials::Context ctx_;  // first: destroyed last, after everything made from it
    const RightHandSide& f_;
    int nx_;
    SolverMessages messages_;
    // Declared before the solver memory, so that CVodeFree runs first (as SUNDIALS' examples).
    Vector y_;
    Matrix A_;
    LinearSolver ls_;
    NonlinearSolver nls_;
    Memory<CVodeFree> mem_;
    Statistics before_;
    bool started_ = false;
};

}  // namespace

std::unique_ptr<Stepper> make_cvode_bdf_stepper(const RightHandSide& f, int nx, const SimulationOptions& o) {
    return std::make_unique<CvodeStepper>(f, nx, o, true);
}
std::unique_ptr<Stepper> make_cvode_adams_stepper(const RightHandSide& f, int nx, const SimulationOptions& o) {
    return std::make_unique<CvodeStepper>(f, nx, o, false);
}

}  // namespace derive_runtime
