// Plant: see plant.h for the semantics.
//
// CVODE state y (ny): y = x (ny = nx) for tau = 0; y = [x; v] (ny = nx + nq) for tau > 0,
// where x' = f(x, v) (m.dyn with v as the input) and v' = (u - v) / tau.
// Jacobian, column-major with leading dimension ny (SUNDenseMatrix storage):
//   tau = 0:  f_x(x, u)
//   tau > 0:  [ f_x(x, v)   f_u(x, v) ]      (f_x = 0 and f_u = I for patent10 and quad8,
//             [ 0           -I / tau  ]       but taken from m.dyn_jac to stay generic)
//
// Method: Adams-Moulton (orders 1-12) with a dense Newton solver, not BDF. Every advance is
// a fresh initial-value problem (u jumps), so CVODE restarts at order 1 with a tiny step; at
// these tight tolerances the higher orders that Adams reaches pay off, and Newton (not
// fixed-point) iteration keeps it usable when tau is much shorter than dt. Measured on
// patent10, 200 advances of random u, rtol 1e-10 (steps per advance, Adams vs BDF):
// tau = 0.05: 22 vs 53 (dt 0.01), 38 vs 93 (dt 0.05); tau = 0.5: 13 vs 32; tau = 0.005:
// 51 vs 139; tau = 1e-3: 109 vs 330; tau = 1e-5: 253 vs 422 at about the same time per
// advance; the patent10_lag model at tau = 0 as for tau = 0.05. The kinematic models at
// tau = 0 take 3 steps either way (x' = u is integrated exactly by any order).
#include "solver/plant.h"

#include <cvodes/cvodes.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace climb::solver {

struct Plant::Impl {
    const climb_model& m;
    PlantOptions o;
    int nx, nu, nq, ny;
    bool lag;

    SUNContext ctx = nullptr;
    void* mem = nullptr;
    N_Vector y = nullptr;
    SUNMatrix J = nullptr;
    SUNLinearSolver LS = nullptr;

    std::vector<double> u;       // held input (nu)
    std::vector<double> qdot;    // speeds() (nq)
    std::vector<double> xdot, fx, fu;  // scratch: nx, nx*nx, nx*nu
    long nsteps = 0;
    char last_msg[512] = {0};    // CVODE's last error/warning message (fixed buffer: no allocation)

    Impl(const climb_model& model, const PlantOptions& opt);
    ~Impl() { free_all(); }
    void free_all();
    void check(int flag, const char* what) const;
    void update_speeds();

    static int rhs(realtype t, N_Vector y, N_Vector ydot, void* ud);
    static int jac(realtype t, N_Vector y, N_Vector fy, SUNMatrix Jm, void* ud, N_Vector, N_Vector, N_Vector);
    static void err_handler(int code, const char* module, const char* function, char* msg, void* ud);
};

Plant::Impl::Impl(const climb_model& model, const PlantOptions& opt)
    : m(model), o(opt), nx(model.nx), nu(model.nu), nq(model.nq), ny(model.nx), lag(opt.tau > 0) {
    if (!std::isfinite(o.tau) || o.tau < 0)
        throw std::invalid_argument(std::string("Plant(") + m.name + "): tau must be finite and >= 0");
    if (!(o.rtol > 0) || !(o.atol > 0) || !std::isfinite(o.rtol) || !std::isfinite(o.atol))
        throw std::invalid_argument(std::string("Plant(") + m.name + "): tolerances must be positive");
    if (lag) {
        // Kinematic: u is the configuration speed, so v can stand in for it. States after the
        // configuration (a predicted-Qh model's z, s) ride along in x' = f(x, v).
        if (m.dynamics != CLIMB_DYNAMICS_KINEMATIC || m.nu != m.nq)
            throw std::invalid_argument(std::string("Plant(") + m.name +
                                        "): tau > 0 needs a kinematic model (u = qdot); this model has its own "
                                        "actuator dynamics: use tau = 0");
        ny = nx + nq;
    }
    u.assign(nu, 0.0);
    qdot.assign(nq, 0.0);
    xdot.assign(nx, 0.0);
    fx.assign(static_cast<std::size_t>(nx) * nx, 0.0);
    fu.assign(static_cast<std::size_t>(nx) * nu, 0.0);
    try {
        check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
        y = N_VNew_Serial(ny, ctx);
        if (!y) throw std::runtime_error("Plant: N_VNew_Serial failed");
        double* yd = N_VGetArrayPointer(y);
        for (int i = 0; i < ny; ++i) yd[i] = i < nx ? m.x_nominal[i] : 0.0;

        mem = CVodeCreate(CV_ADAMS, ctx);
        if (!mem) throw std::runtime_error("Plant: CVodeCreate failed");
        check(CVodeSetErrHandlerFn(mem, &Impl::err_handler, this), "CVodeSetErrHandlerFn");
        check(CVodeInit(mem, &Impl::rhs, 0.0, y), "CVodeInit");
        check(CVodeSetUserData(mem, this), "CVodeSetUserData");
        check(CVodeSStolerances(mem, o.rtol, o.atol), "CVodeSStolerances");
        check(CVodeSetMaxNumSteps(mem, 100000), "CVodeSetMaxNumSteps");

        J = SUNDenseMatrix(ny, ny, ctx);
        LS = SUNLinSol_Dense(y, J, ctx);
        if (!J || !LS) throw std::runtime_error("Plant: dense matrix / linear solver creation failed");
        check(CVodeSetLinearSolver(mem, LS, J), "CVodeSetLinearSolver");
        check(CVodeSetJacFn(mem, &Impl::jac), "CVodeSetJacFn");
    } catch (...) {
        free_all();
        throw;
    }
    update_speeds();
}

void Plant::Impl::free_all() {
    if (mem) CVodeFree(&mem);
    if (LS) SUNLinSolFree(LS);
    if (J) SUNMatDestroy(J);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
    mem = nullptr;
    LS = nullptr;
    J = nullptr;
    y = nullptr;
    ctx = nullptr;
}

void Plant::Impl::check(int flag, const char* what) const {
    if (flag >= 0) return;
    std::string name = "?";
    if (char* n = CVodeGetReturnFlagName(flag)) {  // malloc'ed by SUNDIALS
        name = n;
        std::free(n);
    }
    std::string text = std::string("Plant(") + m.name + "): " + what + " failed: " + name + " (" +
                       std::to_string(flag) + ")";
    if (last_msg[0]) text += ": " + std::string(last_msg);
    throw std::runtime_error(text);
}

void Plant::Impl::err_handler(int, const char* module, const char* function, char* msg, void* ud) {
    auto* s = static_cast<Impl*>(ud);
    std::snprintf(s->last_msg, sizeof s->last_msg, "%s %s: %s", module ? module : "", function ? function : "",
                  msg ? msg : "");
}

// qdot: v for the lag plant; otherwise the first nq components of f(x, u).
void Plant::Impl::update_speeds() {
    const double* yd = N_VGetArrayPointer(y);
    if (lag) {
        for (int i = 0; i < nq; ++i) qdot[i] = yd[nx + i];
    } else {
        m.dyn(yd, u.data(), xdot.data());
        for (int i = 0; i < nq; ++i) qdot[i] = xdot[i];
    }
}

int Plant::Impl::rhs(realtype, N_Vector yv, N_Vector ydotv, void* ud) {
    auto* s = static_cast<Impl*>(ud);
    const double* yd = N_VGetArrayPointer(yv);
    double* dd = N_VGetArrayPointer(ydotv);
    if (!s->lag) {
        s->m.dyn(yd, s->u.data(), dd);
        return 0;
    }
    const double* v = yd + s->nx;
    s->m.dyn(yd, v, dd);
    const double r = 1.0 / s->o.tau;
    for (int i = 0; i < s->nq; ++i) dd[s->nx + i] = (s->u[i] - v[i]) * r;
    return 0;
}

int Plant::Impl::jac(realtype, N_Vector yv, N_Vector, SUNMatrix Jm, void* ud, N_Vector, N_Vector, N_Vector) {
    auto* s = static_cast<Impl*>(ud);
    const double* yd = N_VGetArrayPointer(yv);
    const int nx = s->nx, ny = s->ny;
    double* Jd = SUNDenseMatrix_Data(Jm);
    if (!s->lag) {
        // Leading dimension nx = ny: m.dyn_jac writes f_x straight into J.
        s->m.dyn_jac(yd, s->u.data(), s->xdot.data(), Jd, s->fu.data());
        return 0;
    }
    s->m.dyn_jac(yd, yd + nx, s->xdot.data(), s->fx.data(), s->fu.data());
    for (int c = 0; c < ny; ++c) {
        double* col = Jd + static_cast<std::size_t>(ny) * c;
        for (int r = 0; r < ny; ++r) col[r] = 0.0;
        if (c < nx) {
            const double* src = s->fx.data() + static_cast<std::size_t>(nx) * c;
            for (int r = 0; r < nx; ++r) col[r] = src[r];
        } else {
            const double* src = s->fu.data() + static_cast<std::size_t>(nx) * (c - nx);
            for (int r = 0; r < nx; ++r) col[r] = src[r];
            col[c] = -1.0 / s->o.tau;  // row nx + (c - nx) = c
        }
    }
    return 0;
}

Plant::Plant(const climb_model& m, const PlantOptions& o) : impl_(std::make_unique<Impl>(m, o)) {}
Plant::~Plant() = default;

void Plant::reset(const double* x) {
    Impl& s = *impl_;
    for (int i = 0; i < s.nx; ++i)
        if (!std::isfinite(x[i])) throw std::invalid_argument("Plant::reset: state is not finite");
    double* yd = N_VGetArrayPointer(s.y);
    for (int i = 0; i < s.nx; ++i) yd[i] = x[i];
    for (int i = s.nx; i < s.ny; ++i) yd[i] = 0.0;
    for (int i = 0; i < s.nu; ++i) s.u[i] = 0.0;
    s.nsteps = 0;
    s.update_speeds();
}

void Plant::advance(const double* u, double dt) {
    Impl& s = *impl_;
    if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("Plant::advance: dt must be positive and finite");
    for (int i = 0; i < s.nu; ++i)
        if (!std::isfinite(u[i])) throw std::invalid_argument("Plant::advance: input is not finite");
    for (int i = 0; i < s.nu; ++i) s.u[i] = u[i];
    s.last_msg[0] = '\0';
    s.nsteps = 0;
    // Each advance is its own initial-value problem on [0, dt] (u jumps between them, so
    // CVODE's history must not carry over).
    s.check(CVodeReInit(s.mem, 0.0, s.y), "CVodeReInit");
    s.check(CVodeSetStopTime(s.mem, dt), "CVodeSetStopTime");
    realtype t = 0.0;
    const int flag = CVode(s.mem, dt, s.y, &t, CV_NORMAL);
    CVodeGetNumSteps(s.mem, &s.nsteps);
    s.check(flag, "CVode");
    s.update_speeds();
}

const double* Plant::state() const { return N_VGetArrayPointer(impl_->y); }
const double* Plant::speeds() const { return impl_->qdot.data(); }
long Plant::steps() const { return impl_->nsteps; }
const climb_model& Plant::model() const { return impl_->m; }
const PlantOptions& Plant::options() const { return impl_->o; }

}  // namespace climb::solver
