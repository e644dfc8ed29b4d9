// The closed loop of spec section 4: at every update solve the OCP from the
// measured state, apply the first input, advance the plant by dt_ctrl, update
// the speed-lag weights Qh from the plant's motion, and stop when the waist
// reaches the goal or the time runs out.
//
// Release rules (which limb may let go, which holds each limb's field sums):
//  * patent     — the patent's rule exactly: every limb sees every hold it may
//                 use, every Qh acts, no clamps.
//  * arbitrated — spec section 8: at most one limb in flight; see closed_loop.cpp.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "solver/boundary.h"
#include "solver/metrics.h"
#include "solver/optimizer.h"

namespace climb::solver {

enum class Release { Patent, Arbitrated };

struct WallHold {
    int id;
    double x, y, s;
    unsigned mask;  // limbs that may use it (bit k = tip k)
};

struct ClimbOptions {
    std::string optimizer = "rti";
    std::optional<OptimizerOptions> optimizer_options;  // none: default_options(optimizer)
    Release release = Release::Arbitrated;
    double dt_ctrl = 0.01;      // s, update period
    double time_limit = 60.0;   // s
    double goal_height = 3.0;   // waist y (m)
    double v_ref = 0.1;         // m/s
    int stages = 20;
    double horizon = 1.0;       // s
    double sigma = 100.0;
    double u_bound = 2.0;
    Hessian hessian = Hessian::TipSpace;
    Integrator integrator = Integrator::Discrete;
    // Weights: spec section 7's tuned values for the random wall (Sm = Smf = 3),
    // which under this arbitration climb both reference walls (the grid's Sm = 1
    // loses support on random60 in some seeds).
    double Sm = 3.0, Smf = 3.0, Sh = 10.0, Su = 1.0;
    // Arbitration (section 8).
    double holding_weight = 5.0;  // Sm and Smf factor for limbs that hold
    double qh_max = 1.0;          // clamp of every Qh to [0, qh_max]; <= 0: no clamp
    double qh_leak = 0.0;         // 1/s: Qh' = v_ref - v_y - qh_leak Qh (spec section 8 measured it to stall); 0: none
    double regrasp_timeout = 2.0; // s in flight before the limb settles for a near hold
    double reach_fraction = 0.9;  // a moving limb is offered only holds this close to its root (x its length)
    MetricsOptions metrics;       // r_grasp, t_grasp_min (goal_height is set from above)
    // The plant (SUNDIALS CVODE between updates): the model itself, or with a
    // first-order lag of time constant plant_tau (s) between commanded and actual
    // speeds, which the controller does not model (robustness to mismatch).
    double plant_tau = 0.0;
    // Start holds per limb (indices into the wall): the start pose is the nominal
    // pose moved onto them (least squares). Empty: with start_on_holds, the hold
    // nearest to each tip of the nominal pose; without, the nominal pose itself.
    std::vector<int> start_holds;
    bool start_on_holds = true;
    double start_perturbation = 0.0;  // rad, added to every joint angle of the start pose
    // The floor and the wall's side edges: no joint point (the waist, every link's
    // end) below floor_y or outside [x_min, x_max]. The OCP sees them as a penalty of
    // weight floor_weight in the cost (climbmpc/model.h; 0: off, and the start pose
    // is not lifted either); the plant is checked after every step, and a point more
    // than floor_tolerance out is a violation (ClimbResult::floor_status). Default:
    // the floor y = 0 and no side edges (the cli passes the wall's width).
    WallBounds bounds;
    double floor_weight = 3e4;
    double floor_tolerance = 0.005;  // m
    unsigned seed = 0;                // for the perturbation
    bool record_trace = false;
};

// One control update, when ClimbOptions::record_trace is set.
struct ClimbTraceRow {
    double t;
    std::vector<double> x, u, tips, qh;
    int flying;  // the limb arbitration lets go, or -1
    double solve_seconds;
    int iterations;        // SQP iterations of this update
    int qp_iterations;     // interior-point iterations, summed over them
    int line_search_cuts;
    double kkt;            // KKT residual at the end of the update
    double cost;           // the plan's cost J at the end of the update
    const char* status;
};

struct ClimbResult {
    ClimbMetrics metrics;
    SolveTimeStats solve_time;
    std::vector<double> solve_seconds;  // per update
    int updates = 0;
    int solver_failures = 0;            // updates whose status was a failure
    double mean_iterations = 0.0;
    double final_cost = 0.0;            // the cost J of the last update's plan
    std::string status;                 // "climbed", "time_limit", or the first failure
    std::string solver_version;         // Optimizer::version() of the closed loop's optimiser
    // The plant check (ClimbOptions::bounds): the deepest any joint point of the plant
    // went below the floor or beyond an edge over the run (m, 0: never out), and when
    // one first went further out than floor_tolerance (s, -1: never). A violation
    // does not end the run (the plant has no contact model: the check records it, and
    // the climb's metrics stay what they are); floor_status is then "floor_violated".
    double floor_depth = 0.0;
    double floor_violation_time = -1.0;
    double predicted_floor_depth = 0.0;  // the same depth over every update's plan (its states)
    std::string floor_status = "ok";    // "ok" or "floor_violated"
    std::vector<ClimbTraceRow> trace;
};

// `model` is a frozen-Qh robot (patent10: Qh a parameter, the patent's rule) or
// its predicted-Qh variant (patent10_qhp, qh = predicted: Qh states seeded from
// the measured Qh at every update, v_ref set from the options).
ClimbResult climb(const climb_model& model, const std::vector<WallHold>& wall, const ClimbOptions& options);

}  // namespace climb::solver
