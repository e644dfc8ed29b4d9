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

#include "solver/cgmres_options.h"
#include "solver/nlopt_options.h"
#include "solver/ocp.h"
#include "solver/sqp_options.h"

namespace climb::solver {

enum class WarmStart {
    Keep,        // start from the previous solution as it is (docs/method.md §7: best for RTI)
    Shift,       // move it one stage forward in time, repeating the last input
    Fractional,  // move it forward by shift_fraction of a stage (the update period), interpolating
};
const char* to_string(WarmStart w);

// What the closed loop and every optimiser share; each optimiser's own options are
// its sub-struct, declared beside it (solver/sqp_options.h, nlopt_options.h,
// cgmres_options.h; `ipopt` has none of its own). default_options(name) fills them.
struct OptimizerOptions {
    int max_iterations = 50;         // per update, at most: SQP (rti/sqp) or Ipopt iterations, nlopt's evaluations (cgmres: unused); default 50
    double kkt_tolerance = 1e-8;     // converged below this KKT residual (cgmres: ||F||_inf); default 1e-8
    WarmStart warm_start = WarmStart::Keep;  // how the last plan starts the next update (cgmres: unused); default Keep
    double shift_fraction = 0.0;     // Fractional: dt_ctrl / stage length (the closed loop sets it when 0); default 0
    double update_period = 0.0;      // s between updates (dt_ctrl; cgmres' time step); 0: shift_fraction x stage length; default 0
    SqpOptions sqp;                  // rti and sqp (solver/sqp.h)
    NloptOptions nlopt;              // nlopt (solver/nlopt_optimizer.h)
    CgmresOptions cgmres;            // cgmres (solver/cgmres_optimizer.h)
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
