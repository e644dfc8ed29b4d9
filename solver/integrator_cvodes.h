// The `cvodes` prediction integrator: one OCP stage by SUNDIALS CVODES (BDF, dense
// Newton with the generated analytic Jacobian) with forward sensitivities and
// quadratures, filling a StageResult (solver/stage.h).
//
// For a stage of length h = StageData::h, with u held constant over it and
// z = [x0; u] (nz = nx + nu):
//   x(t)    the flow of xdot = f(x, u), x(0) = x0                 (m.dyn, m.dyn_jac)
//   x_next  x(h);  A = dx(h)/dx0, B = dx(h)/du                    (forward sensitivities)
//   cost    integral_0^h l(x(t), u, p) dt                         (quadrature)
//   grad    d cost / dz = integral_0^h g(t)' S(t) dt              (quadrature sensitivities)
//   hess    integral_0^h S(t)' H(x(t), u) S(t) dt, S(t) = d(x(t), u)/dz = [[dx/dx0, dx/du]; [0, I]],
//           H = m.stage_cost_hess_tipspace (Hessian::TipSpace) or m.stage_cost_hess
//           (Hessian::Exact). The Exact variant omits the second-order state
//           sensitivities sum_i dl/dx_i d^2 x_i(t)/dz^2: they vanish for the shipped
//           models, whose flow is linear in (x0, u) (xdot = u, and the linear
//           actuator lag), but not for a model with f nonlinear in (x, u).
// All three integrals are computed by CVODES under its error control, so they are
// accurate to the integrator tolerances (rtol, atol), not to a fixed rule; see the
// .cpp for how the Hessian is carried as quadrature sensitivities.
//
// The sensitivity "parameters" are z: the x0-directions enter through the initial
// sensitivities (identity), the u-directions through the sensitivity RHS
// s_j' = f_x s_j + f_u e_j. No difference quotients anywhere.
//
// All SUNDIALS objects and scratch are created in the constructor and freed in the
// destructor; stage() re-initialises them (CVodeReInit, CVodeSensReInit,
// CVodeQuadReInit, CVodeQuadSensReInit, CVodeSetStopTime) and does not allocate.
// `out` must have been sized with out.resize(m). stage() throws std::runtime_error
// if CVODES fails (the only path that allocates). Not thread-safe: one instance per
// thread.
#pragma once

#include <memory>
#include <string>

#include "climbmpc/model.h"
#include "solver/integrator_discrete.h"
#include "solver/stage.h"

namespace climb::solver {

class CvodesIntegrator {
 public:
  // Integrals: the three integrals above under CVODES's error control (the check of
  // the quadrature rules). Nodes (the optimisers' `cvodes` prediction): CVODES
  // integrates the state and its sensitivities only (solver/cvodes_flow.h), and the
  // cost, gradient and Hessian are StageData::quadrature's rule at the nodes CVODES
  // reaches, as the `discrete` integrator computes them from the generated step.
  enum class Mode { Integrals, Nodes };
  explicit CvodesIntegrator(const climb_model& m, double rtol = 1e-10, double atol = 1e-12,
                            Mode mode = Mode::Integrals);
  ~CvodesIntegrator();
  CvodesIntegrator(const CvodesIntegrator&) = delete;
  CvodesIntegrator& operator=(const CvodesIntegrator&) = delete;

  // d.model must be the model given to the constructor (same nx, nu); d.h > 0.
  void stage(const StageData& d, const double* x, const double* u, Hessian kind, StageResult& out);

  const climb_model& model() const;
  // Mode::Nodes: the quadrature rule over CVODES's flow, as a DiscreteIntegrator (for
  // an optimiser's value-only and gradient-only stages); nullptr in Mode::Integrals.
  DiscreteIntegrator* nodes() const { return nodes_.get(); }
  // CVODES steps taken by the last stage() call (for benchmarks and diagnostics).
  long last_num_steps() const;
  // CVODES counters of the last stage() call, one line (for diagnostics; allocates).
  std::string last_stats() const;

  struct Impl;

 private:
  const climb_model& m_;
  std::unique_ptr<Impl> impl_;                // Mode::Integrals
  std::unique_ptr<class CvodesFlow> flow_;    // Mode::Nodes
  std::unique_ptr<DiscreteIntegrator> nodes_;  // Mode::Nodes: the rule over flow_
};

// The optimisers' `cvodes` prediction: Mode::Nodes at the tolerances chosen for it
// from the measured curve (README "Prediction by CVODES"): on patent10_lag's stage
// (0.05 s) rtol 1e-4 puts the state within 1.4e-5 of the exact flow, 12x closer than
// the generated RK4 step, in 21 BDF steps; 1e-8 within 1.7e-8 in 62, 2.9x the time.
constexpr double kPredictionRtol = 1e-4, kPredictionAtol = 1e-6;
std::unique_ptr<CvodesIntegrator> make_prediction_cvodes(const climb_model& m);

}  // namespace climb::solver
