// ARKODE: the DIRK TR-BDF2 (MATLAB's ode23tb) with the analytic Jacobian, or explicit DP5(4).
#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "sundials_support.hpp"

namespace derive_runtime {
namespace {

using namespace sundials_support;

class ArkodeStepper final : public Stepper {
public:
    ArkodeStepper(const RightHandSide& f, int nx, const SimulationOptions& o, bool implicit)
        : f_(f), nx_(nx), implicit_(implicit), y_(require(N_VNew_Serial(nx, ctx_), "N_VNew_Serial")) {
        N_VConst(0.0, y_.get());
        if (implicit_) {
            ark_.reset(require(ARKStepCreate(nullptr, rhs, o.t0, y_.get(), ctx_), "ARKStepCreate"));
            check(ARKStepSetErrHandlerFn(mem(), error_handler, &messages_), "ARKStepSetErrHandlerFn");
            check(ARKStepSetTableNum(mem(), ARKODE_TRBDF2_3_3_2, ARKODE_ERK_NONE), "ARKStepSetTableNum");
            check(ARKStepSStolerances(mem(), o.rtol, o.atol), "ARKStepSStolerances");
            check(ARKStepSetUserData(mem(), const_cast<RightHandSide*>(&f_)), "ARKStepSetUserData");
            check(ARKStepSetMaxNumSteps(mem(), o.max_steps), "ARKStepSetMaxNumSteps");
            if (o.max_step > 0) check(ARKStepSetMaxStep(mem(), o.max_step), "ARKStepSetMaxStep");
            A_.reset(require(SUNDenseMatrix(nx, nx, ctx_), "SUNDenseMatrix"));
            ls_.reset(require(SUNLinSol_Dense(y_.get(), A_.get(), ctx_), "SUNLinSol_Dense"));
            check(ARKStepSetLinearSolver(mem(), ls_.get(), A_.get()), "ARKStepSetLinearSolver");
            check(ARKStepSetJacFn(mem(), jacobian), "ARKStepSetJacFn");
        } else {
            erk_.reset(require(ERKStepCreate(rhs, o.t0, y_.get(), ctx_), "ERKStepCreate"));
            check(ERKStepSetErrHandlerFn(mem(), error_handler, &messages_), "ERKStepSetErrHandlerFn");
            check(ERKStepSetTableNum(mem(), ARKODE_DORMAND_PRINCE_7_4_5), "ERKStepSetTableNum");
            check(ERKStepSStolerances(mem(), o.rtol, o.atol), "ERKStepSStolerances");
            check(ERKStepSetUserData(mem(), const_cast<RightHandSide*>(&f_)), "ERKStepSetUserData");
            check(ERKStepSetMaxNumSteps(mem(), o.max_steps), "ERKStepSetMaxNumSteps");
            if (o.max_step > 0) check(ERKStepSetMaxStep(mem(), o.max_step), "ERKStepSetMaxStep");
        }
    }

    void restart(double t, const double* x, double stop) override {
        if (started_) before_ = add(before_, current());
        started_ = true;
        ++before_.restarts;
        for (int i = 0; i < nx_; ++i) NV_Ith_S(y_.get(), i) = x[i];
        if (implicit_) {
            check(ARKStepReInit(mem(), nullptr, rhs, t, y_.get()), "ARKStepReInit");
            check(ARKStepSetStopTime(mem(), stop), "ARKStepSetStopTime");
        } else {
            check(ERKStepReInit(mem(), rhs, t, y_.get()), "ERKStepReInit");
            check(ERKStepSetStopTime(mem(), stop), "ERKStepSetStopTime");
        }
    }

    void advance(double tout, double* x) override {
        sunrealtype reached = 0;
        if (implicit_) {
            check(ARKStepEvolve(mem(), tout, y_.get(), &reached, ARK_NORMAL), "ARKStepEvolve");
        } else {
            check(ERKStepEvolve(mem(), tout, y_.get(), &reached, ARK_NORMAL), "ERKStepEvolve");
        }
        for (int i = 0; i < nx_; ++i) x[i] = NV_Ith_S(y_.get(), i);
    }

    Statistics statistics() const override { return started_ ? add(before_, current()) : before_; }

private:
    void* mem() const { return implicit_ ? ark_.get() : erk_.get(); }
    // ARKODE's counters since the last *ReInit.
    Statistics current() const {
        Statistics s;
        long steps = 0, fe = 0, fi = 0, etf = 0, jevals = 0, ncf = 0;
        if (implicit_) {
            ARKStepGetNumSteps(mem(), &steps);
            ARKStepGetNumRhsEvals(mem(), &fe, &fi);
            ARKStepGetNumErrTestFails(mem(), &etf);
            ARKStepGetNumJacEvals(mem(), &jevals);
            ARKStepGetNumNonlinSolvConvFails(mem(), &ncf);
        } else {
            ERKStepGetNumSteps(mem(), &steps);
            ERKStepGetNumRhsEvals(mem(), &fe);
            ERKStepGetNumErrTestFails(mem(), &etf);
        }
        s.steps = steps;
        s.rhs_evals = fe + fi;
        s.jac_evals = jevals;
        s.error_test_failures = etf;
        s.nonlinear_failures = ncf;
        return s;
    }
    void check(int flag, const char* call) const {
        if (flag >= 0) return;
        SolverState at;
        if (implicit_) {
            ARKStepGetCurrentTime(mem(), &at.t);
            ARKStepGetCurrentStep(mem(), &at.h);
        } else {
            ERKStepGetCurrentTime(mem(), &at.t);
            ERKStepGetCurrentStep(mem(), &at.h);
        }
        check_flag(flag, call, implicit_ ? ARKStepGetReturnFlagName : ERKStepGetReturnFlagName, at, f_.error,
                   messages_.last_error);
    }

    sundials::Context ctx_;  // first: destroyed last, after everything made from it
    const RightHandSide& f_;
    int nx_;
    bool implicit_;
    SolverMessages messages_;
    // Declared before the solver memory, so that *StepFree runs first (as SUNDIALS' examples).
    Vector y_;
    Matrix A_;
    LinearSolver ls_;
    Memory<ARKStepFree> ark_;
    Memory<ERKStepFree> erk_;
    Statistics before_;
    bool started_ = false;
};

}  // namespace

std::unique_ptr<Stepper> make_arkode_trbdf2_stepper(const RightHandSide& f, int nx, const SimulationOptions& o) {
    return std::make_unique<ArkodeStepper>(f, nx, o, true);
}
std::unique_ptr<Stepper> make_arkode_erk_stepper(const RightHandSide& f, int nx, const SimulationOptions& o) {
    return std::make_unique<ArkodeStepper>(f, nx, o, false);
}

}  // namespace derive_runtime
