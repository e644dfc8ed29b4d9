// `ipopt`: the full multiple-shooting NLP of the OCP (solver/ocp.h) solved by
// Ipopt (Debian's 3.11, MUMPS) through its TNLP interface, to convergence at
// every update, warm-started from the previous solution (primal and multipliers).
//
// The NLP. Variables interleaved per stage, nz = nx + nu:
//     w = [x_0, u_0, x_1, u_1, ..., x_{N-1}, u_{N-1}, x_N]     (n = N nz + nx)
// so stage k's z_k = (x_k, u_k) is the contiguous block w[k nz, k nz + nz).
// Constraints, (N+1) nx equalities:
//     c_0     = x_0 - x0_measured                  = 0
//     c_{k+1} = x_{k+1} - F(x_k, u_k),  k < N      = 0
// with F, A = dF/dx, B = dF/du from the prediction integrator (`discrete` or
// `cvodes`, as Sqp). Bounds: ocp.u_lower/upper on every u_k, ocp.x_lower/upper
// on x_k for k >= 1 (infinite -> Ipopt's +-1e19), x_0 free.
// Objective: sum of the integrator's stage costs + the terminal cost; gradient
// from StageResult::grad and the terminal gradient.
//
// Hessian of the Lagrangian: obj_factor times the stage Hessians (Hessian::Exact
// from the integrator, whatever ocp.hessian says: Ipopt needs the true Hessian,
// the tip-space one is rti's), block-diagonal over z_k, plus the terminal
// Hessian over x_N; lower triangles of dense blocks, structure given once (the
// Jacobian likewise: dense [-A -B I] per stage). The constraints' second
// derivatives vanish when the step F is affine in (x, u) (xdot = u, the linear
// actuator lag): the Hessian is then exact. Whether it is affine is checked
// numerically at construction: A and B at four probe points (and two step
// lengths) must agree; Ipopt is then also told the Jacobian is constant.
// For a step that is not affine (patent10_qhp: the predicted Qh states make the
// flow depend on x) the integrators have no second-order state sensitivities, so
// Nlp adds them: sum over the Simpson nodes t = h/2, h of c(t)' d2x(t)/dz2, with
// c the cost's state gradient there (times the node weight and obj_factor) and,
// at t = h, minus the defect's multiplier; d2x/dz2 by forward differences of the
// generated step sensitivities (2 (nz + 1) calls of m.step_sens per stage, 0.7 us
// each). The Hessian is then exact to ~1e-8 (with `cvodes`: to the discrete
// scheme's approximation of those terms). Measured on patent10_qhp, from sqp's
// optimum perturbed by 0.05 on the reference OCP: 3 iterations; with the
// integrator's Hessian alone Ipopt wandered for 200 (in the closed loop, where
// most speed rewards are off, it got by); with Ipopt's limited-memory Hessian
// (IpoptHessian::LimitedMemory, kept on request) 54, and over a closed-loop climb
// of the grid wall at dt_ctrl 0.05 176 per update on average, 165 of 421 updates
// failed (with the terms: 4.7 on average, none failed).
// (Exploiting the blocks' sparsity, 168 of 300 Hessian entries for patent10,
// changed nothing measurable: MUMPS's per-call overhead dominates at this size.)
//
// Warm start: the previous iterate, multipliers included (Ipopt's
// warm_start_init_point, pushes of 1e-8, mu_init 1e-7), kept, shifted by one
// stage, or by a fraction of one (OptimizerOptions::warm_start, exactly as Sqp
// moves its trajectories; the multipliers move the same way). After set_guess
// there are no multipliers: Ipopt initialises them, from mu_init 1e-4 with bound
// multipliers mu / slack and pushes of 1e-6 (with Ipopt's defaults the first
// barrier problems pull a converged guess into another local minimum). The very
// first solve without a guess (states x0, inputs 0) uses Ipopt's defaults.
// Tuned over closed-loop climbs (MUMPS with AMD ordering and no scaling,
// refinement only on demand, monotone mu): see ipopt_optimizer.cpp.
//
// Ipopt's status -> SolveStatus:
//     Solve_Succeeded                                     -> Converged
//     Maximum_Iterations_Exceeded, Maximum_CpuTime_Exceeded,
//     Solved_To_Acceptable_Level, Feasible_Point_Found,
//     User_Requested_Stop                                  -> IterationLimit (a usable iterate,
//                                                             not at the tolerance)
//     Search_Direction_Becomes_Too_Small, Restoration_Failed,
//     Infeasible_Problem_Detected                          -> LineSearchFailed (the filter line
//                                                             search / restoration made no progress)
//     Invalid_Number_Detected, Diverging_Iterates          -> NonFinite
//     Error_In_Step_Computation, Not_Enough_Degrees_Of_Freedom,
//     and every other error                                -> QpFailed (the Newton/KKT step, our
//                                                             QP's analogue, could not be had)
// An exception in an evaluation (CVODES failing) is an evaluation error to Ipopt,
// not a crash. SolveStats: iterations = Ipopt's, kkt = max(unscaled dual
// infeasibility, constraint violation) at the end, cost = J there.
//
// OptimizerOptions used: max_iterations (max_iter), kkt_tolerance (tol,
// dual_inf_tol and constr_viol_tol), warm_start, shift_fraction. Ipopt has no
// options struct of its own (the Hessian choice is a constructor argument); the
// sub-structs sqp, nlopt and cgmres are the other optimisers' and are ignored.
#pragma once

#include <memory>
#include <vector>

#include "solver/optimizer.h"

namespace climb::solver {

// What Ipopt gets as the Hessian of the Lagrangian.
enum class IpoptHessian {
    Auto,           // exact: the integrator's Hessians, plus second-order terms for a step not affine
    LimitedMemory,  // Ipopt's limited-memory quasi-Newton (L-BFGS) approximation
};

class IpoptOptimizer final : public Optimizer {
public:
    IpoptOptimizer(const climb_model& m, int stages, const OptimizerOptions& options,
                   IpoptHessian hessian = IpoptHessian::Auto);
    ~IpoptOptimizer() override;
    IpoptOptimizer(const IpoptOptimizer&) = delete;
    IpoptOptimizer& operator=(const IpoptOptimizer&) = delete;

    const char* name() const override { return "ipopt"; }
    const char* version() const override;
    SolveStats solve(const Ocp& ocp, const double* x0) override;
    const std::vector<double>& states() const override;
    const std::vector<double>& inputs() const override;
    void set_guess(const std::vector<double>& states, const std::vector<double>& inputs) override;

    // Whether the step is affine in (x, u) (probed at construction; see above).
    bool affine_step() const;
    // Whether Ipopt gets the exact Hessian of the Lagrangian (not limited-memory).
    bool exact_hessian() const;
    bool limited_memory() const;
    // Ipopt's own return status of the last solve (ApplicationReturnStatus, as an int).
    int ipopt_status() const;

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace climb::solver
