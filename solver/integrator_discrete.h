// The `discrete` prediction integrator: the generated fixed-step scheme for the
// state map (exact for xdot = u), and a quadrature rule in time for the stage
// cost integral (StageData::quadrature): Simpson's at t = 0, h/2, h by default,
// two-point Gauss-Legendre, or the rectangle rule at t = 0. Each node's cost,
// gradient and Hessian are chained to z = [x; u] through the state
// sensitivities at that node.
#pragma once

#include <vector>

#include "solver/stage.h"

namespace climb::solver {

class DiscreteIntegrator {
public:
    explicit DiscreteIntegrator(const climb_model& m);

    // With `derivatives` false only out.x_next and out.cost are filled (line searches).
    void stage(const StageData& d, const double* x, const double* u, Hessian kind, bool derivatives,
               StageResult& out);
    // out.x_next, A, B, cost and grad, not hess: the generated gradient alone at each
    // node (about 40% of the Hessian's cost), for a KKT residual that decides whether
    // to iterate on.
    void stage_gradient(const StageData& d, const double* x, const double* u, StageResult& out);

private:
    const climb_model& m_;
    // Scratch for one node, sized once.
    std::vector<double> x_, A_, B_, g_, H_, S_, HS_;
};

// Phi at x, with its gradient (nx) and Hessian (nx x nx) when `derivatives`.
void terminal_cost(const StageData& d, const double* x, Hessian kind, bool derivatives, double& phi,
                   std::vector<double>& grad, std::vector<double>& hess);

}  // namespace climb::solver
