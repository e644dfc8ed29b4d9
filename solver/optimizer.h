// One interface for every optimiser. An optimiser owns its iterate (the state
// and input trajectories over the horizon and the multipliers), warm-starts from
// it at the next update, and returns the first input of its plan.
//
// Adding an optimiser: one file that implements Optimizer, and one line in
// solver/registry.cpp.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "solver/ocp.h"

namespace climb::solver {

enum class WarmStart {
    Keep,        // start from the previous solution as it is (spec section 7: best for RTI)
    Shift,       // move it one stage forward in time, repeating the last input
    Fractional,  // move it forward by shift_fraction of a stage (the update period), interpolating
};
const char* to_string(WarmStart w);

struct OptimizerOptions {
    int max_iterations = 50;         // SQP iterations per update, at most
    int min_iterations = 1;          // always taken (RTI: 1)
    double kkt_tolerance = 1e-8;     // converged below this
    double on_demand_kkt = 0.0;      // > 0: past min_iterations, stop once the KKT residual is below it
    WarmStart warm_start = WarmStart::Keep;
    double shift_fraction = 0.0;     // Fractional: dt_ctrl / stage length (the closed loop sets it when 0)
    double regularisation = 0.0;     // added to every input-block diagonal of the QP
    int max_line_search_cuts = 12;   // halvings of the step before giving up
    double qp_tolerance = 1e-9;      // interior point: complementarity and step (inf-norm)
    int qp_active_set_passes = 10;   // warm-started active-set passes before the interior point
    double exact_hessian_kkt = 0.0;  // > 0: below this KKT residual, iterate with the exact Hessian
    // nlopt (solver/nlopt_optimizer.h; max_iterations caps its objective evaluations):
    std::string nlopt_algorithm = "slsqp";  // "slsqp", "lbfgs" or "mma"
    double nlopt_max_seconds = 0.0;         // > 0: time budget per update (NLopt's maxtime)
    double nlopt_ftol_rel = 1e-10;          // NLopt's relative tolerance on J between iterations
    double nlopt_xtol_rel = 0.0;            // NLopt's relative tolerance on the inputs
    double nlopt_limit_margin = 0.3;        // joint limits this close to the warm start are constraints
    double nlopt_penalty = 1e4;             // lbfgs: weight of the quadratic joint-limit penalty
    // cgmres (solver/cgmres_optimizer.h, Ohtsuka's continuation/GMRES; kkt_tolerance: Converged below it):
    double update_period = 0.0;          // s between updates (dt_ctrl); 0: shift_fraction x stage length
    double cgmres_zeta = 0.0;            // 1/s, the continuation dF/dt = -zeta F; 0: 0.5 / update_period
    int cgmres_kmax = 5;                 // GMRES iterations per update
    double cgmres_fd_step = 1e-6;        // h of the forward-difference products F_U v, F_x xdot, F_t
    double cgmres_dummy_weight = 0.01;   // r_v: the dummy inputs' linear cost -r_v v per unit time (input bounds)
    double cgmres_horizon_growth = 0.0;  // 1/s: T(t) = T (1 - exp(-alpha t)) from the first update; 0: T throughout
    bool cgmres_euler = false;           // Ohtsuka's Euler scheme (H_x, H_u) instead of the OCP integrator's adjoint
    double cgmres_limit_weight = 1e5;    // rho of the joint-limit penalty rho/2 |violation|^2 per unit time; 0: ignored
    bool cgmres_preconditioner = true;   // GMRES right-preconditioned by the tip-space Riccati; false: plain GMRES
    int cgmres_preconditioner_period = 4;  // updates between its refreshes (each re-solve step refreshes it)
    double cgmres_init_kkt = 1e-6;       // initial solution: Newton-GMRES to ||F||_inf below this
    int cgmres_init_iterations = 100;    // ... at most this many Newton steps
    int cgmres_init_kmax = 30;           // ... of at most this many GMRES iterations each
    double cgmres_resolve_kkt = 1.0;     // > 0: an update that starts with ||F||_inf above this re-solves first
    int cgmres_resolve_steps = 3;        // ... with at most this many descent steps on J_b
    int cgmres_resolve_kmax = 0;         // ... of this many GMRES iterations (Newton); 0: the preconditioner's step
};

class Optimizer {
public:
    virtual ~Optimizer() = default;
    virtual const char* name() const = 0;
    virtual const char* version() const = 0;

    // One control update from the measured state x0 (nx).
    virtual SolveStats solve(const Ocp& ocp, const double* x0) = 0;

    // The plan: states (N+1) x nx and inputs N x nu, row by row.
    virtual const std::vector<double>& states() const = 0;
    virtual const std::vector<double>& inputs() const = 0;
    const double* first_input() const { return inputs().data(); }
    // Replace the iterate (e.g. by a converged solve before the first update).
    virtual void set_guess(const std::vector<double>& states, const std::vector<double>& inputs) = 0;
};

// Every optimiser: names, and construction by name.
std::vector<std::string> optimizer_names();
std::unique_ptr<Optimizer> make_optimizer(const std::string& name, const climb_model& model, int stages,
                                          const OptimizerOptions* options = nullptr);
// The options an optimiser uses when given none.
OptimizerOptions default_options(const std::string& name);

}  // namespace climb::solver
