// CVODE: BDF with Newton and the dense analytic Jacobian, or Adams with fixed-point iteration.
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "integration_error.hpp"
#include "stepper.hpp"

namespace derive_runtime {
namespace {

class CvodeStepper final : public Stepper {
public:
    CvodeStepper(const RightHandSide& f, int nx, const SimulationOptions& o, bool bdf) : f_(f), nx_(nx) {
        y_ = N_VNew_Serial(nx, ctx_);
        mem_ = CVodeCreate(bdf ? CV_BDF : CV_ADAMS, ctx_);
        if (!y_ || !mem_) throw IntegrationError("CVODE: out of memory");
        N_VConst(0.0, y_);
        check(CVodeInit(mem_, sundials_rhs, o.t0, y_), "CVodeInit");
        check(CVodeSStolerances(mem_, o.rtol, o.atol), "CVodeSStolerances");
        check(CVodeSetUserData(mem_, const_cast<RightHandSide*>(&f_)), "CVodeSetUserData");
        check(CVodeSetMaxNumSteps(mem_, o.max_steps), "CVodeSetMaxNumSteps");
        if (o.max_step > 0) check(CVodeSetMaxStep(mem_, o.max_step), "CVodeSetMaxStep");
        if (bdf) {
            A_ = SUNDenseMatrix(nx, nx, ctx_);
            ls_ = SUNLinSol_Dense(y_, A_, ctx_);
            check(CVodeSetLinearSolver(mem_, ls_, A_), "CVodeSetLinearSolver");
            check(CVodeSetJacFn(mem_, sundials_jacobian), "CVodeSetJacFn");
        } else {
            nls_ = SUNNonlinSol_FixedPoint(y_, 0, ctx_);
            check(CVodeSetNonlinearSolver(mem_, nls_), "CVodeSetNonlinearSolver");
        }
    }
    ~CvodeStepper() override {
        CVodeFree(&mem_);
        if (ls_) SUNLinSolFree(ls_);
        if (A_) SUNMatDestroy(A_);
        if (nls_) SUNNonlinSolFree(nls_);
        N_VDestroy(y_);
    }

    void restart(double t, const double* x, double stop) override {
        for (int i = 0; i < nx_; ++i) NV_Ith_S(y_, i) = x[i];
        check(CVodeReInit(mem_, t, y_), "CVodeReInit");
        check(CVodeSetStopTime(mem_, stop), "CVodeSetStopTime");
    }

    void advance(double tout, double* x) override {
        sunrealtype reached = 0;
        check(CVode(mem_, tout, y_, &reached, CV_NORMAL), "CVode");
        for (int i = 0; i < nx_; ++i) x[i] = NV_Ith_S(y_, i);
    }

    Statistics statistics() const override {
        long steps = 0, fevals = 0, jevals = 0, etf = 0, ncf = 0;
        CVodeGetNumSteps(mem_, &steps);
        CVodeGetNumRhsEvals(mem_, &fevals);
        CVodeGetNumErrTestFails(mem_, &etf);
        CVodeGetNumNonlinSolvConvFails(mem_, &ncf);
        if (ls_) CVodeGetNumJacEvals(mem_, &jevals);
        Statistics s;
        s.steps = steps;
        s.rhs_evals = fevals;
        s.jac_evals = jevals;
        s.error_test_failures = etf;
        s.nonlinear_failures = ncf;
        return s;
    }

private:
    void check(int flag, const char* call) const {
        if (flag >= 0) return;
        SolverState at;
        CVodeGetCurrentTime(mem_, &at.t);
        CVodeGetCurrentStep(mem_, &at.h);
        check_flag(flag, call, CVodeGetReturnFlagName, at, f_.error);
    }

    sundials::Context ctx_;
    const RightHandSide& f_;
    int nx_;
    N_Vector y_ = nullptr;
    void* mem_ = nullptr;
    SUNMatrix A_ = nullptr;
    SUNLinearSolver ls_ = nullptr;
    SUNNonlinearSolver nls_ = nullptr;
};

}  // namespace

std::unique_ptr<Stepper> make_cvode_stepper(const RightHandSide& f, int nx, const SimulationOptions& o, bool bdf) {
    return std::make_unique<CvodeStepper>(f, nx, o, bdf);
}

}  // namespace derive_runtime
