// What both CVODES users (solver/integrator_cvodes.*, solver/cvodes_flow.*) hand CVODES
// for one stage: the state's right-hand side xdot = f(x, u) with u held, its Jacobian
// f_x, and the forward sensitivities s_j' = f_x s_j + f_u e_j (j >= nx: the input
// directions), all by the generated functions. CVODES's user data must be a
// CvodesDynamics* (a derived object passes `static_cast<CvodesDynamics*>(this)`).
#pragma once

#include <cvodes/cvodes.h>

#include <vector>

#include "climbmpc/model.h"

namespace climb::solver {

struct CvodesDynamics {
    const climb_model& m;
    int nx, nu, nz;
    std::vector<double> u;             // the stage's held input
    std::vector<double> xdot, fx, fu;  // scratch of the callbacks

    explicit CvodesDynamics(const climb_model& model);

    static int rhs(realtype t, N_Vector y, N_Vector ydot, void* ud);
    static int jac(realtype t, N_Vector y, N_Vector fy, SUNMatrix Jm, void* ud, N_Vector, N_Vector, N_Vector);
    static int sens_rhs(int Ns, realtype t, N_Vector y, N_Vector ydot, N_Vector* yS, N_Vector* ySdot, void* ud,
                        N_Vector, N_Vector);
};

}  // namespace climb::solver
