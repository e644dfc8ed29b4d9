// The options of `rti` and `sqp` (solver/sqp.h) beyond OptimizerOptions' common
// ones: OptimizerOptions::sqp. No Eigen here, so that optimizer.h stays light.
#pragma once

namespace climb::solver {

inline constexpr int kQpBudgetPerPeriod = -1;
inline constexpr double kQpPassesPerSecond = 3000.0;

struct SqpOptions {
    int min_iterations = 1;          // SQP iterations always taken (RTI: 1); default 1
    double on_demand_kkt = 0.0;      // > 0: past min_iterations, stop once the KKT residual is below it; default 0 (off)
    double regularisation = 0.0;     // added to every input-block diagonal of the QP; default 0
    int max_line_search_cuts = 12;   // halvings of the step before the line search gives up; default 12
    double qp_tolerance = 1e-9;      // QP interior point: complementarity and step (inf-norm); default 1e-9
    int qp_active_set_passes = 10;   // QP: warm-started active-set passes before the interior point; default 10
    // > 0: Riccati passes (QP iterations) per update at most, summed over its SQP
    // iterations: past min_iterations an update stops once they are spent, and a QP
    // is cut to what is left (the interior point then returns its last, strictly
    // feasible, iterate). A bounded worst case for real time; default 0 (off).
    // kQpBudgetPerPeriod: the closed loop makes it kQpPassesPerSecond * dt_ctrl
    // (rti's default); off where no closed loop sets it.
    int qp_budget = 0;
    // false: an update whose last step ends it (iteration cap, on_demand_kkt met
    // before the step, budget spent) does not linearise again to report the KKT
    // residual after it (rti: half its cost functions); default true.
    bool final_linearisation = true;
    double exact_hessian_kkt = 0.0;  // > 0: below this KKT residual, iterate with the exact Hessian; default 0 (off)
};

}  // namespace climb::solver
