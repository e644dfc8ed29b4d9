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

// `rti` and `sqp` (and later the others): names, and construction by name.
std::vector<std::string> optimizer_names();
std::unique_ptr<Optimizer> make_optimizer(const std::string& name, const climb_model& model, int stages,
                                          const OptimizerOptions* options = nullptr);
// The options an optimiser uses when given none.
OptimizerOptions default_options(const std::string& name);

}  // namespace climb::solver
