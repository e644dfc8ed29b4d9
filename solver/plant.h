// The plant: the robot that the closed loop controls, integrated by SUNDIALS CVODE
// (from the cvodes library) instead of stepped by the model's own discretisation, so
// that the loop does not test the controller against its own prediction scheme.
//
//  * tau = 0: the plant is the model, x' = f(x, u) (m.dyn). For a kinematic model the
//    result is the exact step x + dt u, to the tolerances.
//  * tau > 0: actuators the controller does not model. The plant state is [x, v]: the
//    model's state x and the actual speeds v (nq), with x' = f(x, v) (m.dyn with v as
//    the input, so it stays model-generic) and v' = (u - v) / tau. Only for kinematic
//    models, where u is the configuration speed (a lag model already has its own
//    speeds): otherwise the constructor throws std::invalid_argument.
//
// Dense Newton with the analytic Jacobian ([f_x f_u; 0 -I/tau], f_x and f_u from
// m.dyn_jac). Every SUNDIALS object is created once, in the constructor; advance()
// re-initialises CVODE and does not allocate (except on the error path). Not
// thread-safe: one Plant per thread.
#pragma once

#include <memory>

#include "climbmpc/model.h"

namespace climb::solver {

struct PlantOptions {
    double tau = 0.0;  // s; 0: the plant is the model itself (xdot = f(x,u)); > 0: a first-order lag
                       // between commanded and actual joint/waist speeds, v' = (u - v)/tau, qdot = v
    double rtol = 1e-10, atol = 1e-12;
};

class Plant {
 public:
    // Creates all SUNDIALS objects. Throws std::invalid_argument for tau < 0 or not finite,
    // non-positive tolerances, or tau > 0 on a model that is not kinematic. Starts at the
    // model's nominal pose, at rest.
    Plant(const climb_model& m, const PlantOptions& o);
    ~Plant();
    Plant(const Plant&) = delete;
    Plant& operator=(const Plant&) = delete;

    // x: the model's state (m.nx). Lag speeds start at zero, and the held input is zero.
    void reset(const double* x);
    // Integrates over dt > 0 with u (m.nu) held constant. Throws std::invalid_argument for
    // dt <= 0 or a non-finite u, std::runtime_error (with CVODE's flag name and message) if
    // CVODE fails; the state is then unspecified until the next reset().
    void advance(const double* u, double dt);

    // The model's state (m.nx): what the controller measures.
    const double* state() const;
    // The actual configuration speeds qdot (nq): v for tau > 0; for tau = 0 the first nq
    // components of f(x, u) at the current state and last input (u itself for a kinematic
    // model, zero after reset(); the model's speed states for a lag model).
    const double* speeds() const;
    // CVODE steps taken by the last advance() (diagnostics; 0 after reset()).
    long steps() const;

    const climb_model& model() const;
    const PlantOptions& options() const;

    struct Impl;

 private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace climb::solver
