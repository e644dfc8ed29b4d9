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

// Where a stage's states and sensitivities at the quadrature's nodes come from: by
// default the generated fixed-step scheme (m.step_sens from x0 over each node's
// time); a flow instead (CVODES, solver/cvodes_flow.h). begin() once per stage, then
// at() for increasing times in [0, h]: x(t) (nx), A = dx(t)/dx0 and B = dx(t)/du
// (column-major).
class StageFlow {
public:
    virtual ~StageFlow() = default;
    virtual void begin(const double* x0, const double* u, double h) = 0;
    virtual void at(double t, double* x, double* A, double* B) = 0;
};

class DiscreteIntegrator {
public:
    explicit DiscreteIntegrator(const climb_model& m, StageFlow* flow = nullptr);

    // With `derivatives` false only out.x_next and out.cost are filled (line searches).
    void stage(const StageData& d, const double* x, const double* u, Hessian kind, bool derivatives,
               StageResult& out);
    // out.x_next, A, B, cost and grad, not hess: the generated gradient alone at each
    // node (about 40% of the Hessian's cost), for a KKT residual that decides whether
    // to iterate on.
    void stage_gradient(const StageData& d, const double* x, const double* u, StageResult& out);

private:
    const climb_model& m_;
    StageFlow* flow_ = nullptr;
    // Scratch for one node, sized once.
    std::vector<double> x_, A_, B_, g_, H_, S_, HS_;
    // The state and sensitivities at time t of the stage begun at (x, u).
    void node(const double* x, const double* u, double t, double* xt, double* A, double* B) {
        if (flow_) flow_->at(t, xt, A, B);
        else m_.step_sens(x, u, t, xt, A, B);
    }
    // The state alone (a flow's sensitivities land in the scratch A_, B_).
    void state_at(const double* x, const double* u, double t, double* xt) {
        if (flow_) flow_->at(t, xt, A_.data(), B_.data());
        else m_.step(x, u, t, xt);
    }
};

// Phi at x, with its gradient (nx) and Hessian (nx x nx) when `derivatives`.
void terminal_cost(const StageData& d, const double* x, Hessian kind, bool derivatives, double& phi,
                   std::vector<double>& grad, std::vector<double>& hess);

}  // namespace climb::solver
