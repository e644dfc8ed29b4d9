// `nlopt`: single shooting over the input sequence U = [u_0 .. u_{N-1}], through
// NLopt (SLSQP by default; L-BFGS and MMA selectable by NloptOptions::algorithm,
// solver/nlopt_options.h).
//
//   J(U) = sum_k stage cost(x_k, u_k) + Phi(x_N),   x_0 = measured, x_{k+1} = F(x_k, u_k),
//
// F and the stage cost integrals from the OCP's prediction integrator (`discrete`
// or `cvodes`), the input bounds as NLopt's bounds. The gradient is one backward
// (adjoint) sweep over the stage sensitivities A_k, B_k:
//   lambda_N = dPhi/dx_N + dP/dx_N,
//   dJ/du_k = g_u,k + B_k' lambda_{k+1},   lambda_k = g_x,k + dP/dx_k + A_k' lambda_{k+1},
// P the joint-limit penalty when one is used (L-BFGS), zero otherwise.
//
// Joint limits (x_lower, x_upper, k >= 1): SLSQP and MMA take them as a
// vector-valued inequality constraint; each row d x_{k,i} / dU is one more backward
// sweep (x_{k,i} through the same A_k, B_k). Only the limits that the warm start's
// rollout comes within nlopt.limit_margin of are passed (SLSQP's subproblem is dense
// in every constraint row); a limit outside that set that the result violates joins
// it and the solve is repeated from the result (at most twice per update). L-BFGS
// takes bounds only: for it the limits are a quadratic penalty nlopt.penalty / 2 *
// violation^2, which lets a limit be overshot by about |dJ/dx| / nlopt.penalty.
//
// SolveStats: iterations = objective evaluations (rollouts, with or without the
// adjoint sweep, each one real; NLopt's repeated requests at a point just evaluated
// are answered from a cache); qp_iterations = NLopt's own calls (the cache hits
// included); kkt = the inf-norm of the projected gradient of the objective NLopt
// minimised over the input box, less least-squares multipliers of the active joint
// constraints, plus the largest limit violation. States: the rollout of the plan.
#pragma once

#include <memory>
#include <vector>

#include "solver/integrator_cvodes.h"
#include "solver/integrator_discrete.h"
#include "solver/nlopt_options.h"
#include "solver/optimizer.h"

namespace climb::solver {

// J(U) by a rollout, dJ/dU by the adjoint sweep. Buffers sized once; evaluate()
// does not allocate (the cvodes integrator is made on its first use).
class SingleShooting {
public:
    SingleShooting(const climb_model& m, int stages);

    // J(U) + P(U) (P: the joint-limit penalty with weight `penalty`, 0: none), the
    // rollout into states(). With `derivatives`, also the stage sensitivities and the
    // gradient (gradient(), N x nu). Without, the discrete integrator computes values
    // only (cvodes always computes everything).
    double evaluate(const Ocp& ocp, const double* x0, const double* U, bool derivatives, double penalty = 0.0);

    const std::vector<double>& states() const { return X_; }    // (N+1) x nx, row per stage
    const std::vector<double>& gradient() const { return g_; }  // N x nu
    double cost() const { return cost_; }                       // J alone, without the penalty

    // d x_{k,i} / dU (N x nu; zero for the inputs of stages >= k) by one backward
    // sweep over the last evaluation's sensitivities (it must have had derivatives).
    void state_gradient(int k, int i, double* row);

private:
    const climb_model& m_;
    const int N_, nx_, nu_;
    DiscreteIntegrator integrator_;
    std::unique_ptr<CvodesIntegrator> cvodes_;  // made on first use of Integrator::Cvodes
    std::vector<StageResult> stage_;
    std::vector<double> X_, g_, gN_, HN_, lambda_, tmp_;
    double cost_ = 0.0;
};

// The `nlopt` optimiser (OptimizerOptions: max_iterations caps objective
// evaluations per update, kkt_tolerance, warm_start, shift_fraction; OptimizerOptions::nlopt,
// NloptOptions, chooses the rest).
std::unique_ptr<Optimizer> make_nlopt_optimizer(const climb_model& m, int stages, const OptimizerOptions& options);

}  // namespace climb::solver
