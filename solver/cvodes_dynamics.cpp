#include "solver/cvodes_dynamics.h"

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace climb::solver {

CvodesDynamics::CvodesDynamics(const climb_model& model)
    : m(model), nx(model.nx), nu(model.nu), nz(model.nx + model.nu), u(model.nu, 0.0), xdot(model.nx, 0.0),
      fx(static_cast<std::size_t>(model.nx) * model.nx, 0.0), fu(static_cast<std::size_t>(model.nx) * model.nu, 0.0) {}

int CvodesDynamics::rhs(realtype, N_Vector y, N_Vector ydot, void* ud) {
    auto* s = static_cast<CvodesDynamics*>(ud);
    s->m.dyn(N_VGetArrayPointer(y), s->u.data(), N_VGetArrayPointer(ydot));
    return 0;
}

int CvodesDynamics::jac(realtype, N_Vector y, N_Vector, SUNMatrix Jm, void* ud, N_Vector, N_Vector, N_Vector) {
    auto* s = static_cast<CvodesDynamics*>(ud);
    // SUNDenseMatrix storage is column-major with leading dimension nx, as is m.dyn_jac's fx.
    s->m.dyn_jac(N_VGetArrayPointer(y), s->u.data(), s->xdot.data(), SUNDenseMatrix_Data(Jm), s->fu.data());
    return 0;
}

int CvodesDynamics::sens_rhs(int, realtype, N_Vector y, N_Vector, N_Vector* yS, N_Vector* ySdot, void* ud, N_Vector,
                             N_Vector) {
    auto* s = static_cast<CvodesDynamics*>(ud);
    const int nx = s->nx;
    s->m.dyn_jac(N_VGetArrayPointer(y), s->u.data(), s->xdot.data(), s->fx.data(), s->fu.data());
    const double* fx = s->fx.data();
    for (int j = 0; j < s->nz; ++j) {
        const double* sj = N_VGetArrayPointer(yS[j]);
        double* dj = N_VGetArrayPointer(ySdot[j]);
        if (j >= nx) {
            const double* fuj = s->fu.data() + static_cast<std::size_t>(nx) * (j - nx);
            for (int r = 0; r < nx; ++r) dj[r] = fuj[r];
        } else {
            for (int r = 0; r < nx; ++r) dj[r] = 0.0;
        }
        for (int k = 0; k < nx; ++k) {
            const double sk = sj[k];
            if (sk == 0.0) continue;
            const double* fxk = fx + static_cast<std::size_t>(nx) * k;
            for (int r = 0; r < nx; ++r) dj[r] += fxk[r] * sk;
        }
    }
    return 0;
}

}  // namespace climb::solver
