// CvodesIntegrator: see integrator_cvodes.h for the semantics.
//
// How the three integrals are carried by CVODES (nz = nx + nu, z = [x0; u]):
//
//   state          y = x (nx), y' = f(x, u)                         CVodeInit; see "Method" below
//   sensitivities  s_j = dx/dz_j (nz vectors of nx), s_j' = f_x s_j + f_u e_j (j >= nx),
//                  s_j(0) = e_j for j < nx, 0 otherwise             CVodeSensInit (fS, staggered)
//   quadratures    yQ (2 + D, D = floor(nz/2)): yQ_0' = l(x, u, p); the rest' = 0 (placeholders)
//   quad. sens.    yQS_j (2 + D) for each j:
//                     yQS_j,0'   = g(x,u)' S_j       = g_x' s_j + g_u,j    -> grad_j
//                     yQS_j,1+d' = (S' H(x,u) S)_ij, i = (j + d) mod nz    -> hess(i, j) = hess(j, i)
//                  for d = 0..D, with S the nz x nz matrix whose column j is [s_j; e_j (j >= nx) or 0].
//                  The "circulant" packing covers every unordered pair {i, j} (offset i - j mod nz
//                  or j - i mod nz is <= D), so nz (D + 1) entries carry the symmetric Hessian
//                  instead of nz^2 (for even nz the offset-D entries are carried twice).
//
// yQS_j,0 is the true sensitivity of yQ_0 (the integrand of d cost/dz_j is the chain rule).
// The Hessian rows ride in the remaining components of the quadrature-sensitivity vectors:
// CVODES integrates each quadrature-sensitivity component as an independent integral of what
// fQS returns (fQS is user-supplied, so nothing differentiates or checks it), and fQS sees
// the state sensitivities yS, which is what S' H S needs; fQ cannot see yS, so this is the
// only place in the API where the integrand can be formed. The placeholders yQ_1..1+D (zero
// integrand) exist only to give the quadrature-sensitivity vectors that length. Because the
// components are under CVODES error control (CVodeSetQuadSensErrCon), the Hessian is as
// accurate as the cost and gradient: to the integrator tolerances, with dense output not
// needed and no fixed quadrature rule. The cost: one H evaluation and an O(nz^2 nx)
// product per accepted step, and step sizes chosen for the Hessian integrand as well.
// S'HS is formed exploiting S = [[Sx]; [0 I]], and only the packed entries.
//
// Method: BDF with a dense Newton solver and the analytic Jacobian f_x from m.dyn_jac, for the
// state and (staggered) for the sensitivities, for every model: right for the mildly stiff
// actuator lag (tau = 0.05 s against stages of up to 0.05 s), and harmless for the kinematic
// models (f_x = 0: Newton converges in one iteration). Adams with fixed-point iteration would
// suit the kinematic models better (about half the steps), but tried here (CV_ADAMS,
// SUNNonlinSol_FixedPoint + SUNNonlinSol_FixedPointSens, staggered, with quadrature
// sensitivities) it read uninitialised memory inside SUNDIALS 6.4.1 (valgrind) and gave
// run-to-run different, wrong gradients and Hessians; whether that is a SUNDIALS bug or a
// missing setup step was not established, so it is not used.
//
// Cost: the Debian SUNDIALS 6.4.1 library is built without optimisation, so the time per
// stage is dominated by CVODES's own vector operations on the nz state sensitivities and
// nz quadrature sensitivities, times the number of steps that the tolerances demand.
#include "solver/integrator_cvodes.h"

#include "solver/cvodes_dynamics.h"
#include "solver/cvodes_flow.h"
#include "solver/integrator_discrete.h"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace climb::solver {

struct CvodesIntegrator::Impl : CvodesDynamics {
    int nd, nq;  // nd = D = nz / 2; nq: quadrature length 2 + D

    SUNContext ctx = nullptr;
    void* mem = nullptr;
    N_Vector y = nullptr;
    N_Vector yQ = nullptr;
    N_Vector* yS = nullptr;
    N_Vector* yQS = nullptr;
    SUNMatrix J = nullptr;
    SUNLinearSolver LS = nullptr;

    // Per-stage data read by the callbacks (and CvodesDynamics::u).
    const double* p = nullptr;
    const double* holds = nullptr;
    int n_holds = 0;
    Hessian kind = Hessian::TipSpace;

    // Scratch (all sized here, reused).
    std::vector<double> g, H, Sx, HS;

    Impl(const climb_model& model, double rtol, double atol);
    ~Impl();

    void check(int flag, const char* what) const {
        if (flag < 0) throw std::runtime_error(std::string("CvodesIntegrator(") + m.name + "): " + what +
                                               " failed with flag " + std::to_string(flag));
    }
    void free_all();

    static int quad_rhs(realtype t, N_Vector y, N_Vector yQdot, void* ud);
    static int quad_sens_rhs(int Ns, realtype t, N_Vector y, N_Vector* yS, N_Vector yQdot, N_Vector* yQSdot,
                             void* ud, N_Vector, N_Vector);
};

CvodesIntegrator::Impl::Impl(const climb_model& model, double rtol, double atol)
    : CvodesDynamics(model), nd((model.nx + model.nu) / 2), nq(2 + (model.nx + model.nu) / 2) {
    if (!(rtol > 0) || !(atol > 0)) throw std::invalid_argument("CvodesIntegrator: tolerances must be positive");
    g.assign(nz, 0.0);
    H.assign(static_cast<std::size_t>(nz) * nz, 0.0);
    Sx.assign(static_cast<std::size_t>(nx) * nz, 0.0);
    HS.assign(static_cast<std::size_t>(nz) * nz, 0.0);
    try {
        check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
        y = N_VNew_Serial(nx, ctx);
        yQ = N_VNew_Serial(nq, ctx);
        if (!y || !yQ) throw std::runtime_error("CvodesIntegrator: N_VNew_Serial failed");
        // Fused and vector-array operations: one call per array of sensitivities instead of one
        // per vector (CVODES clones every internal vector from these two).
        check(N_VEnableFusedOps_Serial(y, SUNTRUE), "N_VEnableFusedOps_Serial");
        check(N_VEnableFusedOps_Serial(yQ, SUNTRUE), "N_VEnableFusedOps_Serial");
        N_VConst(0.0, y);
        N_VConst(0.0, yQ);
        yS = N_VCloneVectorArray(nz, y);
        yQS = N_VCloneVectorArray(nz, yQ);
        if (!yS || !yQS) throw std::runtime_error("CvodesIntegrator: N_VCloneVectorArray failed");
        for (int j = 0; j < nz; ++j) {
            N_VConst(0.0, yS[j]);
            N_VConst(0.0, yQS[j]);
        }

        mem = CVodeCreate(CV_BDF, ctx);
        if (!mem) throw std::runtime_error("CvodesIntegrator: CVodeCreate failed");
        check(CVodeInit(mem, &CvodesDynamics::rhs, 0.0, y), "CVodeInit");
        check(CVodeSetUserData(mem, static_cast<CvodesDynamics*>(this)), "CVodeSetUserData");
        check(CVodeSStolerances(mem, rtol, atol), "CVodeSStolerances");
        check(CVodeSetMaxNumSteps(mem, 200000), "CVodeSetMaxNumSteps");

        J = SUNDenseMatrix(nx, nx, ctx);
        LS = SUNLinSol_Dense(y, J, ctx);
        if (!J || !LS) throw std::runtime_error("CvodesIntegrator: dense matrix / linear solver creation failed");
        check(CVodeSetLinearSolver(mem, LS, J), "CVodeSetLinearSolver");
        check(CVodeSetJacFn(mem, &CvodesDynamics::jac), "CVodeSetJacFn");

        check(CVodeQuadInit(mem, &Impl::quad_rhs, yQ), "CVodeQuadInit");
        check(CVodeQuadSStolerances(mem, rtol, atol), "CVodeQuadSStolerances");
        check(CVodeSetQuadErrCon(mem, SUNTRUE), "CVodeSetQuadErrCon");

        check(CVodeSensInit(mem, nz, CV_STAGGERED, &CvodesDynamics::sens_rhs, yS), "CVodeSensInit");
        check(CVodeSensEEtolerances(mem), "CVodeSensEEtolerances");
        check(CVodeSetSensErrCon(mem, SUNTRUE), "CVodeSetSensErrCon");

        check(CVodeQuadSensInit(mem, &Impl::quad_sens_rhs, yQS), "CVodeQuadSensInit");
        check(CVodeQuadSensEEtolerances(mem), "CVodeQuadSensEEtolerances");
        check(CVodeSetQuadSensErrCon(mem, SUNTRUE), "CVodeSetQuadSensErrCon");
    } catch (...) {
        free_all();
        throw;
    }
}

void CvodesIntegrator::Impl::free_all() {
    if (mem) CVodeFree(&mem);  // also frees the sensitivity and quadrature memory
    if (LS) SUNLinSolFree(LS);
    if (J) SUNMatDestroy(J);
    if (yQS) N_VDestroyVectorArray(yQS, nz);
    if (yS) N_VDestroyVectorArray(yS, nz);
    if (yQ) N_VDestroy(yQ);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
    mem = nullptr;
    LS = nullptr;
    J = nullptr;
    yQS = yS = nullptr;
    yQ = y = nullptr;
    ctx = nullptr;
}

CvodesIntegrator::Impl::~Impl() { free_all(); }

int CvodesIntegrator::Impl::quad_rhs(realtype, N_Vector y, N_Vector yQdot, void* ud) {
    auto* s = static_cast<Impl*>(static_cast<CvodesDynamics*>(ud));
    double* q = N_VGetArrayPointer(yQdot);
    s->m.stage_cost(N_VGetArrayPointer(y), s->u.data(), s->p, s->holds, s->n_holds, &q[0]);
    for (int i = 1; i < s->nq; ++i) q[i] = 0.0;  // placeholders for the Hessian rows
    return 0;
}

int CvodesIntegrator::Impl::quad_sens_rhs(int, realtype, N_Vector y, N_Vector* yS, N_Vector, N_Vector* yQSdot,
                                          void* ud, N_Vector, N_Vector) {
    auto* s = static_cast<Impl*>(static_cast<CvodesDynamics*>(ud));
    const int nx = s->nx, nz = s->nz;
    double l = 0.0;
    const double* x = N_VGetArrayPointer(y);
    if (s->kind == Hessian::TipSpace)
        s->m.stage_cost_hess_tipspace(x, s->u.data(), s->p, s->holds, s->n_holds, &l, s->g.data(), s->H.data());
    else
        s->m.stage_cost_hess(x, s->u.data(), s->p, s->holds, s->n_holds, &l, s->g.data(), s->H.data());

    // Sx (nx x nz): the state rows of S, column j = s_j.
    double* Sx = s->Sx.data();
    for (int j = 0; j < nz; ++j) {
        const double* sj = N_VGetArrayPointer(yS[j]);
        for (int r = 0; r < nx; ++r) Sx[r + static_cast<std::size_t>(nx) * j] = sj[r];
    }
    const double* H = s->H.data();
    const double* g = s->g.data();
    double* HS = s->HS.data();
    // HS = H S, S = [[Sx]; [0 I]]: HS(:, j) = H(:, 0:nx) Sx(:, j) + (j >= nx ? H(:, j) : 0).
    for (int j = 0; j < nz; ++j) {
        double* hsj = HS + static_cast<std::size_t>(nz) * j;
        if (j >= nx) {
            const double* hj = H + static_cast<std::size_t>(nz) * j;
            for (int r = 0; r < nz; ++r) hsj[r] = hj[r];
        } else {
            for (int r = 0; r < nz; ++r) hsj[r] = 0.0;
        }
        const double* sj = Sx + static_cast<std::size_t>(nx) * j;
        for (int k = 0; k < nx; ++k) {
            const double sk = sj[k];
            if (sk == 0.0) continue;
            const double* hk = H + static_cast<std::size_t>(nz) * k;
            for (int r = 0; r < nz; ++r) hsj[r] += hk[r] * sk;
        }
    }
    // M = S' HS, packed: M(i, j) = Sx(:, i)' HS(0:nx, j) + (i >= nx ? HS(i, j) : 0), i = (j + d) mod nz.
    for (int j = 0; j < nz; ++j) {
        double* qj = N_VGetArrayPointer(yQSdot[j]);
        const double* sj = Sx + static_cast<std::size_t>(nx) * j;
        double gj = j >= nx ? g[j] : 0.0;
        for (int k = 0; k < nx; ++k) gj += g[k] * sj[k];
        qj[0] = gj;
        const double* hsj = HS + static_cast<std::size_t>(nz) * j;
        for (int dd = 0; dd <= s->nd; ++dd) {
            const int i = (j + dd) % nz;
            const double* si = Sx + static_cast<std::size_t>(nx) * i;
            double mij = i >= nx ? hsj[i] : 0.0;
            for (int k = 0; k < nx; ++k) mij += si[k] * hsj[k];
            qj[1 + dd] = mij;
        }
    }
    return 0;
}

CvodesIntegrator::CvodesIntegrator(const climb_model& m, double rtol, double atol, Mode mode) : m_(m) {
    if (mode == Mode::Nodes) {
        flow_ = std::make_unique<CvodesFlow>(m, rtol, atol);
        nodes_ = std::make_unique<DiscreteIntegrator>(m, flow_.get());
    } else {
        impl_ = std::make_unique<Impl>(m, rtol, atol);
    }
}

CvodesIntegrator::~CvodesIntegrator() = default;

std::unique_ptr<CvodesIntegrator> make_prediction_cvodes(const climb_model& m) {
    return std::make_unique<CvodesIntegrator>(m, kPredictionRtol, kPredictionAtol, CvodesIntegrator::Mode::Nodes);
}

const climb_model& CvodesIntegrator::model() const { return m_; }

long CvodesIntegrator::last_num_steps() const {
    if (flow_) return flow_->steps();
    long n = 0;
    CVodeGetNumSteps(impl_->mem, &n);
    return n;
}

std::string CvodesIntegrator::last_stats() const {
    if (!impl_) return "steps " + std::to_string(flow_->steps());  // Mode::Nodes
    void* mem = impl_->mem;
    long nst = 0, nfe = 0, nsetups = 0, netf = 0, nni = 0, ncfn = 0, nfSe = 0, nfeS = 0, nsetupsS = 0, netfS = 0,
         nniS = 0, ncfnS = 0, nfQe = 0, netfQ = 0, nfQSe = 0, netfQS = 0, nje = 0;
    int qlast = 0;
    double hlast = 0;
    CVodeGetNumSteps(mem, &nst);
    CVodeGetNumRhsEvals(mem, &nfe);
    CVodeGetNumLinSolvSetups(mem, &nsetups);
    CVodeGetNumErrTestFails(mem, &netf);
    CVodeGetNumNonlinSolvIters(mem, &nni);
    CVodeGetNumNonlinSolvConvFails(mem, &ncfn);
    CVodeGetLastOrder(mem, &qlast);
    CVodeGetLastStep(mem, &hlast);
    CVodeGetNumJacEvals(mem, &nje);
    CVodeGetSensStats(mem, &nfSe, &nfeS, &netfS, &nsetupsS);
    CVodeGetSensNonlinSolvStats(mem, &nniS, &ncfnS);
    CVodeGetQuadStats(mem, &nfQe, &netfQ);
    CVodeGetQuadSensStats(mem, &nfQSe, &netfQS);
    return "steps " + std::to_string(nst) + " f " + std::to_string(nfe) + " lsetups " + std::to_string(nsetups) +
           " jac " + std::to_string(nje) + " errfails " + std::to_string(netf) + " newton " + std::to_string(nni) +
           " convfails " + std::to_string(ncfn) + " | sens fS " + std::to_string(nfSe) + " errfails " +
           std::to_string(netfS) + " newton " + std::to_string(nniS) + " convfails " + std::to_string(ncfnS) +
           " | fQ " + std::to_string(nfQe) + " errfailsQ " + std::to_string(netfQ) + " fQS " + std::to_string(nfQSe) +
           " errfailsQS " + std::to_string(netfQS) + " | last order " + std::to_string(qlast) + " last h " +
           std::to_string(hlast);
}

void CvodesIntegrator::stage(const StageData& d, const double* x, const double* u, Hessian kind, StageResult& out) {
    const int nx = m_.nx, nu = m_.nu, nz = nx + nu;
    if (!d.model || d.model->nx != nx || d.model->nu != nu)
        throw std::invalid_argument("CvodesIntegrator::stage: StageData.model does not match the integrator's model");
    if (!(d.h > 0)) throw std::invalid_argument("CvodesIntegrator::stage: h must be positive");
    if (static_cast<int>(out.x_next.size()) != nx || static_cast<int>(out.grad.size()) != nz ||
        static_cast<int>(out.hess.size()) != nz * nz || static_cast<int>(out.A.size()) != nx * nx ||
        static_cast<int>(out.B.size()) != nx * nu)
        throw std::invalid_argument("CvodesIntegrator::stage: StageResult not sized (call resize(model))");
    if (nodes_) {
        nodes_->stage(d, x, u, kind, true, out);
        return;
    }
    Impl& s = *impl_;

    for (int i = 0; i < nu; ++i) s.u[i] = u[i];
    s.p = d.p;
    s.holds = d.holds;
    s.n_holds = d.n_holds;
    s.kind = kind;

    double* y = N_VGetArrayPointer(s.y);
    for (int i = 0; i < nx; ++i) y[i] = x[i];
    for (int j = 0; j < nz; ++j) {
        N_VConst(0.0, s.yS[j]);
        if (j < nx) N_VGetArrayPointer(s.yS[j])[j] = 1.0;
        N_VConst(0.0, s.yQS[j]);
    }
    N_VConst(0.0, s.yQ);

    s.check(CVodeReInit(s.mem, 0.0, s.y), "CVodeReInit");
    s.check(CVodeSensReInit(s.mem, CV_STAGGERED, s.yS), "CVodeSensReInit");
    s.check(CVodeQuadReInit(s.mem, s.yQ), "CVodeQuadReInit");
    s.check(CVodeQuadSensReInit(s.mem, s.yQS), "CVodeQuadSensReInit");
    s.check(CVodeSetStopTime(s.mem, d.h), "CVodeSetStopTime");

    realtype t = 0.0;
    s.check(CVode(s.mem, d.h, s.y, &t, CV_NORMAL), "CVode");
    s.check(CVodeGetSens(s.mem, &t, s.yS), "CVodeGetSens");
    s.check(CVodeGetQuad(s.mem, &t, s.yQ), "CVodeGetQuad");
    s.check(CVodeGetQuadSens(s.mem, &t, s.yQS), "CVodeGetQuadSens");

    for (int i = 0; i < nx; ++i) out.x_next[i] = y[i];
    for (int j = 0; j < nz; ++j) {
        const double* sj = N_VGetArrayPointer(s.yS[j]);
        double* dst = j < nx ? out.A.data() + static_cast<std::size_t>(nx) * j
                             : out.B.data() + static_cast<std::size_t>(nx) * (j - nx);
        for (int r = 0; r < nx; ++r) dst[r] = sj[r];
    }
    out.cost = N_VGetArrayPointer(s.yQ)[0];
    for (int j = 0; j < nz; ++j) {
        const double* qj = N_VGetArrayPointer(s.yQS[j]);
        out.grad[j] = qj[0];
        for (int dd = 0; dd <= s.nd; ++dd) {
            const int i = (j + dd) % nz;
            out.hess[i + static_cast<std::size_t>(nz) * j] = qj[1 + dd];
            out.hess[j + static_cast<std::size_t>(nz) * i] = qj[1 + dd];
        }
    }
}

}  // namespace climb::solver
