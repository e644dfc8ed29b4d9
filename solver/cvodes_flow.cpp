#include "solver/cvodes_flow.h"

#include "solver/cvodes_dynamics.h"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace climb::solver {

struct CvodesFlow::Impl : CvodesDynamics {
    SUNContext ctx = nullptr;
    void* mem = nullptr;
    N_Vector y = nullptr;
    N_Vector* yS = nullptr;
    SUNMatrix J = nullptr;
    SUNLinearSolver LS = nullptr;
    std::vector<double> x0;
    double t = 0.0;  // where the integration stands
    // f does not depend on x (xdot = u, no predicted Qh): the flow x0 + t u is what
    // the generated step computes exactly, and there is nothing to integrate.
    bool exact = false;

    Impl(const climb_model& model, double rtol, double atol);
    ~Impl() { free_all(); }
    void free_all();
    void check(int flag, const char* what) const {
        if (flag < 0) throw std::runtime_error(std::string("CvodesFlow(") + m.name + "): " + what + " failed with flag " +
                                               std::to_string(flag));
    }
};

CvodesFlow::Impl::Impl(const climb_model& model, double rtol, double atol) : CvodesDynamics(model), x0(model.nx) {
    if (!(rtol > 0) || !(atol > 0)) throw std::invalid_argument("CvodesFlow: tolerances must be positive");
    exact = model.dynamics == CLIMB_DYNAMICS_KINEMATIC && model.x_qh < 0 && model.nu == model.nx;
    if (exact) return;  // no CVODES memory: nothing to integrate
    try {
        check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
        y = N_VNew_Serial(nx, ctx);
        if (!y) throw std::runtime_error("CvodesFlow: N_VNew_Serial failed");
        check(N_VEnableFusedOps_Serial(y, SUNTRUE), "N_VEnableFusedOps_Serial");
        N_VConst(0.0, y);
        yS = N_VCloneVectorArray(nz, y);
        if (!yS) throw std::runtime_error("CvodesFlow: N_VCloneVectorArray failed");
        for (int j = 0; j < nz; ++j) N_VConst(0.0, yS[j]);
        mem = CVodeCreate(CV_BDF, ctx);
        if (!mem) throw std::runtime_error("CvodesFlow: CVodeCreate failed");
        check(CVodeInit(mem, &CvodesDynamics::rhs, 0.0, y), "CVodeInit");
        check(CVodeSetUserData(mem, static_cast<CvodesDynamics*>(this)), "CVodeSetUserData");
        check(CVodeSStolerances(mem, rtol, atol), "CVodeSStolerances");
        check(CVodeSetMaxNumSteps(mem, 100000), "CVodeSetMaxNumSteps");
        J = SUNDenseMatrix(nx, nx, ctx);
        LS = SUNLinSol_Dense(y, J, ctx);
        if (!J || !LS) throw std::runtime_error("CvodesFlow: dense matrix / linear solver creation failed");
        check(CVodeSetLinearSolver(mem, LS, J), "CVodeSetLinearSolver");
        check(CVodeSetJacFn(mem, &CvodesDynamics::jac), "CVodeSetJacFn");
        check(CVodeSensInit(mem, nz, CV_STAGGERED, &CvodesDynamics::sens_rhs, yS), "CVodeSensInit");
        check(CVodeSensEEtolerances(mem), "CVodeSensEEtolerances");
        check(CVodeSetSensErrCon(mem, SUNTRUE), "CVodeSetSensErrCon");
    } catch (...) {
        free_all();
        throw;
    }
}

void CvodesFlow::Impl::free_all() {
    if (mem) CVodeFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (J) SUNMatDestroy(J);
    if (yS) N_VDestroyVectorArray(yS, nz);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
    mem = nullptr, LS = nullptr, J = nullptr, yS = nullptr, y = nullptr, ctx = nullptr;
}

CvodesFlow::CvodesFlow(const climb_model& m, double rtol, double atol) : impl_(std::make_unique<Impl>(m, rtol, atol)) {}
CvodesFlow::~CvodesFlow() = default;

void CvodesFlow::begin(const double* x, const double* u, double h) {
    Impl& s = *impl_;
    for (int i = 0; i < s.nx; ++i) s.x0[i] = x[i];
    for (int i = 0; i < s.nu; ++i) s.u[i] = u[i];
    s.t = 0.0;
    if (s.exact) return;
    double* y = N_VGetArrayPointer(s.y);
    for (int i = 0; i < s.nx; ++i) y[i] = x[i];
    for (int j = 0; j < s.nz; ++j) {
        N_VConst(0.0, s.yS[j]);
        if (j < s.nx) N_VGetArrayPointer(s.yS[j])[j] = 1.0;
    }
    s.check(CVodeReInit(s.mem, 0.0, s.y), "CVodeReInit");
    s.check(CVodeSensReInit(s.mem, CV_STAGGERED, s.yS), "CVodeSensReInit");
    s.check(CVodeSetStopTime(s.mem, h), "CVodeSetStopTime");
    // The first step tried is the whole stage: exact for xdot = u (a constant
    // derivative: BDF's error estimate is zero), cut by the error test where not.
    s.check(CVodeSetInitStep(s.mem, h), "CVodeSetInitStep");
}

// Times must come in increasing order after begin(); t = 0 is the start itself.
void CvodesFlow::at(double t, double* x, double* A, double* B) {
    Impl& s = *impl_;
    const int nx = s.nx, nu = s.nu;
    if (t == 0.0) {
        for (int i = 0; i < nx; ++i) x[i] = s.x0[i];
        for (int i = 0; i < nx * nx; ++i) A[i] = 0.0;
        for (int i = 0; i < nx; ++i) A[i * (nx + 1)] = 1.0;
        for (int i = 0; i < nx * nu; ++i) B[i] = 0.0;
        return;
    }
    if (s.exact) {
        s.m.step_sens(s.x0.data(), s.u.data(), t, x, A, B);
        return;
    }
    if (t < s.t) throw std::invalid_argument("CvodesFlow::at: times must increase");
    if (t > s.t) {  // (again at the same time: the values it has)
        realtype reached = s.t;
        s.check(CVode(s.mem, t, s.y, &reached, CV_NORMAL), "CVode");
        s.check(CVodeGetSens(s.mem, &reached, s.yS), "CVodeGetSens");
        s.t = t;
    }
    const double* y = N_VGetArrayPointer(s.y);
    for (int i = 0; i < nx; ++i) x[i] = y[i];
    for (int j = 0; j < nx + nu; ++j) {
        const double* sj = N_VGetArrayPointer(s.yS[j]);
        double* dst = j < nx ? A + static_cast<std::size_t>(nx) * j : B + static_cast<std::size_t>(nx) * (j - nx);
        for (int r = 0; r < nx; ++r) dst[r] = sj[r];
    }
}

bool CvodesFlow::exact() const { return impl_->exact; }

long CvodesFlow::steps() const {
    if (impl_->exact) return 0;
    long n = 0;
    CVodeGetNumSteps(impl_->mem, &n);
    return n;
}

}  // namespace climb::solver
