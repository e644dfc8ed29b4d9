// The options of `cgmres` (solver/cgmres_optimizer.h, Ohtsuka's continuation/GMRES)
// beyond OptimizerOptions' common ones (kkt_tolerance: Converged below it;
// update_period or shift_fraction: the time step of the continuation):
// OptimizerOptions::cgmres. No Eigen here, so that optimizer.h stays light.
#pragma once

namespace climb::solver {

struct CgmresOptions {
    double zeta = 0.0;               // 1/s, the continuation dF/dt = -zeta F; default 0: 0.5 / update period
    int kmax = 5;                    // GMRES iterations per update; default 5
    double fd_step = 1e-6;           // h of the forward-difference products F_U v, F_x xdot, F_t; default 1e-6
    double dummy_weight = 0.01;      // r_v: the dummy inputs' linear cost -r_v v per unit time (input bounds); default 0.01
    double horizon_growth = 0.0;     // 1/s: T(t) = T (1 - exp(-alpha t)) from the first update; default 0: T throughout
    bool euler = false;              // Ohtsuka's Euler scheme (H_x, H_u) instead of the OCP integrator's adjoint; default false
    double limit_weight = 1e5;       // rho of the joint-limit penalty rho/2 |violation|^2 per unit time; 0: ignored; default 1e5
    bool preconditioner = true;      // GMRES right-preconditioned by the tip-space Riccati; false: plain GMRES; default true
    int preconditioner_period = 4;   // updates between its refreshes (each re-solve step refreshes it); default 4
    double init_kkt = 1e-6;          // initial solution: Newton-GMRES to ||F||_inf below this; default 1e-6
    int init_iterations = 100;       // ... at most this many Newton steps; default 100
    int init_kmax = 30;              // ... of at most this many GMRES iterations each; default 30
    double resolve_kkt = 1.0;        // > 0: an update that starts with ||F||_inf above this re-solves first; default 1
    int resolve_steps = 3;           // ... with at most this many descent steps on J_b; default 3
    int resolve_kmax = 0;            // ... of this many GMRES iterations (Newton); default 0: the preconditioner's step
};

}  // namespace climb::solver
