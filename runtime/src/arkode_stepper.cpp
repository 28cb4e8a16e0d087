// ARKODE: the DIRK TR-BDF2 (MATLAB's ode23tb) with the analytic Jacobian, or explicit DP5(4).
#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "integration_error.hpp"
#include "stepper.hpp"

namespace derive_runtime {
namespace {

class ArkodeStepper final : public Stepper {
public:
    ArkodeStepper(const RightHandSide& f, int nx, const SimulationOptions& o, bool implicit)
        : f_(f), nx_(nx), implicit_(implicit) {
        y_ = N_VNew_Serial(nx, ctx_);
        if (!y_) throw IntegrationError("ARKODE: out of memory");
        N_VConst(0.0, y_);
        if (implicit_) {
            mem_ = ARKStepCreate(nullptr, sundials_rhs, o.t0, y_, ctx_);
            if (!mem_) throw IntegrationError("ARKStepCreate failed");
            check(ARKStepSetTableNum(mem_, ARKODE_TRBDF2_3_3_2, ARKODE_ERK_NONE), "ARKStepSetTableNum");
            check(ARKStepSStolerances(mem_, o.rtol, o.atol), "ARKStepSStolerances");
            check(ARKStepSetUserData(mem_, const_cast<RightHandSide*>(&f_)), "ARKStepSetUserData");
            check(ARKStepSetMaxNumSteps(mem_, o.max_steps), "ARKStepSetMaxNumSteps");
            if (o.max_step > 0) check(ARKStepSetMaxStep(mem_, o.max_step), "ARKStepSetMaxStep");
            A_ = SUNDenseMatrix(nx, nx, ctx_);
            ls_ = SUNLinSol_Dense(y_, A_, ctx_);
            check(ARKStepSetLinearSolver(mem_, ls_, A_), "ARKStepSetLinearSolver");
            check(ARKStepSetJacFn(mem_, sundials_jacobian), "ARKStepSetJacFn");
        } else {
            mem_ = ERKStepCreate(sundials_rhs, o.t0, y_, ctx_);
            if (!mem_) throw IntegrationError("ERKStepCreate failed");
            check(ERKStepSetTableNum(mem_, ARKODE_DORMAND_PRINCE_7_4_5), "ERKStepSetTableNum");
            check(ERKStepSStolerances(mem_, o.rtol, o.atol), "ERKStepSStolerances");
            check(ERKStepSetUserData(mem_, const_cast<RightHandSide*>(&f_)), "ERKStepSetUserData");
            check(ERKStepSetMaxNumSteps(mem_, o.max_steps), "ERKStepSetMaxNumSteps");
            if (o.max_step > 0) check(ERKStepSetMaxStep(mem_, o.max_step), "ERKStepSetMaxStep");
        }
    }
    ~ArkodeStepper() override {
        if (implicit_) {
            ARKStepFree(&mem_);
        } else {
            ERKStepFree(&mem_);
        }
        if (ls_) SUNLinSolFree(ls_);
        if (A_) SUNMatDestroy(A_);
        N_VDestroy(y_);
    }

    void restart(double t, const double* x, double stop) override {
        for (int i = 0; i < nx_; ++i) NV_Ith_S(y_, i) = x[i];
        if (implicit_) {
            check(ARKStepReInit(mem_, nullptr, sundials_rhs, t, y_), "ARKStepReInit");
            check(ARKStepSetStopTime(mem_, stop), "ARKStepSetStopTime");
        } else {
            check(ERKStepReInit(mem_, sundials_rhs, t, y_), "ERKStepReInit");
            check(ERKStepSetStopTime(mem_, stop), "ERKStepSetStopTime");
        }
    }

    void advance(double tout, double* x) override {
        sunrealtype reached = 0;
        if (implicit_) {
            check(ARKStepEvolve(mem_, tout, y_, &reached, ARK_NORMAL), "ARKStepEvolve");
        } else {
            check(ERKStepEvolve(mem_, tout, y_, &reached, ARK_NORMAL), "ERKStepEvolve");
        }
        for (int i = 0; i < nx_; ++i) x[i] = NV_Ith_S(y_, i);
    }

    Statistics statistics() const override {
        Statistics s;
        long steps = 0, fe = 0, fi = 0, etf = 0, jevals = 0, ncf = 0;
        if (implicit_) {
            ARKStepGetNumSteps(mem_, &steps);
            ARKStepGetNumRhsEvals(mem_, &fe, &fi);
            ARKStepGetNumErrTestFails(mem_, &etf);
            ARKStepGetNumJacEvals(mem_, &jevals);
            ARKStepGetNumNonlinSolvConvFails(mem_, &ncf);
        } else {
            ERKStepGetNumSteps(mem_, &steps);
            ERKStepGetNumRhsEvals(mem_, &fe);
            ERKStepGetNumErrTestFails(mem_, &etf);
        }
        s.steps = steps;
        s.rhs_evals = fe + fi;
        s.jac_evals = jevals;
        s.error_test_failures = etf;
        s.nonlinear_failures = ncf;
        return s;
    }

private:
    void check(int flag, const char* call) const {
        if (flag >= 0) return;
        SolverState at;
        if (implicit_) {
            ARKStepGetCurrentTime(mem_, &at.t);
            ARKStepGetCurrentStep(mem_, &at.h);
        } else {
            ERKStepGetCurrentTime(mem_, &at.t);
            ERKStepGetCurrentStep(mem_, &at.h);
        }
        check_flag(flag, call, implicit_ ? ARKStepGetReturnFlagName : ERKStepGetReturnFlagName, at, f_.error);
    }

    sundials::Context ctx_;
    const RightHandSide& f_;
    int nx_;
    bool implicit_;
    N_Vector y_ = nullptr;
    void* mem_ = nullptr;
    SUNMatrix A_ = nullptr;
    SUNLinearSolver ls_ = nullptr;
};

}  // namespace

std::unique_ptr<Stepper> make_arkode_stepper(const RightHandSide& f, int nx, const SimulationOptions& o, bool implicit) {
    return std::make_unique<ArkodeStepper>(f, nx, o, implicit);
}

}  // namespace derive_runtime
