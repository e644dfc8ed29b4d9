// The state map of one OCP stage and its forward sensitivities by SUNDIALS CVODES,
// at the times a quadrature rule asks for (the `cvodes` integrator's default mode):
// CVODES integrates only what needs integrating, x(t) of xdot = f(x, u) with u held,
// and S(t) = dx(t)/d[x0; u] (CVodeSensInit, staggered, the generated analytic
// Jacobians), while the stage cost, gradient and Hessian come from the same
// quadrature rule as the `discrete` integrator's at those nodes
// (solver/integrator_discrete.h, DiscreteIntegrator with this as its flow).
//
// A model whose f does not depend on x (xdot = u) has nothing to integrate: its flow
// is the generated exact step. Otherwise BDF with a dense Newton solver and the
// generated f_x (m.dyn_jac), the first step tried the whole stage; one CVODES memory
// for the model, re-initialised per stage (CVodeReInit, CVodeSensReInit,
// CVodeSetStopTime): nothing allocated per stage. Not thread-safe: one per thread.
#pragma once

#include <memory>

#include "climbmpc/model.h"
#include "solver/integrator_discrete.h"

namespace climb::solver {

class CvodesFlow final : public StageFlow {
public:
    CvodesFlow(const climb_model& m, double rtol, double atol);
    ~CvodesFlow() override;
    CvodesFlow(const CvodesFlow&) = delete;
    CvodesFlow& operator=(const CvodesFlow&) = delete;

    void begin(const double* x, const double* u, double h) override;
    void at(double t, double* x, double* A, double* B) override;

    long steps() const;  // CVODES steps since the last begin()
    // Whether f does not depend on x (xdot = u): then the flow is the generated step,
    // exact, and CVODES is not called (the issue's "for xdot = u the state itself
    // needs no integrator at all"; CVODES's own answer there is the same to the last
    // digit, in one step of 28 us a stage).
    bool exact() const;

    struct Impl;

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace climb::solver
